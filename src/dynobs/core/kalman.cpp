#include "dynobs/core/kalman.hpp"

#include <Eigen/LU>
#include <cassert>
#include <cmath>

namespace dynobs {
namespace {

constexpr double kTwoPi = 6.283185307179586;

/// H = [I 0]: the filter measures the position only.
Eigen::Matrix<double, 2, 4> MeasurementMatrix() {
    Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
    H(0, 0) = 1.0;
    H(1, 1) = 1.0;
    return H;
}

/// Q of the continuous white-noise acceleration model integrated over dt_s (Bar-Shalom,
/// "Estimation with Applications to Tracking", eq. 6.2.2-12), per axis q [[T^3/3, T^2/2],
/// [T^2/2, T]], in the state order [x y vx vy].
Eigen::Matrix4d ProcessNoise(double q, double dt_s) {
    const double t2 = dt_s * dt_s;
    const double pp = q * t2 * dt_s / 3.0;
    const double pv = q * t2 / 2.0;
    const double vv = q * dt_s;
    Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
    for (int a = 0; a < 2; ++a) {
        Q(a, a) = pp;
        Q(a, a + 2) = pv;
        Q(a + 2, a) = pv;
        Q(a + 2, a + 2) = vv;
    }
    return Q;
}

/// S = H P H^T + R, the covariance of the innovation z - H x.
Eigen::Matrix2d InnovationCovariance(const Eigen::Matrix4d& P, double sigma_m) {
    return P.topLeftCorner<2, 2>() + sigma_m * sigma_m * Eigen::Matrix2d::Identity();
}

bool IsNonNegative(double v) { return std::isfinite(v) && v >= 0.0; }
bool IsPositive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

std::string Validate(const KalmanConfig& config) {
    if (!IsNonNegative(config.process_noise))
        return "process_noise must be a finite density >= 0 [m^2/s^3]";
    if (!IsPositive(config.measurement_noise_m))
        return "measurement_noise_m must be a finite standard deviation > 0 [m]";
    if (!IsPositive(config.initial_velocity_std_mps))
        return "initial_velocity_std_mps must be a finite standard deviation > 0 [m/s]";
    return {};
}

ConstantVelocityKalman::ConstantVelocityKalman(const KalmanConfig& config, const Eigen::Vector2d& z)
    : config_(config) {
    x_ << z, 0.0, 0.0;
    const double r = config.measurement_noise_m * config.measurement_noise_m;
    const double v = config.initial_velocity_std_mps * config.initial_velocity_std_mps;
    P_ = Eigen::Vector4d(r, r, v, v).asDiagonal();
}

ConstantVelocityKalman::ConstantVelocityKalman(const KalmanConfig& config, const Eigen::Vector2d& z,
                                               const ConstantVelocityKalman& parent)
    : ConstantVelocityKalman(config, z) {
    x_.tail<2>() = parent.velocity();
    P_.bottomRightCorner<2, 2>() = parent.covariance().bottomRightCorner<2, 2>();
}

void ConstantVelocityKalman::Predict(double dt_s) {
    assert(dt_s >= 0.0);
    // A of Section III-G with T_s = dt_s.
    Eigen::Matrix4d A = Eigen::Matrix4d::Identity();
    A(0, 2) = dt_s;
    A(1, 3) = dt_s;
    x_ = A * x_;
    P_ = A * P_ * A.transpose() + ProcessNoise(config_.process_noise, dt_s);
    P_ = 0.5 * (P_ + P_.transpose()).eval();
}

void ConstantVelocityKalman::Update(const Eigen::Vector2d& z) {
    const Eigen::Matrix<double, 2, 4> H = MeasurementMatrix();
    const double sigma2 = config_.measurement_noise_m * config_.measurement_noise_m;
    const Eigen::Matrix2d R = sigma2 * Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d S = InnovationCovariance(P_, config_.measurement_noise_m);
    const Eigen::Matrix<double, 4, 2> K = P_ * H.transpose() * S.inverse();
    x_ += K * (z - H * x_);
    // Joseph form (I - KH) P (I - KH)^T + K R K^T: stays PSD even with a suboptimal K.
    const Eigen::Matrix4d I_KH = Eigen::Matrix4d::Identity() - K * H;
    P_ = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();
    P_ = 0.5 * (P_ + P_.transpose()).eval();
}

double ConstantVelocityKalman::MahalanobisSquared(const Eigen::Vector2d& z) const {
    const Eigen::Matrix2d S = InnovationCovariance(P_, config_.measurement_noise_m);
    const Eigen::Vector2d y = z - position();
    return y.dot(S.inverse() * y);
}

double ConstantVelocityKalman::Likelihood(const Eigen::Vector2d& z) const {
    const Eigen::Matrix2d S = InnovationCovariance(P_, config_.measurement_noise_m);
    // 2-D Gaussian density: exp(-d^2 / 2) / (2 pi sqrt(det S)).
    return std::exp(-0.5 * MahalanobisSquared(z)) / (kTwoPi * std::sqrt(S.determinant()));
}

}  // namespace dynobs
