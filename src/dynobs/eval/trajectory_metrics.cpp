#include "dynobs/eval/trajectory_metrics.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "dynobs/core/config_error.hpp"

namespace dynobs {
namespace {

/// Timestamps closer than this count as equal when a pair looks for t_i + Δ [s]: TUM files
/// carry microseconds, and t_i + Δ rounds at ~1e-7 s for Unix times.
constexpr double kTimeEpsilon_s = 1e-6;
constexpr double kRadToDeg = 180.0 / EIGEN_PI;

std::string Number(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
}

bool Positive(double value) { return std::isfinite(value) && value > 0.0; }

/// invalid_argument unless every pose of `track` is finite and the times strictly increase.
void CheckTrack(const PoseTrack& track, const char* name) {
    for (size_t k = 0; k < track.poses.size(); ++k) {
        const StampedPose& p = track.poses[k];
        const std::string where = std::string(name) + ": pose " + std::to_string(k + 1);
        if (!std::isfinite(p.time_s) || !p.pose.matrix().allFinite())
            throw std::invalid_argument(where + " is not finite (NaN or inf)");
        if (k > 0 && !(p.time_s > track.poses[k - 1].time_s))
            throw std::invalid_argument(where + ": time " + Number(p.time_s) +
                                        " s does not strictly increase");
    }
}

double AngleDeg(const Eigen::Matrix3d& rotation) {
    return Eigen::AngleAxisd(rotation).angle() * kRadToDeg;
}

double Rms(double sum_of_squares, size_t count) {
    return std::sqrt(sum_of_squares / static_cast<double>(count));
}

double Median(std::vector<double> values) {
    const size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<long>(mid), values.end());
    const double upper = values[mid];
    if (values.size() % 2 == 1) return upper;
    return 0.5 *
           (upper + *std::max_element(values.begin(), values.begin() + static_cast<long>(mid)));
}

/// Ground-truth path length from pose 0 to each matched pose k [m].
std::vector<double> CumulativeLength(const PoseTrack& track) {
    std::vector<double> length(track.poses.size(), 0.0);
    for (size_t k = 1; k < length.size(); ++k)
        length[k] =
            length[k - 1] +
            (track.poses[k].pose.translation() - track.poses[k - 1].pose.translation()).norm();
    return length;
}

/// Index of the pair of pose i: the first pose at or after t_i + Δ within the tolerance, or
/// poses.size() when there is none.
size_t PairOf(const std::vector<StampedPose>& poses, size_t i, const TrajectoryEvalConfig& c) {
    const double target = poses[i].time_s + c.rpe_delta_s;
    const auto j = std::lower_bound(poses.begin() + static_cast<long>(i) + 1, poses.end(),
                                    target - kTimeEpsilon_s,
                                    [](const StampedPose& p, double t) { return p.time_s < t; });
    if (j == poses.end() || j->time_s - target > c.rpe_tolerance_s) return poses.size();
    return static_cast<size_t>(j - poses.begin());
}

}  // namespace

std::string Validate(const TrajectoryEvalConfig& config) {
    if (!(std::isfinite(config.max_dt_s) && config.max_dt_s >= 0.0))
        return "max_dt_s must be a finite time >= 0 [s], got " + Number(config.max_dt_s);
    if (!(std::isfinite(config.max_gt_gap_s) && config.max_gt_gap_s >= 0.0))
        return "max_gt_gap_s must be a finite time >= 0 [s], got " + Number(config.max_gt_gap_s);
    if (!Positive(config.rpe_delta_s))
        return "rpe_delta_s must be a positive, finite time [s], got " + Number(config.rpe_delta_s);
    if (!(std::isfinite(config.rpe_tolerance_s) && config.rpe_tolerance_s >= 0.0))
        return "rpe_tolerance_s must be a finite time >= 0 [s], got " +
               Number(config.rpe_tolerance_s);
    return "";
}

MatchedTrajectories MatchByTime(const PoseTrack& ground_truth, const PoseTrack& estimate,
                                const TrajectoryEvalConfig& config) {
    ThrowIfInvalid("", Validate(config));
    CheckTrack(ground_truth, "ground truth");
    CheckTrack(estimate, "estimate");
    MatchedTrajectories m;
    for (const StampedPose& p : estimate.poses) {
        const auto gt = PoseAt(ground_truth, p.time_s, config.max_dt_s, config.max_gt_gap_s);
        if (!gt) {
            ++m.num_unmatched;
            continue;
        }
        m.ground_truth.poses.push_back({p.time_s, *gt});
        m.estimate.poses.push_back(p);
    }
    return m;
}

Eigen::Isometry3d AlignRigid(const MatchedTrajectories& matched) {
    const size_t n = matched.estimate.poses.size();
    if (n < 3 || matched.ground_truth.poses.size() != n)
        throw std::invalid_argument("the alignment needs at least 3 matched poses, got " +
                                    std::to_string(n));
    Eigen::Matrix3Xd estimate(3, n), ground_truth(3, n);
    for (size_t k = 0; k < n; ++k) {
        estimate.col(static_cast<long>(k)) = matched.estimate.poses[k].pose.translation();
        ground_truth.col(static_cast<long>(k)) = matched.ground_truth.poses[k].pose.translation();
    }
    if (!estimate.allFinite() || !ground_truth.allFinite())
        throw std::invalid_argument("the alignment got a non-finite position");
    Eigen::Isometry3d S(Eigen::umeyama(estimate, ground_truth, false));
    return S;
}

AteResult AbsoluteTrajectoryError(const MatchedTrajectories& matched) {
    AteResult r;
    r.T_world_odom = AlignRigid(matched);
    const size_t n = matched.estimate.poses.size();
    std::vector<double> errors(n);
    double sum = 0.0, sum_sq = 0.0;
    for (size_t k = 0; k < n; ++k) {
        // translation(Q^-1 S P) = R_Q^T (S p - q): its norm is |S p - q|.
        errors[k] = (r.T_world_odom * matched.estimate.poses[k].pose.translation() -
                     matched.ground_truth.poses[k].pose.translation())
                        .norm();
        sum += errors[k];
        sum_sq += errors[k] * errors[k];
    }
    r.rmse_m = Rms(sum_sq, n);
    r.mean_m = sum / static_cast<double>(n);
    r.max_m = *std::max_element(errors.begin(), errors.end());
    r.median_m = Median(std::move(errors));
    return r;
}

RpeResult RelativePoseError(const MatchedTrajectories& matched,
                            const TrajectoryEvalConfig& config) {
    ThrowIfInvalid("", Validate(config));
    const std::vector<StampedPose>& P = matched.estimate.poses;
    const std::vector<StampedPose>& Q = matched.ground_truth.poses;
    if (P.size() != Q.size())
        throw std::invalid_argument("estimate and ground truth differ in size");
    const std::vector<double> length = CumulativeLength(matched.ground_truth);
    RpeResult r;
    r.delta_s = config.rpe_delta_s;
    double trans_sq = 0.0, trans_sum = 0.0, path_sum = 0.0, rot_sq = 0.0;
    for (size_t i = 0; i < P.size(); ++i) {
        const size_t j = PairOf(P, i, config);
        if (j == P.size()) continue;
        const Eigen::Isometry3d E =
            (Q[i].pose.inverse() * Q[j].pose).inverse() * (P[i].pose.inverse() * P[j].pose);
        const double trans = E.translation().norm();
        const double rot_deg = AngleDeg(E.linear());
        trans_sq += trans * trans;
        trans_sum += trans;
        path_sum += length[j] - length[i];
        rot_sq += rot_deg * rot_deg;
        ++r.num_pairs;
    }
    if (r.num_pairs == 0)
        throw std::invalid_argument(
            "no pose pair is rpe_delta_s = " + Number(config.rpe_delta_s) + " s apart (+" +
            Number(config.rpe_tolerance_s) + " s) among " + std::to_string(P.size()) +
            " matched poses" +
            (P.empty() ? "" : " spanning " + Number(P.back().time_s - P.front().time_s) + " s"));
    const size_t pairs = static_cast<size_t>(r.num_pairs);
    r.trans_rmse_m = Rms(trans_sq, pairs);
    if (path_sum > 0.0) r.trans_percent = 100.0 * trans_sum / path_sum;
    r.rot_rmse_deg_per_s = Rms(rot_sq, pairs) / config.rpe_delta_s;
    return r;
}

PathExtent MeasurePath(const PoseTrack& track) {
    PathExtent e;
    for (size_t k = 1; k < track.poses.size(); ++k) {
        const Eigen::Isometry3d& a = track.poses[k - 1].pose;
        const Eigen::Isometry3d& b = track.poses[k].pose;
        e.length_m += (b.translation() - a.translation()).norm();
        e.rotation_deg += AngleDeg(a.linear().transpose() * b.linear());
    }
    return e;
}

TrajectoryEvaluation EvaluateTrajectory(const PoseTrack& ground_truth, const PoseTrack& estimate,
                                        const TrajectoryEvalConfig& config) {
    const MatchedTrajectories matched = MatchByTime(ground_truth, estimate, config);
    TrajectoryEvaluation e;
    e.num_matched = static_cast<int>(matched.estimate.poses.size());
    e.num_unmatched = matched.num_unmatched;
    if (e.num_matched < 3)
        throw std::invalid_argument(
            std::to_string(e.num_matched) + " of " + std::to_string(estimate.poses.size()) +
            " estimated poses have ground truth (max_dt_s = " + Number(config.max_dt_s) +
            " s); the alignment needs at least 3");
    e.path = MeasurePath(matched.ground_truth);
    e.ate = AbsoluteTrajectoryError(matched);
    if (e.path.length_m > 0.0) e.ate_percent_of_path = 100.0 * e.ate.rmse_m / e.path.length_m;
    e.rpe = RelativePoseError(matched, config);
    return e;
}

}  // namespace dynobs
