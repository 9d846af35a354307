/// The whole pipeline, stereo matching included, on a rendered sequence with a moving camera, a
/// moving object and a static one (issue 2's end-to-end test).
#include <gtest/gtest.h>

#include "sim_harness.hpp"

namespace dynobs {
namespace {

TEST(EndToEnd, MovingObjectIsTheOnlyDynamicTrackAndItsVelocityIsRight) {
    const test::SceneFrames frames(sim::Simulator(sim::EndToEndScene(), 11));
    const sim::StaticBox& box = frames.sim().scene().boxes.front();
    const Eigen::Vector2d box_xy = (0.5 * (box.min + box.max)).head<2>();
    const test::SceneScore score = test::RunScene(frames, PipelineConfig{}, false, box_xy, 1.0);
    ASSERT_EQ(score.agents.size(), 1u);
    const test::ObjectScore& agent = score.agents.begin()->second;
    ASSERT_GT(agent.frames_scored, 20);
    EXPECT_GE(agent.frames_dynamic, 0.8 * agent.frames_scored);
    EXPECT_EQ(agent.track_ids.size(), 1u) << "the moving object must keep one track";
    // The track's velocity within 0.1 m/s of the truth. Single frames are noisier: the centroid
    // of the visible surfaces shifts as the view angle changes (more or less of a side shows).
    EXPECT_LE(agent.MeanVelocityError(), 0.1);
    EXPECT_LE(agent.MedianVelocityError(), 0.15);
    EXPECT_LE(agent.MaxVelocityError(), 0.35);
    EXPECT_TRUE(score.stray_dynamic_tracks.empty())
        << score.stray_dynamic_tracks.size() << " dynamic tracks match no moving object";
    ASSERT_GT(score.static_box_frames, 20);
    EXPECT_GE(score.static_box_static, 0.9 * score.static_box_frames);
}

}  // namespace
}  // namespace dynobs
