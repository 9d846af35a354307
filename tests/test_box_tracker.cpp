#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynobs/core/box_tracker.hpp"

namespace dynobs {
namespace {

Box2D Box(float x, float y, float w = 40.f, float h = 100.f) {
    Box2D b;
    b.x = x;
    b.y = y;
    b.w = w;
    b.h = h;
    return b;
}

TEST(BoxTracker, DefaultsAreValid) {
    const BoxTrackerConfig c;
    EXPECT_DOUBLE_EQ(c.min_iou, 0.3);
    EXPECT_DOUBLE_EQ(c.max_age_s, 0.5);
    EXPECT_EQ(Validate(c), "");
}

TEST(BoxTracker, ValidateRejectsMinIouOutsideZeroToOne) {
    for (const double v : {0.0, -0.1, 1.1, std::nan("")}) {
        BoxTrackerConfig c;
        c.min_iou = v;
        EXPECT_NE(Validate(c).find("min_iou"), std::string::npos) << v;
    }
    BoxTrackerConfig c;
    c.min_iou = 1.0;
    EXPECT_EQ(Validate(c), "");
}

TEST(BoxTracker, ValidateRejectsNonPositiveOrInfiniteMaxAge) {
    for (const double v : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        BoxTrackerConfig c;
        c.max_age_s = v;
        EXPECT_NE(Validate(c).find("max_age_s"), std::string::npos) << v;
    }
}

TEST(BoxTracker, IouHandCases) {
    EXPECT_DOUBLE_EQ(Iou(Box(10.f, 20.f), Box(10.f, 20.f)), 1.0);  // identical
    EXPECT_DOUBLE_EQ(Iou(Box(0.f, 0.f), Box(100.f, 0.f)), 0.0);    // disjoint
    EXPECT_DOUBLE_EQ(Iou(Box(0.f, 0.f), Box(40.f, 0.f)), 0.0);     // touching edges
    // Shifted by half its width: intersection 1/2, union 3/2 of one box.
    EXPECT_NEAR(Iou(Box(0.f, 0.f), Box(20.f, 0.f)), 1.0 / 3.0, 1e-12);
    // A box inside one four times its area.
    EXPECT_NEAR(Iou(Box(0.f, 0.f, 20.f, 50.f), Box(0.f, 0.f, 40.f, 100.f)), 0.25, 1e-12);
}

TEST(BoxTracker, IouIsSymmetricAndZeroForEmptyBoxes) {
    EXPECT_DOUBLE_EQ(Iou(Box(0.f, 0.f), Box(13.f, 7.f)), Iou(Box(13.f, 7.f), Box(0.f, 0.f)));
    EXPECT_EQ(Iou(Box(0.f, 0.f, 0.f, 100.f), Box(0.f, 0.f)), 0.0);
    EXPECT_EQ(Iou(Box(0.f, 0.f, 0.f, 0.f), Box(0.f, 0.f, 0.f, 0.f)), 0.0);
    EXPECT_EQ(Iou(Box(0.f, 0.f, -10.f, 100.f), Box(-10.f, 0.f)), 0.0);
}

TEST(BoxTracker, FirstFrameGivesNewIdsInInputOrder) {
    BoxTracker tracker{BoxTrackerConfig{}};
    Box2D pre = Box(300.f, 0.f);
    pre.track_id = 42;  // ignored: ids come from the tracker
    const std::vector<Box2D> out = tracker.Update(0.0, {Box(0.f, 0.f), Box(100.f, 0.f), pre});
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[0].track_id, 0);
    EXPECT_EQ(out[1].track_id, 1);
    EXPECT_EQ(out[2].track_id, 2);
    EXPECT_FLOAT_EQ(out[1].x, 100.f);
}

TEST(BoxTracker, BoxMovingFivePixelsAFrameKeepsItsId) {
    BoxTracker tracker{BoxTrackerConfig{}};
    for (int k = 0; k < 40; ++k) {
        const auto out = tracker.Update(0.05 * k, {Box(5.f * static_cast<float>(k), 10.f)});
        ASSERT_EQ(out.size(), 1u);
        EXPECT_EQ(out[0].track_id, 0) << "frame " << k;
    }
}

TEST(BoxTracker, TwoBoxesKeepTheirIdsWhateverTheInputOrder) {
    BoxTracker tracker{BoxTrackerConfig{}};
    const auto first = tracker.Update(0.0, {Box(0.f, 0.f), Box(200.f, 0.f)});
    const auto second = tracker.Update(0.05, {Box(205.f, 0.f), Box(5.f, 0.f)});
    EXPECT_EQ(second[0].track_id, first[1].track_id);
    EXPECT_EQ(second[1].track_id, first[0].track_id);
}

TEST(BoxTracker, BoxAppearingElsewhereGetsANewId) {
    BoxTracker tracker{BoxTrackerConfig{}};
    tracker.Update(0.0, {Box(0.f, 0.f)});
    const auto out = tracker.Update(0.05, {Box(3.f, 0.f), Box(400.f, 50.f)});
    EXPECT_EQ(out[0].track_id, 0);
    EXPECT_EQ(out[1].track_id, 1);
}

TEST(BoxTracker, BelowMinIouStartsANewTrack) {
    BoxTracker tracker{BoxTrackerConfig{}};
    tracker.Update(0.0, {Box(0.f, 0.f)});
    // Shift 24 of 40 px: IoU = 16 / 64 = 0.25 < 0.3.
    EXPECT_EQ(tracker.Update(0.05, {Box(24.f, 0.f)})[0].track_id, 1);
}

TEST(BoxTracker, EachTrackContinuesAtMostOnceHighestIouWins) {
    BoxTracker tracker{BoxTrackerConfig{}};
    tracker.Update(0.0, {Box(0.f, 0.f)});
    // Both overlap track 0; the better one (IoU 0.82 vs 0.54) keeps it, the other is new.
    const auto out = tracker.Update(0.05, {Box(12.f, 0.f), Box(4.f, 0.f)});
    EXPECT_EQ(out[1].track_id, 0);
    EXPECT_EQ(out[0].track_id, 1);
}

TEST(BoxTracker, IdSurvivesAShortGapButNotALongOne) {
    BoxTracker tracker{BoxTrackerConfig{}};
    tracker.Update(0.0, {Box(0.f, 0.f)});
    tracker.Update(0.1, {});
    tracker.Update(0.2, {});
    EXPECT_EQ(tracker.Update(0.3, {Box(2.f, 0.f)})[0].track_id, 0);  // 0.3 s gap <= 0.5 s
    for (int k = 1; k <= 5; ++k) tracker.Update(0.3 + 0.1 * k, {});
    EXPECT_EQ(tracker.Update(0.9, {Box(2.f, 0.f)})[0].track_id, 1);  // 0.6 s gap > 0.5 s
}

TEST(BoxTracker, ExpiryDoesNotNeedEmptyFrames) {
    BoxTracker tracker{BoxTrackerConfig{}};
    tracker.Update(0.0, {Box(0.f, 0.f)});
    EXPECT_EQ(tracker.Update(0.6, {Box(0.f, 0.f)})[0].track_id, 1);
    EXPECT_EQ(tracker.Update(0.9, {Box(0.f, 0.f)})[0].track_id, 1);
}

TEST(BoxTracker, IdsAreNeverReused) {
    BoxTracker tracker{BoxTrackerConfig{}};
    for (int k = 0; k < 5; ++k) {
        const auto out = tracker.Update(1.0 * k, {Box(0.f, 0.f)});  // every track expires
        EXPECT_EQ(out[0].track_id, k);
    }
}

TEST(BoxTracker, CarryMovesTheLastBoxesOnAtTheirImageVelocity) {
    BoxTracker tracker{BoxTrackerConfig{}};
    tracker.Update(0.0, {Box(100.f, 10.f, 40.f, 100.f)});
    // 10 px right, 2 px down and 4 px wider in 0.1 s: 100, 20 and 40 px/s.
    const int id = tracker.Update(0.1, {Box(110.f, 12.f, 44.f, 100.f)})[0].track_id;
    const auto carried = tracker.Carry(0.2);
    ASSERT_EQ(carried.size(), 1u);
    EXPECT_EQ(carried[0].track_id, id);
    EXPECT_NEAR(carried[0].x, 120.f, 1e-4f);
    EXPECT_NEAR(carried[0].y, 14.f, 1e-4f);
    EXPECT_NEAR(carried[0].w, 48.f, 1e-4f);
    EXPECT_NEAR(carried[0].h, 100.f, 1e-4f);
    // Carrying changes nothing: the next detection continues the track from its last box.
    EXPECT_EQ(tracker.Carry(0.2)[0].x, carried[0].x);
    EXPECT_EQ(tracker.Update(0.3, {Box(130.f, 16.f, 52.f, 100.f)})[0].track_id, id);
}

TEST(BoxTracker, CarryKeepsANewTrackStillAndDropsTracksTheLastDetectionMissed) {
    BoxTracker tracker{BoxTrackerConfig{}};
    EXPECT_TRUE(tracker.Carry(0.0).empty());  // before any detection
    tracker.Update(0.0, {Box(0.f, 0.f), Box(300.f, 0.f)});
    const auto out = tracker.Update(0.1, {Box(302.f, 0.f), Box(600.f, 0.f)});  // box 0 missed
    const auto carried = tracker.Carry(0.15);
    ASSERT_EQ(carried.size(), 2u);
    EXPECT_EQ(carried[0].track_id, out[0].track_id);
    EXPECT_NEAR(carried[0].x, 303.f, 1e-4f);  // 20 px/s for 0.05 s
    EXPECT_EQ(carried[1].track_id, out[1].track_id);
    EXPECT_EQ(carried[1].x, 600.f);  // new: no velocity yet
}

TEST(BoxTracker, CarryEndsAfterMaxAge) {
    BoxTracker tracker{BoxTrackerConfig{}};
    tracker.Update(0.0, {Box(0.f, 0.f)});
    EXPECT_EQ(tracker.Carry(0.5).size(), 1u);
    EXPECT_TRUE(tracker.Carry(0.51).empty());
}

TEST(BoxTracker, CarryDropsABoxThatShrankToNothing) {
    BoxTrackerConfig long_lived;
    long_lived.max_age_s = 10.0;
    BoxTracker tracker{long_lived};
    tracker.Update(0.0, {Box(0.f, 0.f, 40.f, 100.f)});
    tracker.Update(0.1, {Box(0.f, 0.f, 38.f, 100.f)});  // IoU 0.95; 20 px/s narrower
    EXPECT_EQ(tracker.Carry(0.1 + 1.8).size(), 1u);    // 2 px wide
    EXPECT_TRUE(tracker.Carry(0.1 + 2.0).empty());     // no width left
}

}  // namespace
}  // namespace dynobs
