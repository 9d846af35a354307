#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "dynobs/eval/trajectory_metrics.hpp"

using namespace dynobs;

namespace {

constexpr double kDegToRad = EIGEN_PI / 180.0;

Eigen::Isometry3d Pose(const Eigen::Vector3d& t, double yaw_deg = 0.0) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() =
        Eigen::AngleAxisd(yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = t;
    return T;
}

/// Poses at t = 0, 0.1, ..., duration_s: pose_at(t) each.
PoseTrack Track(double duration_s, const std::function<Eigen::Isometry3d(double)>& pose_at) {
    PoseTrack track;
    for (int k = 0; k * 0.1 <= duration_s + 1e-9; ++k)
        track.poses.push_back({k * 0.1, pose_at(k * 0.1)});
    return track;
}

/// A helix around z (radius 2 m, 0.5 rad/s, climbing 0.1 m/s), facing along its path: spans 3-D.
PoseTrack Helix() {
    return Track(5.0, [](double t) {
        return Pose({2.0 * std::cos(0.5 * t), 2.0 * std::sin(0.5 * t), 0.1 * t},
                    (0.5 * t + EIGEN_PI / 2) / kDegToRad);
    });
}

/// Straight along world x at 1 m/s for 5 s (51 poses), x scaled by `scale`.
PoseTrack Line(double scale) {
    return Track(5.0, [scale](double t) { return Pose({scale * t, 0.0, 0.0}); });
}

}  // namespace

TEST(TrajectoryMetrics, DefaultsAreTheTumBenchmarksAndValidateNamesTheBadField) {
    const TrajectoryEvalConfig c;
    EXPECT_DOUBLE_EQ(c.max_dt_s, 0.02);
    EXPECT_DOUBLE_EQ(c.max_gt_gap_s, kDefaultMaxPoseGap_s);
    EXPECT_DOUBLE_EQ(c.rpe_delta_s, 1.0);
    EXPECT_DOUBLE_EQ(c.rpe_tolerance_s, 0.1);
    EXPECT_EQ(Validate(c), "");
    TrajectoryEvalConfig bad;
    bad.rpe_delta_s = 0.0;
    EXPECT_EQ(Validate(bad).rfind("rpe_delta_s", 0), 0u) << Validate(bad);
    bad = TrajectoryEvalConfig{};
    bad.max_dt_s = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(Validate(bad).rfind("max_dt_s", 0), 0u) << Validate(bad);
    EXPECT_THROW(EvaluateTrajectory(Helix(), Helix(), bad), std::invalid_argument);
}

TEST(TrajectoryMetrics, IdenticalTrajectoriesHaveZeroErrors) {
    const TrajectoryEvaluation e = EvaluateTrajectory(Helix(), Helix(), TrajectoryEvalConfig{});
    EXPECT_EQ(e.num_matched, 51);
    EXPECT_EQ(e.num_unmatched, 0);
    EXPECT_NEAR(e.ate.rmse_m, 0.0, 1e-9);
    EXPECT_NEAR(e.ate.max_m, 0.0, 1e-9);
    EXPECT_EQ(e.rpe.num_pairs, 41);  // t_i = 0 .. 4 s
    EXPECT_NEAR(e.rpe.trans_rmse_m, 0.0, 1e-9);
    ASSERT_TRUE(e.rpe.trans_percent);
    EXPECT_NEAR(*e.rpe.trans_percent, 0.0, 1e-9);
    EXPECT_NEAR(e.rpe.rot_rmse_deg_per_s, 0.0, 1e-6);
}

TEST(TrajectoryMetrics, RigidlyMovedEstimateHasZeroAteAfterTheAlignment) {
    Eigen::Isometry3d T_odom_world = Eigen::Isometry3d::Identity();
    T_odom_world.linear() =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    T_odom_world.translation() = Eigen::Vector3d(5.0, -3.0, 2.0);
    PoseTrack estimate = Helix();
    for (StampedPose& p : estimate.poses) p.pose = T_odom_world * p.pose;
    const TrajectoryEvaluation e = EvaluateTrajectory(Helix(), estimate, TrajectoryEvalConfig{});
    EXPECT_TRUE(e.ate.T_world_odom.isApprox(T_odom_world.inverse(), 1e-9));
    EXPECT_NEAR(e.ate.rmse_m, 0.0, 1e-9);
    EXPECT_NEAR(e.ate.max_m, 0.0, 1e-9);
    EXPECT_NEAR(e.rpe.trans_rmse_m, 0.0, 1e-9);
    EXPECT_NEAR(e.rpe.rot_rmse_deg_per_s, 0.0, 1e-6);
}

TEST(TrajectoryMetrics, OffsetOnHalfThePosesGivesHalfTheOffsetAfterTheAlignment) {
    // The 8 corners of a cube; the estimate is 0.1 m higher on the 4 with x y z > 0 (a regular
    // tetrahedron centred like the cube). Centred, the cross-covariance is sum c c^T = 8 I (the
    // offset term sums the tetrahedron's corners minus the other's: 0), so R = I and the
    // translation takes the mean offset, 0.05 m: every pose is then 0.05 m off.
    PoseTrack gt, estimate;
    for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d c(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
        const bool raised = c.x() * c.y() * c.z() > 0;
        gt.poses.push_back({1.0 * k, Pose(c)});
        estimate.poses.push_back({1.0 * k, Pose(c + Eigen::Vector3d(0, 0, raised ? 0.1 : 0.0))});
    }
    const AteResult ate = AbsoluteTrajectoryError(MatchByTime(gt, estimate, {}));
    EXPECT_TRUE(ate.T_world_odom.linear().isIdentity(1e-12));
    EXPECT_NEAR(ate.T_world_odom.translation().z(), -0.05, 1e-12);
    EXPECT_NEAR(ate.rmse_m, 0.05, 1e-12);
    EXPECT_NEAR(ate.mean_m, 0.05, 1e-12);
    EXPECT_NEAR(ate.median_m, 0.05, 1e-12);
    EXPECT_NEAR(ate.max_m, 0.05, 1e-12);
}

TEST(TrajectoryMetrics, ExtraYawRateIsTheRpeRotationInDegreesPerSecond) {
    // Turning on the spot: ground truth at 10 deg/s, the estimate at 12 deg/s. Over Δ = 1 s,
    // E = Rz(-10 deg) Rz(12 deg) = Rz(2 deg) for every pair: 2 deg/s; no translation at all.
    const PoseTrack gt = Track(5.0, [](double t) { return Pose({1, 2, 0}, 10.0 * t); });
    const PoseTrack estimate = Track(5.0, [](double t) { return Pose({1, 2, 0}, 12.0 * t); });
    const TrajectoryEvaluation e = EvaluateTrajectory(gt, estimate, TrajectoryEvalConfig{});
    EXPECT_EQ(e.rpe.num_pairs, 41);
    EXPECT_NEAR(e.rpe.rot_rmse_deg_per_s, 2.0, 1e-9);
    EXPECT_NEAR(e.rpe.trans_rmse_m, 0.0, 1e-12);
    EXPECT_FALSE(e.rpe.trans_percent);  // the ground truth does not move
    EXPECT_DOUBLE_EQ(e.path.length_m, 0.0);
    EXPECT_NEAR(e.path.rotation_deg, 50.0, 1e-9);
    EXPECT_FALSE(e.ate_percent_of_path);
    EXPECT_NEAR(e.ate.rmse_m, 0.0, 1e-12);
}

TEST(TrajectoryMetrics, ScaleDriftIsTheRpeTranslationPercent) {
    // x_est = 1.02 x_gt at 1 m/s: every 1 s pair is 0.02 m long over 1 m of ground truth: 2 %.
    const TrajectoryEvaluation e =
        EvaluateTrajectory(Line(1.0), Line(1.02), TrajectoryEvalConfig{});
    EXPECT_EQ(e.num_matched, 51);
    EXPECT_NEAR(e.path.length_m, 5.0, 1e-12);
    EXPECT_EQ(e.rpe.num_pairs, 41);
    EXPECT_NEAR(e.rpe.trans_rmse_m, 0.02, 1e-9);
    ASSERT_TRUE(e.rpe.trans_percent);
    EXPECT_NEAR(*e.rpe.trans_percent, 2.0, 1e-7);
    EXPECT_NEAR(e.rpe.rot_rmse_deg_per_s, 0.0, 1e-9);
    // The alignment shifts by the mean difference 0.02 * 2.5 m: errors |0.02 (t - 2.5)|, t = 0,
    // 0.1, ..., 5. RMSE 0.02 * std(t) = 0.02 sqrt(0.1^2 (51^2 - 1) / 12); mean 0.02 * 6.5 / 5.1;
    // median 0.02 * 1.3 (the 26th of 0, 0.1, 0.1, 0.2, 0.2, ...); max 0.02 * 2.5.
    EXPECT_NEAR(e.ate.rmse_m, 0.02 * std::sqrt(0.01 * 2600.0 / 12.0), 1e-9);
    EXPECT_NEAR(e.ate.mean_m, 0.02 * 6.5 / 5.1, 1e-9);
    EXPECT_NEAR(e.ate.median_m, 0.026, 1e-9);
    EXPECT_NEAR(e.ate.max_m, 0.05, 1e-9);
    ASSERT_TRUE(e.ate_percent_of_path);
    EXPECT_NEAR(*e.ate_percent_of_path, 100.0 * e.ate.rmse_m / 5.0, 1e-12);
}

TEST(TrajectoryMetrics, EstimatedPosesTakeTheGroundTruthInterpolatedAtTheirTime) {
    PoseTrack gt;
    for (int k = 0; k <= 3; ++k) gt.poses.push_back({1.0 * k, Pose({1.0 * k, 0, 0}, 10.0 * k)});
    PoseTrack estimate;
    for (const double t : {0.5, 1.25, 3.01, 3.5, 7.0})
        estimate.poses.push_back({t, Pose({0, 0, 0})});
    TrajectoryEvalConfig config;
    config.max_gt_gap_s = 1.5;  // the ground truth's 1 s gaps are interpolated
    const MatchedTrajectories m = MatchByTime(gt, estimate, config);
    ASSERT_EQ(m.estimate.poses.size(), 3u);  // 3.5 and 7 s are beyond the end + 0.02 s
    EXPECT_EQ(m.num_unmatched, 2);
    EXPECT_TRUE(m.ground_truth.poses[0].pose.isApprox(Pose({0.5, 0, 0}, 5.0), 1e-12));
    EXPECT_TRUE(m.ground_truth.poses[1].pose.isApprox(Pose({1.25, 0, 0}, 12.5), 1e-12));
    EXPECT_TRUE(m.ground_truth.poses[2].pose.isApprox(Pose({3.0, 0, 0}, 30.0), 1e-12));
    EXPECT_DOUBLE_EQ(m.ground_truth.poses[1].time_s, 1.25);
    // Gaps above max_gt_gap_s are not interpolated: only poses within max_dt_s match.
    config.max_gt_gap_s = 0.5;
    EXPECT_EQ(MatchByTime(gt, estimate, config).estimate.poses.size(), 1u);  // 3.01 s
    config.max_dt_s = 0.5;
    EXPECT_EQ(MatchByTime(gt, estimate, config).estimate.poses.size(), 4u);  // all but 7 s
}

TEST(TrajectoryMetrics, RpePairsTakeTheFirstPoseAtOrAfterDeltaWithinTheTolerance) {
    PoseTrack track;
    for (const double t : {0.0, 0.5, 1.05, 1.5, 2.3}) track.poses.push_back({t, Pose({t, 0, 0})});
    MatchedTrajectories m{track, track, 0};
    // 0 -> 1.05 (0.05 s late) and 0.5 -> 1.5; 1.05 -> 2.3 is 0.25 s late; 1.5 and 2.3 have none.
    EXPECT_EQ(RelativePoseError(m, TrajectoryEvalConfig{}).num_pairs, 2);
    TrajectoryEvalConfig loose;
    loose.rpe_tolerance_s = 0.3;
    EXPECT_EQ(RelativePoseError(m, loose).num_pairs, 3);
}

TEST(TrajectoryMetrics, TooFewPosesNoRpePairAndNanAreErrors) {
    const TrajectoryEvalConfig config;
    try {
        EvaluateTrajectory(Line(1.0), Track(0.1, [](double t) { return Pose({t, 0, 0}); }), config);
        ADD_FAILURE() << "2 poses evaluated";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("at least 3"), std::string::npos) << error.what();
    }
    const PoseTrack short_track = Track(0.5, [](double t) { return Pose({t, 0, 0}); });
    try {
        EvaluateTrajectory(short_track, short_track, config);
        ADD_FAILURE() << "0.5 s evaluated with a 1 s RPE";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("no pose pair"), std::string::npos)
            << error.what();
    }
    PoseTrack nan_track = Line(1.0);
    nan_track.poses[3].pose.translation().y() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(EvaluateTrajectory(Line(1.0), nan_track, config), std::invalid_argument);
    EXPECT_THROW(AlignRigid(MatchedTrajectories{}), std::invalid_argument);
}
