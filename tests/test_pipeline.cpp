/// The pipeline's logic on perfect depth: the simulator's depth image replaces stereo matching,
/// so any failure here is in filtering, clustering, tracking, voting or motion estimation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <opencv2/core/utility.hpp>

#include "dynobs/core/config_error.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "sim_harness.hpp"
#include "temp_dir.hpp"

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
    const test::SceneFrames frames("end_to_end_3");  // the end-to-end scene, seed 3
    ASSERT_FALSE(frames.sim().scene().boxes.empty());
    const sim::StaticBox& box = frames.sim().scene().boxes.front();
    const Eigen::Vector2d box_xy = (0.5 * (box.min + box.max)).head<2>();
    const test::SceneScore score = test::RunScene(frames, PipelineConfig{}, true, box_xy, 1.0);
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

/// Every field of two rendered frames is the same, bit for bit.
void ExpectSameFrame(const sim::RenderedFrame& a, const sim::RenderedFrame& b) {
    EXPECT_EQ(a.time_s, b.time_s);
    EXPECT_EQ(a.T_world_camera.matrix(), b.T_world_camera.matrix());
    for (const auto& [x, y] : {std::pair(&a.left, &b.left), std::pair(&a.right, &b.right),
                               std::pair(&a.depth, &b.depth),
                               std::pair(&a.instance, &b.instance)}) {
        ASSERT_EQ(x->type(), y->type());
        ASSERT_EQ(x->size(), y->size());
        EXPECT_EQ(std::memcmp(x->data, y->data, x->total() * x->elemSize()), 0);
    }
    ASSERT_EQ(a.agents.size(), b.agents.size());
    for (size_t k = 0; k < a.agents.size(); ++k) {
        EXPECT_EQ(a.agents[k].id, b.agents[k].id);
        EXPECT_EQ(a.agents[k].kind, b.agents[k].kind);
        EXPECT_EQ(a.agents[k].position, b.agents[k].position);
        EXPECT_EQ(a.agents[k].velocity, b.agents[k].velocity);
        EXPECT_EQ(a.agents[k].visible_fraction, b.agents[k].visible_fraction);
        EXPECT_EQ(a.agents[k].in_fov, b.agents[k].in_fov);
    }
}

// The tests on the shared rendering see exactly what the simulator renders: a frame file holds
// a frame exactly, and the shared copy (under ctest) holds the frames of the simulator built now.
TEST(SceneFrames, TheSharedRenderingIsExactlyWhatTheSimulatorRenders) {
    const test::SceneFrames frames("end_to_end_3");
    const sim::Simulator& sim = frames.sim();
    const test::TempDir dir("scene_frames");
    for (const int i : {0, 41, sim.num_frames() - 1}) {
        SCOPED_TRACE(i);
        const sim::RenderedFrame rendered = sim.Render(i);
        ASSERT_FALSE(rendered.agents.empty());
        ExpectSameFrame(frames.Render(i), rendered);
        test::WriteFrameFile(dir.path / "f.frame", rendered);
        ExpectSameFrame(test::ReadFrameFile(dir.path / "f.frame"), rendered);
    }
    EXPECT_THROW(test::ReadFrameFile(dir.Write("bad.frame", "DYNFRM01 short")), std::runtime_error);
}

/// Issue 12's reactions to faulty input, on perfect depth: frames 0..end-1 of the end-to-end
/// scene (seed 3, the shared rendering), frame i replaced by edit(i, frame) (nullopt: the frame
/// is lost).
class FaultyInput : public ::testing::Test {
protected:
    using Edit = std::function<std::optional<StereoFrame>(int, StereoFrame)>;
    FaultyInput() : frames_("end_to_end_3") {}
    std::vector<FrameResult> Run(int end, const Edit& edit) {
        auto* depth = new test::RenderedDepthDisparity;
        Pipeline pipeline(PipelineConfig{}, std::unique_ptr<DisparitySource>(depth));
        std::vector<FrameResult> results;
        const PinholeCamera camera = frames_.sim().camera();
        for (int i = 0; i < end; ++i) {
            const sim::RenderedFrame f = frames_.Render(i);
            const std::optional<StereoFrame> frame =
                edit(i, StereoFrame{f.time_s, f.left, f.right, camera, f.T_world_camera, true,
                                    {}, ""});
            if (!frame) continue;
            // The depth of the frame whose images are shown.
            const auto repeat = shown_.find(i);
            depth->SetDepth(repeat == shown_.end() ? f.depth : frames_.Render(repeat->second).depth,
                            camera);
            results.push_back(pipeline.Process(*frame));
        }
        return results;
    }
    /// Votes cast by the objects of a result.
    static int Votes(const FrameResult& r) {
        int n = 0;
        for (const TrackedObject& o : r.objects) n += o.votes.num_static + o.votes.num_dynamic;
        return n;
    }
    test::SceneFrames frames_;
    std::map<int, int> shown_;  ///< frame -> the earlier frame whose images it repeats
};

TEST_F(FaultyInput, ARepeatedFrameIsSkippedAndTheTracksGoOn) {
    shown_[25] = 24;
    const std::vector<FrameResult> r = Run(27, [&](int i, StereoFrame f) -> std::optional<StereoFrame> {
        if (i == 25) {
            const sim::RenderedFrame repeat = frames_.Render(24);
            f.left = repeat.left;
            f.right = repeat.right;
        }
        return f;
    });
    ASSERT_EQ(r.size(), 27u);
    EXPECT_TRUE(r[25].input.frozen);
    EXPECT_TRUE(r[25].objects.empty());
    EXPECT_TRUE(r[25].filtered.empty());
    ASSERT_FALSE(r[26].input.skip());
    ASSERT_FALSE(r[26].objects.empty());
    EXPECT_GT(Votes(r[26]), 0);
    // The frame after the repeat continues the tracks of the frame before it.
    std::set<int> before, after;
    for (const TrackedObject& o : r[24].objects) before.insert(o.track_id);
    for (const TrackedObject& o : r[26].objects) after.insert(o.track_id);
    EXPECT_EQ(before, after);
}

TEST_F(FaultyInput, APoseJumpClearsTheVotingHistory) {
    const std::vector<FrameResult> r = Run(30, [](int i, StereoFrame f) -> std::optional<StereoFrame> {
        if (i >= 28) f.T_world_camera.pretranslate(Eigen::Vector3d(0.0, 0.5, 0.0));
        return f;
    });
    EXPECT_GT(Votes(r[27]), 0);
    EXPECT_TRUE(r[28].input.pose_jump);
    EXPECT_FALSE(r[28].objects.empty());  // the frame itself is used, as the new reference
    EXPECT_EQ(Votes(r[28]), 0);
    EXPECT_EQ(Votes(r[29]), 0);  // nothing of before the jump is within delta
}

TEST_F(FaultyInput, NoVotesAcrossATimeGap) {
    const std::vector<FrameResult> r = Run(30, [](int i, StereoFrame f) -> std::optional<StereoFrame> {
        if (i >= 24 && i < 28) return std::nullopt;  // 0.25 s lost
        return f;
    });
    ASSERT_EQ(r.size(), 26u);
    EXPECT_GT(Votes(r[23]), 0);
    EXPECT_TRUE(r[24].input.time_gap);
    EXPECT_FALSE(r[24].objects.empty());
    EXPECT_EQ(Votes(r[24]), 0);
}

TEST_F(FaultyInput, ABlackRightImageIsSkipped) {
    const std::vector<FrameResult> r = Run(26, [](int i, StereoFrame f) -> std::optional<StereoFrame> {
        if (i == 24) f.right = cv::Mat::zeros(f.right.size(), f.right.type());
        return f;
    });
    EXPECT_TRUE(r[24].input.blank);
    EXPECT_TRUE(r[24].objects.empty());
    EXPECT_FALSE(r[25].input.skip());
    EXPECT_GT(Votes(r[25]), 0);
}

/// Frames 0..frames-1 of `scene` through `pipeline`, on the perfect depth of `depth` (the
/// pipeline's disparity source).
std::vector<FrameResult> ProcessScene(Pipeline& pipeline, test::RenderedDepthDisparity& depth,
                                      const test::SceneFrames& scene, int frames) {
    const PinholeCamera camera = scene.sim().camera();
    std::vector<FrameResult> results;
    for (int i = 0; i < frames; ++i) {
        const sim::RenderedFrame f = scene.Render(i);
        depth.SetDepth(f.depth, camera);
        results.push_back(pipeline.Process(
            StereoFrame{f.time_s, f.left, f.right, camera, f.T_world_camera, true, {}, ""}));
    }
    return results;
}

/// A detector whose one box moves 30 px right at every call.
class MovingBoxDetector final : public PeopleDetector {
public:
    std::vector<Box2D> Detect(const cv::Mat&) override {
        Box2D box;
        box.x = 100.f + 30.f * static_cast<float>(calls++);
        box.y = 50.f;
        box.w = 60.f;
        box.h = 150.f;
        return {box};
    }
    int calls{0};
};

TEST(Pipeline, DetectorOnEveryThirdFrameAndTheBoxTrackerCarriesItsBoxesBetween) {
    const test::SceneFrames frames("end_to_end_3");
    auto* depth = new test::RenderedDepthDisparity;
    auto* detector = new MovingBoxDetector;
    PipelineConfig config;
    config.people_detector.every_n_frames = 3;
    Pipeline pipeline(config, std::unique_ptr<DisparitySource>(depth),
                      std::unique_ptr<PeopleDetector>(detector));
    const std::vector<FrameResult> r = ProcessScene(pipeline, *depth, frames, 10);
    EXPECT_EQ(detector->calls, 4);  // frames 0, 3, 6 and 9
    const double frame_s = r[1].time_s - r[0].time_s;
    for (int i = 0; i < 10; ++i) {
        SCOPED_TRACE(i);
        ASSERT_EQ(r[i].people.size(), 1u);
        EXPECT_EQ(r[i].people[0].track_id, 0);
        // Detected at 10 px a frame; carried still until a second detection gives the velocity.
        const float expected = i < 3 ? 100.f : 100.f + 10.f * static_cast<float>(i);
        EXPECT_NEAR(r[i].people[0].x, expected, 1e-3f);
        EXPECT_NEAR(r[i].time_s - r[0].time_s, frame_s * i, 1e-9);  // evenly spaced frames
    }
}

/// A detector that sees one box on its first `detections` calls only.
class EarlyBoxDetector final : public PeopleDetector {
public:
    EarlyBoxDetector(Box2D box, int detections) : box_(box), detections_(detections) {}
    std::vector<Box2D> Detect(const cv::Mat&) override {
        if (calls_++ >= detections_) return {};
        return {box_};
    }

private:
    Box2D box_;
    int detections_;
    int calls_{0};
};

/// Whether any object of the first `frames` frames is a person (Section III-F's gamma), with a
/// box over the scene's static box on the detector's first `detections` calls.
bool AnyPerson(int detect_every_n, int detections, int frames) {
    const test::SceneFrames scene("end_to_end_3");
    const PinholeCamera camera = scene.sim().camera();
    const sim::StaticBox& object = scene.sim().scene().boxes.front();
    const Eigen::Vector3f centre = (0.5 * (object.min + object.max)).cast<float>();
    const auto uv = camera.Project(scene.Render(0).T_world_camera.inverse().cast<float>() * centre);
    EXPECT_TRUE(uv.has_value());
    if (!uv) return false;
    Box2D box;
    box.x = uv->x() - 40.f;
    box.y = uv->y() - 80.f;
    box.w = 80.f;
    box.h = 160.f;
    auto* depth = new test::RenderedDepthDisparity;
    PipelineConfig config;
    config.people_detector.every_n_frames = detect_every_n;
    Pipeline pipeline(config, std::unique_ptr<DisparitySource>(depth),
                      std::make_unique<EarlyBoxDetector>(box, detections));
    bool person = false;
    for (const FrameResult& r : ProcessScene(pipeline, *depth, scene, frames))
        for (const TrackedObject& o : r.objects) person |= o.object_class == ObjectClass::kPerson;
    return person;
}

TEST(Pipeline, CarriedBoxesAreNoDetectionsForTheAssociationFrequency) {
    // Two detections within a second pass gamma = 1.5 / s; one detection carried to the next
    // frame must not.
    ASSERT_TRUE(AnyPerson(1, 2, 6));
    EXPECT_FALSE(AnyPerson(2, 1, 6));
}

}  // namespace
}  // namespace dynobs
