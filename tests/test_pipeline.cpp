/// The pipeline's logic on perfect depth: the simulator's depth image replaces stereo matching,
/// so any failure here is in filtering, clustering, tracking, voting or motion estimation.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core/utility.hpp>

#include "dynobs/core/config_error.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "sim_harness.hpp"

namespace dynobs {
namespace {

TEST(Pipeline, DefaultConfigIsValid) { EXPECT_EQ(Validate(PipelineConfig{}), ""); }

TEST(Pipeline, ValidateNamesTheSectionOfABadField) {
    PipelineConfig c;
    c.filter.voxel_size_m = -1.0;
    EXPECT_EQ(Validate(c).rfind("filter.", 0), 0u) << Validate(c);
    c = PipelineConfig{};
    c.motion.kalman.measurement_noise_m = 0.0;
    EXPECT_EQ(Validate(c).rfind("motion.kalman.", 0), 0u) << Validate(c);
    c = PipelineConfig{};
    c.num_threads = 0;
    EXPECT_NE(Validate(c).find("num_threads"), std::string::npos);
}

/// The message of the ConfigError that make() throws; "" when it throws none.
template <typename Make>
std::string ConfigErrorOf(Make&& make) {
    try {
        make();
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

// Validation is no assert: it holds in the Release build the tests run in (NDEBUG defined).
TEST(Pipeline, ABadConfigThrowsConfigErrorNamingTheFieldInEveryBuild) {
    PipelineConfig c;
    c.cost_grid.resolution_m = -0.1;
    const std::string message = ConfigErrorOf([&] { Pipeline pipeline(c); });
    EXPECT_EQ(message.rfind("cost_grid.resolution_m", 0), 0u) << message;
    c = PipelineConfig{};
    c.classification.tau_s = std::nan("");
    EXPECT_EQ(ConfigErrorOf([&] { Pipeline pipeline(c); }).rfind("classification.tau_s", 0), 0u);
    EXPECT_EQ(ConfigErrorOf([] { Pipeline pipeline(PipelineConfig{}); }), "");
}

TEST(Pipeline, ModulesWithAConfigThrowConfigErrorToo) {
    StereoConfig stereo;
    stereo.num_disparities = 17;
    EXPECT_EQ(ConfigErrorOf([&] { SgbmDisparity d(stereo); }).rfind("stereo.num_disparities", 0),
              0u);
    CostGridConfig grid;
    grid.width_cells = 0;
    EXPECT_EQ(ConfigErrorOf([&] { CostGrid g(grid); }).rfind("cost_grid.width_cells", 0), 0u);
}

TEST(Pipeline, LeavesOpenCvsProcessWideThreadPoolAlone) {
    const int before = cv::getNumThreads();
    PipelineConfig c;
    c.num_threads = before == 1 ? 3 : 1;
    const Pipeline pipeline(c);
    EXPECT_EQ(cv::getNumThreads(), before);
}

TEST(Pipeline, MovingObjectIsOneDynamicTrackOnPerfectDepth) {
    const sim::Simulator sim(sim::EndToEndScene(), 3);
    ASSERT_FALSE(sim.scene().boxes.empty());
    const sim::StaticBox& box = sim.scene().boxes.front();
    const Eigen::Vector2d box_xy = (0.5 * (box.min + box.max)).head<2>();
    const test::SceneScore score = test::RunScene(sim, PipelineConfig{}, true, box_xy, 1.0);
    ASSERT_EQ(score.agents.size(), 1u);
    const test::ObjectScore& agent = score.agents.begin()->second;
    ASSERT_GT(agent.frames_scored, 20);
    EXPECT_GE(agent.frames_dynamic, 0.8 * agent.frames_scored);
    EXPECT_EQ(agent.track_ids.size(), 1u);
    // The track's velocity within 0.1 m/s of the truth. Single frames are noisier: the centroid
    // of the visible surfaces shifts as the view angle changes (more or less of a side shows).
    EXPECT_LE(agent.MeanVelocityError(), 0.1);
    EXPECT_LE(agent.MedianVelocityError(), 0.15);
    EXPECT_LE(agent.MaxVelocityError(), 0.35);
    EXPECT_TRUE(score.stray_dynamic_tracks.empty()) << score.stray_dynamic_tracks.size();
    ASSERT_GT(score.static_box_frames, 20);
    EXPECT_GE(score.static_box_static, 0.9 * score.static_box_frames);
}

}  // namespace
}  // namespace dynobs
