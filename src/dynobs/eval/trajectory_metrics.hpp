#pragma once
/// Odometry accuracy against ground truth with the TUM RGB-D benchmark's definitions (Sturm et
/// al., "A Benchmark for the Evaluation of RGB-D SLAM Systems", IROS 2012): the absolute
/// trajectory error (ATE) after a rigid alignment (Umeyama, "Least-squares estimation of
/// transformation parameters between two point patterns", PAMI 1991; no scale) and the relative
/// pose error (RPE) over a time interval. Pure functions over PoseTrack (docs/evaluation.md);
/// bad input (NaN, unsorted times, too few poses, no RPE pair) throws std::invalid_argument.
#include <optional>
#include <string>

#include "dynobs/core/pose_track.hpp"

namespace dynobs {

struct TrajectoryEvalConfig {
    /// An estimated pose takes the ground truth interpolated at its time, or else (outside the
    /// ground truth or across a gap) the ground-truth pose at most this far from it in time [s].
    double max_dt_s{0.02};
    /// Ground truth is interpolated only between poses at most this far apart [s].
    double max_gt_gap_s{kDefaultMaxPoseGap_s};
    double rpe_delta_s{1.0};  ///< Δ: the RPE compares poses this far apart in time [s]
    /// The pair of pose i is the first pose at or after t_i + Δ, if at most this later [s].
    double rpe_tolerance_s{0.1};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const TrajectoryEvalConfig& config);

/// The estimated poses that have ground truth, with it, at the estimate's times.
struct MatchedTrajectories {
    PoseTrack ground_truth;  ///< Q_i: T_world_body of the ground truth
    PoseTrack estimate;      ///< P_i: T_odom_body of the estimate, same times
    int num_unmatched{0};    ///< estimated poses without ground truth at their time
};

/// Each estimated pose matched to PoseAt(ground_truth, t, max_dt_s, max_gt_gap_s).
MatchedTrajectories MatchByTime(const PoseTrack& ground_truth, const PoseTrack& estimate,
                                const TrajectoryEvalConfig& config);

/// S = T_world_odom minimising sum_i |S p_i - q_i|^2 over the matched positions (Eigen::umeyama,
/// rotation and translation). Needs at least 3 matched poses.
Eigen::Isometry3d AlignRigid(const MatchedTrajectories& matched);

/// ATE: the translation of Q_i^-1 S P_i, i.e. |S p_i - q_i|, over all matched poses.
struct AteResult {
    Eigen::Isometry3d T_world_odom{Eigen::Isometry3d::Identity()};  ///< S, the alignment
    double rmse_m{0.0}, mean_m{0.0}, median_m{0.0}, max_m{0.0};
};

AteResult AbsoluteTrajectoryError(const MatchedTrajectories& matched);

/// RPE over every pair (i, j) with t_j the first matched time at or after t_i + Δ (within
/// rpe_tolerance_s): E_ij = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j). Independent of any alignment.
struct RpeResult {
    double delta_s{1.0};
    int num_pairs{0};
    double trans_rmse_m{0.0};  ///< RMSE of |translation(E_ij)| [m]
    /// 100 * sum |translation(E_ij)| / sum of the ground-truth path lengths from i to j (along
    /// the matched poses) [%]; nullopt when the ground truth does not move.
    std::optional<double> trans_percent;
    double rot_rmse_deg_per_s{0.0};  ///< RMSE of the angle of E_ij [deg], divided by Δ
};

RpeResult RelativePoseError(const MatchedTrajectories& matched, const TrajectoryEvalConfig& config);

/// How far a track goes: sum |t_k+1 - t_k| and the sum of the angles of R_k^T R_k+1.
struct PathExtent {
    double length_m{0.0};
    double rotation_deg{0.0};
};

PathExtent MeasurePath(const PoseTrack& track);

/// All of the above. path is that of the matched ground truth.
struct TrajectoryEvaluation {
    int num_matched{0}, num_unmatched{0};
    PathExtent path;
    AteResult ate;
    std::optional<double> ate_percent_of_path;  ///< 100 ate.rmse_m / path.length_m [%]
    RpeResult rpe;
};

TrajectoryEvaluation EvaluateTrajectory(const PoseTrack& ground_truth, const PoseTrack& estimate,
                                        const TrajectoryEvalConfig& config);

}  // namespace dynobs
