/// The pipeline on its own poses (issue 13): a rendered drive without external poses, and the
/// inputs that leave the odometry without anything to follow.
#include <gtest/gtest.h>

#include <functional>

#include "dynobs/core/config_error.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs/sim/renderer.hpp"

namespace dynobs {
namespace {

/// A horizontal grey ramp, a little brighter in each frame (a repeated image is a frozen
/// camera, skipped before the odometry): contrast, but no corner and no stereo match.
cv::Mat Ramp(const cv::Mat& like, int frame) {
    cv::Mat ramp(like.size(), CV_8UC1);
    for (int u = 0; u < ramp.cols; ++u) ramp.col(u).setTo(40 + frame % 40 + u * 170 / ramp.cols);
    return ramp;
}

struct DriveLog {
    std::vector<FrameResult> results;
    std::vector<Eigen::Isometry3d> truth;
    /// The largest error of the estimated positions with the first pose put on the true one [m].
    double MaxError(size_t from = 0) const {
        const Eigen::Isometry3d align = truth[0] * results[0].T_world_camera.inverse();
        double worst = 0.0;
        for (size_t i = from; i < results.size(); ++i) {
            if (results[i].input.skip() || results[i].odometry.initialising) continue;
            worst = std::max(worst, ((align * results[i].T_world_camera).translation() -
                                     truth[i].translation()).norm());
        }
        return worst;
    }
};

/// A rendered frame as a camera without odometry gives it: images, time, camera, no pose.
StereoFrame PoselessFrame(const sim::Simulator& sim, const sim::RenderedFrame& f) {
    StereoFrame frame;
    frame.time_s = f.time_s;
    frame.left = f.left;
    frame.right = f.right;
    frame.camera = sim.camera();
    frame.has_pose = false;
    return frame;
}

/// The first `frames` of DemoScene() (the robot drives at 0.3 m/s, a person crosses from
/// t = 1 s) through a pipeline without external poses; `edit` may change each frame.
DriveLog Drive(int frames, const std::function<void(int, StereoFrame&)>& edit) {
    const sim::Simulator sim(sim::DemoScene(), 3);
    Pipeline pipeline(PipelineConfig{});
    DriveLog log;
    for (int i = 0; i < frames; ++i) {
        const sim::RenderedFrame f = sim.Render(i);
        StereoFrame frame = PoselessFrame(sim, f);
        edit(i, frame);
        log.results.push_back(pipeline.Process(frame));
        log.truth.push_back(f.T_world_camera);
    }
    EXPECT_TRUE(pipeline.estimates_poses());
    return log;
}

TEST(PipelineOdometry, EstimatesItsOwnPosesOnARenderedDriveWithAPersonCrossing) {
    const DriveLog log = Drive(60, [](int, StereoFrame&) {});
    int flagged = 0;
    for (const FrameResult& r : log.results) flagged += r.odometry.flagged;
    EXPECT_EQ(flagged, 0);
    EXPECT_TRUE(log.results[0].odometry.estimated);
    EXPECT_LT(log.MaxError(), 0.03) << "[m] over a 0.9 m drive";
    // The world frame is the ground's: the first pose at the true camera height.
    EXPECT_NEAR(log.results[0].T_world_camera.translation().z(), log.truth[0].translation().z(), 0.02);
    // The person is tracked as moving, the static world is not: with the first pose put on
    // the true one, moving objects are within 1.5 m of the person's path (x = 2.5 .. 4 m).
    int moving_frames = 0;
    const Eigen::Isometry3d align = log.truth[0] * log.results[0].T_world_camera.inverse();
    for (const FrameResult& r : log.results)
        for (const TrackedObject& o : r.objects)
            if (IsMoving(o.object_class)) {
                ++moving_frames;
                const Eigen::Vector3d c = align * o.cluster.centroid.cast<double>();
                EXPECT_GT(c.x(), 1.5) << "t = " << r.time_s;
                EXPECT_LT(c.x(), 5.0) << "t = " << r.time_s;
            }
    EXPECT_GT(moving_frames, 10);
}

TEST(PipelineOdometry, ATexturelessStretchIsFlaggedNotVotedAndSurvived) {
    const DriveLog log = Drive(50, [](int i, StereoFrame& frame) {
        if (i >= 25 && i < 30) {
            frame.left = Ramp(frame.left, i);
            frame.right = Ramp(frame.right, i);
        }
    });
    int flagged = 0;
    for (size_t i = 25; i < 30; ++i) {
        const FrameResult& r = log.results[i];
        flagged += r.odometry.flagged;
        // Not voted at a pose it does not trust: nothing becomes dynamic from it.
        for (const TrackedObject& o : r.objects) EXPECT_EQ(o.votes.num_dynamic, 0) << i;
    }
    EXPECT_GE(flagged, 5);
    // Afterwards the odometry follows again; the constant-velocity prediction bridged the gap.
    int flagged_after = 0;
    for (size_t i = 31; i < log.results.size(); ++i) flagged_after += log.results[i].odometry.flagged;
    EXPECT_LE(flagged_after, 1);
    EXPECT_LT(log.MaxError(), 0.06);
}

TEST(PipelineOdometry, WithoutAnyTextureNoPoseIsMadeUp) {
    const DriveLog log = Drive(10, [](int i, StereoFrame& frame) {
        frame.left = Ramp(frame.left, i);
        frame.right = Ramp(frame.right, i);
    });
    for (const FrameResult& r : log.results) {
        EXPECT_TRUE(r.odometry.initialising || r.odometry.flagged);
        EXPECT_TRUE(r.objects.empty());
    }
}

TEST(PipelineOdometry, ABlackRightImageSkipsEveryFrame) {
    const DriveLog log = Drive(8, [](int, StereoFrame& frame) { frame.right.setTo(0); });
    for (const FrameResult& r : log.results) {
        EXPECT_TRUE(r.input.blank);
        EXPECT_TRUE(r.objects.empty());
    }
}

TEST(PipelineOdometry, AnExternalSourceWithoutAPoseIsAnErrorNamingTheKey) {
    PipelineConfig config;
    config.odometry.source = "external";
    Pipeline pipeline(config);
    const sim::Simulator sim(sim::DemoScene(), 3);
    try {
        pipeline.Process(PoselessFrame(sim, sim.Render(0)));
        FAIL() << "no error";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("odometry.source"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace dynobs
