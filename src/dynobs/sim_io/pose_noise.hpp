#pragma once
/// The error model of the poses a simulation writes to poses.txt (gt/poses_gt.txt stays exact),
/// as SimWriterOptions sets it: per-frame white noise beside a drift that is a random walk (a
/// Wiener process, as the slowly growing error of an odometry), each seeded by noise_seed.
#include <Eigen/Geometry>
#include <optional>
#include <random>

#include "dynobs/sim_io/sim_writer.hpp"

namespace dynobs {

/// Noise on a sequence of true poses, one frame at a time in time order. The written pose is
/// t + d_t + w_t and Exp(w_r) Exp(D_r) R for the true T_world_camera = (R, t): w the white noise
/// (pose_noise_m, pose_noise_deg per axis), d_t the world-frame translation drift and D_r the
/// world-frame rotation drift, both zero at the first frame and stepped by independent
/// Gaussians of standard deviation sigma sqrt(dt) per axis between frames dt apart (sigma =
/// pose_drift_m_per_sqrt_s, pose_drift_deg_per_sqrt_s): after t seconds each axis of the drift
/// has a standard deviation of sigma sqrt(t). The white noise draws from mt19937_64(noise_seed)
/// and the drift from a stream of its own, so either is the same with or without the other.
class PoseNoise {
public:
    explicit PoseNoise(const SimWriterOptions& options);
    /// The pose written for the true pose T_world_camera at time_s (>= the previous call's).
    Eigen::Isometry3d Apply(const Eigen::Isometry3d& T_world_camera, double time_s);

private:
    void StepDrift(double time_s);

    SimWriterOptions options_;
    std::mt19937_64 white_rng_, drift_rng_;
    std::optional<double> last_time_s_;
    Eigen::Vector3d drift_translation_m_{Eigen::Vector3d::Zero()};
    Eigen::Quaterniond drift_rotation_{Eigen::Quaterniond::Identity()};
};

}  // namespace dynobs
