#pragma once
/// Constant-velocity Kalman filter on the ground plane (paper Section III-G):
/// state x = [x y vx vy], measurement z = [cx cy] (cluster centroid in the world x-y plane).
#include <Eigen/Core>
#include <string>

namespace dynobs {

struct KalmanConfig {
    /// Continuous white-noise acceleration density q for Q [m^2/s^3]. The paper gives no value;
    /// 0.05 keeps the velocity of a walker within 0.1 m/s from noisy stereo centroids (the
    /// end-to-end test) while still following a turn within about a second.
    double process_noise{0.05};
    /// Standard deviation of a centroid measurement (R = sigma^2 I) [m].
    double measurement_noise_m{0.1};
    /// Initial velocity standard deviation of a new track [m/s].
    double initial_velocity_std_mps{1.0};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const KalmanConfig& config);

class ConstantVelocityKalman {
public:
    using State = Eigen::Vector4d;
    using Covariance = Eigen::Matrix4d;

    /// Starts at position z with zero velocity.
    ConstantVelocityKalman(const KalmanConfig& config, const Eigen::Vector2d& z);
    /// Starts at position z with the velocity of `parent` and its velocity covariance: a part
    /// of the object `parent` follows.
    ConstantVelocityKalman(const KalmanConfig& config, const Eigen::Vector2d& z,
                           const ConstantVelocityKalman& parent);
    /// x <- A x, P <- A P A^T + Q for a time step dt_s >= 0 (A with T_s = dt_s).
    void Predict(double dt_s);
    /// Standard update with measurement z; P kept symmetric (Joseph form).
    void Update(const Eigen::Vector2d& z);
    /// N(z | H x, H P H^T + R): the density of a measurement under the prediction [1/m^2].
    double Likelihood(const Eigen::Vector2d& z) const;
    /// (z - Hx)^T S^-1 (z - Hx), with S = H P H^T + R.
    double MahalanobisSquared(const Eigen::Vector2d& z) const;

    const State& state() const { return x_; }
    const Covariance& covariance() const { return P_; }
    Eigen::Vector2d position() const { return x_.head<2>(); }
    Eigen::Vector2d velocity() const { return x_.tail<2>(); }

private:
    KalmanConfig config_;
    State x_;
    Covariance P_;
};

}  // namespace dynobs
