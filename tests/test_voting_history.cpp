#include <gtest/gtest.h>

#include "dynobs/core/voting_history.hpp"

namespace dynobs {
namespace {

ClassifierFrame FrameAt(double time_s) {
    ClassifierFrame f;
    f.time_s = time_s;
    return f;
}

/// A history of frames at `rate_hz` from t = 0 for `count` frames.
VotingHistory HistoryAt(double rate_hz, int count, double delta_s = 0.4) {
    VotingHistory h(delta_s);
    for (int i = 0; i < count; ++i) h.Remember(FrameAt(i / rate_hz));
    return h;
}

TEST(VotingHistory, PicksTheFrameWhoseAgeIsClosestToDelta) {
    // At 13.5 Hz the frames 0.370 s and 0.444 s old surround delta = 0.4 s: the nearer one wins
    // (not the newest frame at least delta old).
    const VotingHistory h = HistoryAt(13.5, 20);
    const double now = 20 / 13.5;
    const ClassifierFrame* f = h.Select(now);
    ASSERT_NE(f, nullptr);
    EXPECT_NEAR(now - f->time_s, 5 / 13.5, 1e-12);
}

TEST(VotingHistory, AcceptsOnlyAgesWithinHalfToTwiceDelta) {
    VotingHistory h(0.4);
    h.Remember(FrameAt(0.0));
    EXPECT_EQ(h.Select(0.19), nullptr);  // younger than 0.5 delta
    EXPECT_NE(h.Select(0.2), nullptr);
    EXPECT_NE(h.Select(0.8), nullptr);
    EXPECT_EQ(h.Select(0.81), nullptr);  // older than 2 delta
}

TEST(VotingHistory, EquallyCloseFramesGiveTheOlder) {
    VotingHistory h(0.5);
    h.Remember(FrameAt(0.0));
    h.Remember(FrameAt(0.5));
    ASSERT_NE(h.Select(0.75), nullptr);
    EXPECT_EQ(h.Select(0.75)->time_s, 0.0);  // 0.75 s and 0.25 s old: both 0.25 s from delta
    VotingHistory g(0.4);
    g.Remember(FrameAt(0.25));
    g.Remember(FrameAt(0.75));
    ASSERT_NE(g.Select(1.0), nullptr);
    EXPECT_EQ(g.Select(1.0)->time_s, 0.75);  // 0.25 s old is 0.15 s from delta, 0.75 s old 0.35
}

TEST(VotingHistory, ForgetsFramesOlderThanTwiceDelta) {
    const VotingHistory h = HistoryAt(10.0, 30);  // 0.0 .. 2.9 s
    ASSERT_FALSE(h.frames().empty());
    EXPECT_NEAR(h.frames().back().time_s - h.frames().front().time_s, 0.8, 1e-9);
    EXPECT_EQ(h.frames().size(), 9u);
}

TEST(VotingHistory, ClearForgetsEverything) {
    VotingHistory h = HistoryAt(20.0, 10);
    h.Clear();
    EXPECT_TRUE(h.frames().empty());
    EXPECT_EQ(h.Select(1.0), nullptr);
}

}  // namespace
}  // namespace dynobs
