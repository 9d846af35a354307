#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/sim/simulated_detector.hpp"

namespace dynobs::sim {
namespace {

/// A 200x100 frame with one agent whose mask is the rectangle [x0, x0 + w) x [y0, y0 + h).
RenderedFrame FrameWithAgent(int x0, int y0, int w, int h, const std::string& kind = "person") {
    RenderedFrame f;
    f.instance = cv::Mat::zeros(100, 200, CV_16U);
    f.instance(cv::Rect(x0, y0, w, h)).setTo(1);
    AgentState a;
    a.kind = kind, a.visible_fraction = 1.0, a.in_fov = true;
    f.agents.push_back(a);
    return f;
}

SimulatedDetectorConfig Perfect() {
    SimulatedDetectorConfig c;
    c.miss_rate = 0.0, c.false_positive_rate = 0.0, c.box_noise_px = 0.0;
    return c;
}

TEST(SimulatedDetector, DefaultsAreTheDocumentedOnesAndValid) {
    const SimulatedDetectorConfig c;
    EXPECT_DOUBLE_EQ(c.miss_rate, 0.1);
    EXPECT_DOUBLE_EQ(c.false_positive_rate, 0.05);
    EXPECT_DOUBLE_EQ(c.box_noise_px, 3.0);
    EXPECT_EQ(c.min_height_px, 40);
    EXPECT_DOUBLE_EQ(c.min_visible_fraction, 0.3);
    EXPECT_EQ(Validate(c), "");
}

TEST(SimulatedDetector, ValidateNamesTheBadField) {
    const auto expect_bad = [](void (*edit)(SimulatedDetectorConfig&), const char* field) {
        SimulatedDetectorConfig c;
        edit(c);
        EXPECT_NE(Validate(c).find(field), std::string::npos) << field << ": " << Validate(c);
    };
    expect_bad([](SimulatedDetectorConfig& c) { c.miss_rate = 1.5; }, "miss_rate");
    expect_bad([](SimulatedDetectorConfig& c) { c.miss_rate = -0.1; }, "miss_rate");
    expect_bad([](SimulatedDetectorConfig& c) { c.false_positive_rate = -1; }, "false_positive");
    expect_bad([](SimulatedDetectorConfig& c) { c.box_noise_px = -1.0; }, "box_noise_px");
    expect_bad([](SimulatedDetectorConfig& c) { c.min_height_px = 0; }, "min_height_px");
    expect_bad([](SimulatedDetectorConfig& c) { c.min_visible_fraction = 2; }, "min_visible");
    SimulatedDetectorConfig edge;
    edge.miss_rate = 1.0, edge.false_positive_rate = 0.0, edge.box_noise_px = 0.0;
    EXPECT_EQ(Validate(edge), "");
}

TEST(SimulatedDetector, WithoutErrorsTheBoxIsTheMasksBoundingBox) {
    const std::vector<Box2D> boxes =
        SimulateDetections(FrameWithAgent(30, 10, 25, 60), Perfect(), 1, 0);
    ASSERT_EQ(boxes.size(), 1u);
    EXPECT_FLOAT_EQ(boxes[0].x, 30.f);
    EXPECT_FLOAT_EQ(boxes[0].y, 10.f);
    EXPECT_FLOAT_EQ(boxes[0].w, 25.f);
    EXPECT_FLOAT_EQ(boxes[0].h, 60.f);
    EXPECT_GE(boxes[0].score, 0.6f);
    EXPECT_LE(boxes[0].score, 1.f);
}

TEST(SimulatedDetector, ObjectsAndUnmaskedPeopleGiveNoBox) {
    EXPECT_TRUE(
        SimulateDetections(FrameWithAgent(30, 10, 25, 60, "object"), Perfect(), 1, 0).empty());
    RenderedFrame f = FrameWithAgent(30, 10, 25, 60);
    f.instance.setTo(0);
    EXPECT_TRUE(SimulateDetections(f, Perfect(), 1, 0).empty());
}

TEST(SimulatedDetector, MissRateOneGivesNoBox) {
    SimulatedDetectorConfig c = Perfect();
    c.miss_rate = 1.0;
    for (int frame = 0; frame < 50; ++frame)
        EXPECT_TRUE(SimulateDetections(FrameWithAgent(30, 10, 25, 60), c, 7, frame).empty());
}

TEST(SimulatedDetector, MissRateIsTheShareOfMissedFrames) {
    SimulatedDetectorConfig c = Perfect();
    c.miss_rate = 0.3;
    const RenderedFrame f = FrameWithAgent(30, 10, 25, 60);
    int hits = 0;
    for (int frame = 0; frame < 2000; ++frame)
        hits += int(SimulateDetections(f, c, 3, frame).size());
    EXPECT_NEAR(hits / 2000.0, 0.7, 0.04);
}

TEST(SimulatedDetector, PeopleBelowTheMinimumHeightOrVisibilityGiveNoBox) {
    SimulatedDetectorConfig c = Perfect();
    c.min_height_px = 40;
    EXPECT_TRUE(SimulateDetections(FrameWithAgent(30, 10, 25, 39), c, 1, 0).empty());
    EXPECT_EQ(SimulateDetections(FrameWithAgent(30, 10, 25, 40), c, 1, 0).size(), 1u);
    RenderedFrame hidden = FrameWithAgent(30, 10, 25, 60);
    hidden.agents[0].visible_fraction = 0.2;
    EXPECT_TRUE(SimulateDetections(hidden, c, 1, 0).empty());
}

TEST(SimulatedDetector, DeterministicPerSeedAndFrame) {
    const SimulatedDetectorConfig c;  // default noise, misses and false positives
    const RenderedFrame f = FrameWithAgent(30, 10, 25, 60);
    const auto same = [](const std::vector<Box2D>& a, const std::vector<Box2D>& b) {
        if (a.size() != b.size()) return false;
        for (size_t i = 0; i < a.size(); ++i)
            if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].w != b[i].w || a[i].h != b[i].h ||
                a[i].score != b[i].score)
                return false;
        return true;
    };
    int other_frame_differs = 0, other_seed_differs = 0;
    for (int frame = 0; frame < 20; ++frame) {
        const std::vector<Box2D> boxes = SimulateDetections(f, c, 5, frame);
        EXPECT_TRUE(same(boxes, SimulateDetections(f, c, 5, frame))) << frame;
        other_frame_differs += !same(boxes, SimulateDetections(f, c, 5, frame + 1));
        other_seed_differs += !same(boxes, SimulateDetections(f, c, 6, frame));
    }
    EXPECT_GE(other_frame_differs, 18);
    EXPECT_GE(other_seed_differs, 18);
}

TEST(SimulatedDetector, BoxNoiseHasTheConfiguredSpread) {
    SimulatedDetectorConfig c = Perfect();
    c.box_noise_px = 2.0;
    const RenderedFrame f = FrameWithAgent(50, 20, 30, 60);
    double sum_sq = 0.0;
    int n = 0;
    for (int frame = 0; frame < 1000; ++frame)
        for (const Box2D& b : SimulateDetections(f, c, 2, frame))
            sum_sq += (b.x - 50) * (b.x - 50), ++n;
    ASSERT_EQ(n, 1000);
    EXPECT_NEAR(std::sqrt(sum_sq / n), 2.0, 0.2);
}

TEST(SimulatedDetector, FalsePositivesLieInsideTheImageAtTheConfiguredRate) {
    SimulatedDetectorConfig c = Perfect();
    c.false_positive_rate = 2.0;
    c.box_noise_px = 50.0;  // the true boxes are clipped to the image too
    const RenderedFrame f = FrameWithAgent(0, 0, 20, 100);
    int boxes = 0;
    for (int frame = 0; frame < 500; ++frame) {
        for (const Box2D& b : SimulateDetections(f, c, 11, frame)) {
            ++boxes;
            EXPECT_GE(b.x, 0.f);
            EXPECT_GE(b.y, 0.f);
            EXPECT_GE(b.w, 1.f);
            EXPECT_GE(b.h, 1.f);
            EXPECT_LE(b.x + b.w, 200.f);
            EXPECT_LE(b.y + b.h, 100.f);
            EXPECT_GE(b.score, 0.4f);
            EXPECT_LE(b.score, 1.f);
        }
    }
    EXPECT_NEAR((boxes - 500) / 500.0, 2.0, 0.2);  // one true box per frame + Poisson(2)
}

}  // namespace
}  // namespace dynobs::sim
