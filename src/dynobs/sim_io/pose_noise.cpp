#include "dynobs/sim_io/pose_noise.hpp"

#include <cmath>

namespace dynobs {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// The rotation of rotation vector r [rad].
Eigen::Quaterniond Exp(const Eigen::Vector3d& r) {
    const double angle = r.norm();
    return angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle))
                       : Eigen::Quaterniond::Identity();
}

/// Three independent Gaussians of standard deviation sigma.
Eigen::Vector3d Gaussian3(double sigma, std::mt19937_64* rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = sigma * n(*rng);
    return v;
}

/// T_world_camera with white translation and rotation noise (options' sigmas); draws exactly
/// what the writer drew before the drift existed, so that old outputs stay byte-identical.
Eigen::Isometry3d WhiteNoise(const Eigen::Isometry3d& T, const SimWriterOptions& o,
                             std::mt19937_64* rng) {
    if (o.pose_noise_m <= 0.0 && o.pose_noise_deg <= 0.0) return T;
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Vector3d dt, dr;
    for (int k = 0; k < 3; ++k) dt[k] = o.pose_noise_m * n(*rng);
    for (int k = 0; k < 3; ++k) dr[k] = o.pose_noise_deg * kDegToRad * n(*rng);
    Eigen::Isometry3d noisy = T;
    noisy.translation() += dt;
    if (dr.norm() > 0.0)
        noisy.linear() = Eigen::AngleAxisd(dr.norm(), dr.normalized()) * T.linear();
    return noisy;
}

/// The drift's stream: noise_seed mixed with a constant of its own.
std::mt19937_64 DriftRng(std::uint64_t noise_seed) {
    std::seed_seq seq{static_cast<std::uint32_t>(noise_seed),
                      static_cast<std::uint32_t>(noise_seed >> 32), 0x64726966u /* "drif" */};
    return std::mt19937_64(seq);
}

}  // namespace

PoseNoise::PoseNoise(const SimWriterOptions& options)
    : options_(options), white_rng_(options.noise_seed), drift_rng_(DriftRng(options.noise_seed)) {}

void PoseNoise::StepDrift(double time_s) {
    const double dt_s = last_time_s_ ? std::max(0.0, time_s - *last_time_s_) : 0.0;
    last_time_s_ = time_s;
    if (dt_s <= 0.0) return;
    const double root_dt = std::sqrt(dt_s);
    if (options_.pose_drift_m_per_sqrt_s > 0.0)
        drift_translation_m_ += Gaussian3(options_.pose_drift_m_per_sqrt_s * root_dt, &drift_rng_);
    if (options_.pose_drift_deg_per_sqrt_s > 0.0) {
        const double sigma_rad = options_.pose_drift_deg_per_sqrt_s * kDegToRad * root_dt;
        drift_rotation_ = (Exp(Gaussian3(sigma_rad, &drift_rng_)) * drift_rotation_).normalized();
    }
}

Eigen::Isometry3d PoseNoise::Apply(const Eigen::Isometry3d& T_world_camera, double time_s) {
    Eigen::Isometry3d T = T_world_camera;
    if (options_.pose_drift_m_per_sqrt_s > 0.0 || options_.pose_drift_deg_per_sqrt_s > 0.0) {
        StepDrift(time_s);
        T.translation() += drift_translation_m_;
        T.linear() = drift_rotation_.toRotationMatrix() * T.linear();
    }
    return WhiteNoise(T, options_, &white_rng_);
}

}  // namespace dynobs
