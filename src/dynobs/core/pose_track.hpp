#pragma once
/// A time-stamped pose track and pose interpolation by time: plain types for the core, the
/// evaluation and the file readers (the TUM file format is io/poses.hpp).
#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace dynobs {

/// One pose of a track at a time [s].
struct StampedPose {
    double time_s{0.0};
    Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  ///< T_world_x (x = camera or body)
};

/// Poses sorted by strictly increasing time.
struct PoseTrack {
    std::vector<StampedPose> poses;
};

/// Largest time between the two poses bracketing t that PoseAt interpolates across [s].
inline constexpr double kDefaultMaxPoseGap_s = 0.5;

/// The pose at time t: linear in translation and slerp in rotation between the bracketing poses.
/// A t up to tolerance_s before the first or after the last pose gets that end pose; nullopt when
/// t lies further outside, when the track is empty, or when the bracketing poses are more than
/// max_gap_s apart and t is not within tolerance_s of one of them (that one is returned then).
std::optional<Eigen::Isometry3d> PoseAt(const PoseTrack& track, double t, double tolerance_s,
                                        double max_gap_s = kDefaultMaxPoseGap_s);

/// Every pose right-multiplied by T_body_camera: T_world_camera = T_world_body * T_body_camera.
PoseTrack ComposeTrack(const PoseTrack& T_world_body, const Eigen::Isometry3d& T_body_camera);

}  // namespace dynobs
