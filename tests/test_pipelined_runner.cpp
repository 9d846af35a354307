#include "dynobs/pipeline/pipelined_runner.hpp"

#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sim_harness.hpp"

namespace dynobs {
namespace {

/// Frames of the end-to-end scene (seed 3, the shared rendering) with perfect depth, read or
/// rendered on demand by the source.
struct Source {
    const test::SceneFrames* frames{nullptr};
    test::RenderedDepthDisparity* disparity{nullptr};
    int next_index{0};
    int num_frames{24};
    std::optional<StereoFrame> operator()() {
        if (next_index >= num_frames) return std::nullopt;
        const sim::RenderedFrame f = frames->Render(next_index++);
        const PinholeCamera camera = frames->sim().camera();
        disparity->SetDepth(f.depth, camera);
        return StereoFrame{f.time_s, f.left, f.right, camera, f.T_world_camera, true, {}, ""};
    }
};

/// A detector whose one box depends on the image it reads (its mean grey level), so that a
/// detector thread that read the wrong frame or a torn image would change the results.
class MeanLevelDetector : public PeopleDetector {
public:
    std::vector<Box2D> Detect(const cv::Mat& image) override {
        const double level = cv::mean(image)[0];
        Box2D box;
        box.x = static_cast<float>(level);
        box.y = 10.0f;
        box.w = 40.0f;
        box.h = 90.0f;
        box.score = 0.9f;
        return {box};
    }
};

std::unique_ptr<PeopleDetector> DetectorIf(bool with_detector) {
    if (!with_detector) return nullptr;
    return std::make_unique<MeanLevelDetector>();
}

/// The config with the detector on every n-th frame.
PipelineConfig DetectingEvery(int n) {
    PipelineConfig config;
    config.people_detector.every_n_frames = n;
    return config;
}

std::vector<FrameResult> RunSequential(const test::SceneFrames& frames, int num_frames,
                                       bool with_detector, int detect_every_n = 1) {
    auto* disparity = new test::RenderedDepthDisparity;
    Pipeline pipeline(DetectingEvery(detect_every_n), std::unique_ptr<DisparitySource>(disparity),
                      DetectorIf(with_detector));
    Source source{&frames, disparity, 0, num_frames};
    std::vector<FrameResult> results;
    while (auto frame = source()) results.push_back(pipeline.Process(*frame));
    return results;
}

/// The pipelined run (stereo of frame t+1 on a worker beside the core of frame t, and the
/// detector on its own thread when there is one) against the one-thread run; also the test
/// that ThreadSanitizer runs (docs/RELIABILITY.md).
void ExpectPipelinedEqualsSequential(bool with_detector, int detect_every_n = 1) {
    const test::SceneFrames frames("end_to_end_3");
    const std::vector<FrameResult> expected =
        RunSequential(frames, 24, with_detector, detect_every_n);
    auto* disparity = new test::RenderedDepthDisparity;
    Pipeline pipeline(DetectingEvery(detect_every_n), std::unique_ptr<DisparitySource>(disparity),
                      DetectorIf(with_detector));
    Source source{&frames, disparity, 0, 24};
    std::vector<FrameResult> got;
    std::vector<double> latencies;
    const int n = RunPipelined(pipeline, std::ref(source),
                               [&](const StereoFrame&, const FrameResult& r, const FrameTiming& t) {
                                   got.push_back(r);
                                   latencies.push_back(t.latency_ms);
                               });
    ASSERT_EQ(n, 24);
    ASSERT_EQ(got.size(), expected.size());
    for (size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].time_s, expected[i].time_s);
        EXPECT_EQ(got[i].filtered, expected[i].filtered);
        ASSERT_EQ(got[i].objects.size(), expected[i].objects.size()) << "frame " << i;
        for (size_t k = 0; k < got[i].objects.size(); ++k) {
            EXPECT_EQ(got[i].objects[k].track_id, expected[i].objects[k].track_id);
            EXPECT_EQ(got[i].objects[k].object_class, expected[i].objects[k].object_class);
            EXPECT_EQ(got[i].objects[k].velocity, expected[i].objects[k].velocity);
        }
        ASSERT_EQ(got[i].people.size(), expected[i].people.size()) << "frame " << i;
        for (size_t k = 0; k < got[i].people.size(); ++k)
            EXPECT_EQ(got[i].people[k].x, expected[i].people[k].x) << "frame " << i;
        EXPECT_GT(latencies[i], 0.0);
    }
}

TEST(PipelinedRunner, GivesTheSameResultsAsSequentialProcessing) {
    ExpectPipelinedEqualsSequential(false);
}

TEST(PipelinedRunner, WithADetectorThreadGivesTheSameResultsAsSequentialProcessing) {
    ExpectPipelinedEqualsSequential(true);
}

TEST(PipelinedRunner, WithTheDetectorOnEveryOtherFrameGivesTheSameResultsAsSequentialProcessing) {
    ExpectPipelinedEqualsSequential(true, 2);
}

TEST(PipelinedRunner, ErrorOfTheSourceReachesTheCaller) {
    Pipeline pipeline(PipelineConfig{});
    int calls = 0;
    const FrameSource failing = [&]() -> std::optional<StereoFrame> {
        if (++calls == 1) throw std::runtime_error("frame 0: unreadable");
        return std::nullopt;
    };
    EXPECT_THROW(RunPipelined(pipeline, failing, [](auto&&...) {}), std::runtime_error);
}

TEST(PipelinedRunner, EmptySourceProcessesNothing) {
    Pipeline pipeline(PipelineConfig{});
    int sunk = 0;
    EXPECT_EQ(RunPipelined(pipeline, [] { return std::optional<StereoFrame>(); },
                           [&](auto&&...) { ++sunk; }),
              0);
    EXPECT_EQ(sunk, 0);
}

}  // namespace
}  // namespace dynobs
