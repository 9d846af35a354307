#include "dynobs/core/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace dynobs {
namespace {

using Centroids = std::vector<Eigen::Vector3f>;

/// Oracle: repeatedly takes the globally closest unused pair within the gate (O(n^3)).
std::vector<int> NaiveMatch(const Centroids& current, const Centroids& previous, double gate) {
    std::vector<int> match(current.size(), -1);
    std::vector<bool> used(previous.size(), false);
    for (;;) {
        float best = std::numeric_limits<float>::infinity();
        size_t bi = 0, bj = 0;
        for (size_t i = 0; i < current.size(); ++i)
            for (size_t j = 0; j < previous.size(); ++j) {
                const float d = (current[i] - previous[j]).norm();
                if (match[i] < 0 && !used[j] && d <= gate && d < best) {
                    best = d;
                    bi = i;
                    bj = j;
                }
            }
        if (best == std::numeric_limits<float>::infinity()) return match;
        match[bi] = static_cast<int>(bj);
        used[bj] = true;
    }
}

TEST(Tracker, DefaultIsTheAgreedGateAndValid) {
    const TrackerConfig c;
    EXPECT_DOUBLE_EQ(c.max_association_distance_m, 1.0);
    EXPECT_EQ(Validate(c), "");
}

TEST(Tracker, ValidateRejectsNonPositiveGate) {
    for (const double v : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        TrackerConfig c;
        c.max_association_distance_m = v;
        EXPECT_NE(Validate(c).find("max_association_distance_m"), std::string::npos) << v;
    }
}

TEST(Tracker, FirstFrameStartsNewTracksFromZero) {
    ClusterTracker tracker(TrackerConfig{});
    const TrackAssignment a = tracker.Update({{0.f, 0.f, 1.f}, {3.f, 0.f, 1.f}, {6.f, 0.f, 1.f}});
    EXPECT_EQ(a.track_ids, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(a.is_new, (std::vector<bool>{true, true, true}));
    EXPECT_TRUE(a.lost_track_ids.empty());
    EXPECT_EQ(tracker.current_ids(), a.track_ids);
}

TEST(Tracker, TwoMovingObjectsKeepTheirIds) {
    ClusterTracker tracker(TrackerConfig{});
    Eigen::Vector3f a(0.f, 0.f, 0.9f), b(2.f, 1.f, 0.9f);
    const Eigen::Vector3f va(0.06f, 0.f, 0.f), vb(-0.06f, 0.f, 0.f);  // 1.2 m/s at 20 Hz
    const TrackAssignment first = tracker.Update({a, b});
    for (int k = 0; k < 30; ++k) {
        a += va;
        b += vb;
        // Alternate the order of the clusters: ids follow the objects, not the indices.
        const bool swap = k % 2 == 0;
        const TrackAssignment t = swap ? tracker.Update({b, a}) : tracker.Update({a, b});
        EXPECT_EQ(t.track_ids[swap ? 1 : 0], first.track_ids[0]) << k;
        EXPECT_EQ(t.track_ids[swap ? 0 : 1], first.track_ids[1]) << k;
        EXPECT_EQ(t.is_new, (std::vector<bool>{false, false}));
        EXPECT_TRUE(t.lost_track_ids.empty());
    }
}

TEST(Tracker, SplitKeepsIdOnClosestPart) {
    ClusterTracker tracker(TrackerConfig{});
    tracker.Update({{1.f, 1.f, 0.9f}});
    const TrackAssignment t = tracker.Update({{1.4f, 1.f, 0.9f}, {0.9f, 1.f, 0.9f}});
    EXPECT_EQ(t.track_ids, (std::vector<int>{1, 0}));
    EXPECT_EQ(t.is_new, (std::vector<bool>{true, false}));
    EXPECT_TRUE(t.lost_track_ids.empty());
}

TEST(Tracker, GateIsEnforcedAndLostIdsReported) {
    TrackerConfig c;
    c.max_association_distance_m = 0.5;
    ClusterTracker tracker(c);
    tracker.Update({{0.f, 0.f, 0.f}, {5.f, 0.f, 0.f}});
    // Object 0 moved 0.49 m (kept), object 1 jumped 0.51 m (new track, 1 lost).
    const TrackAssignment t = tracker.Update({{0.49f, 0.f, 0.f}, {5.51f, 0.f, 0.f}});
    EXPECT_EQ(t.track_ids, (std::vector<int>{0, 2}));
    EXPECT_EQ(t.is_new, (std::vector<bool>{false, true}));
    EXPECT_EQ(t.lost_track_ids, (std::vector<int>{1}));
    // An empty frame loses every track.
    EXPECT_EQ(tracker.Update({}).lost_track_ids, (std::vector<int>{0, 2}));
    EXPECT_EQ(tracker.Update({{0.f, 0.f, 0.f}}).track_ids, (std::vector<int>{3}));
}

TEST(Tracker, RelabelContinuesTheOldIdInLaterFrames) {
    ClusterTracker tracker(TrackerConfig{});
    tracker.Update({{0.f, 0.f, 0.f}});                                              // id 0
    tracker.Update({});                                                             // 0 lost
    const TrackAssignment t = tracker.Update({{0.5f, 0.f, 0.f}, {9.f, 0.f, 0.f}});  // 1, 2
    ASSERT_EQ(t.track_ids, (std::vector<int>{1, 2}));
    tracker.Relabel(1, 0);
    EXPECT_EQ(tracker.current_ids(), (std::vector<int>{0, 2}));
    const TrackAssignment next = tracker.Update({{0.6f, 0.f, 0.f}, {9.f, 0.f, 0.f}});
    EXPECT_EQ(next.track_ids, (std::vector<int>{0, 2}));
    EXPECT_EQ(next.is_new, (std::vector<bool>{false, false}));
    EXPECT_EQ(tracker.Update({{0.6f, 0.f, 0.f}, {9.f, 0.f, 0.f}, {20.f, 0.f, 0.f}}).track_ids,
              (std::vector<int>{0, 2, 3}));
}

TEST(Tracker, MatchesNaiveGreedyOnRandomFrames) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-3.f, 3.f);
    std::uniform_int_distribution<int> count(0, 12);
    TrackerConfig c;
    c.max_association_distance_m = 0.8;
    ClusterTracker tracker(c);
    Centroids previous;
    std::vector<int> previous_ids;
    for (int frame = 0; frame < 200; ++frame) {
        Centroids current(static_cast<size_t>(count(rng)));
        for (auto& p : current) p = {u(rng), u(rng), 0.f};
        const TrackAssignment t = tracker.Update(current);
        const std::vector<int> match = NaiveMatch(current, previous, c.max_association_distance_m);
        std::vector<int> lost = previous_ids;
        for (size_t i = 0; i < current.size(); ++i) {
            ASSERT_EQ(t.is_new[i], match[i] < 0);
            if (match[i] >= 0) {
                ASSERT_EQ(t.track_ids[i], previous_ids[static_cast<size_t>(match[i])]);
                lost.erase(std::find(lost.begin(), lost.end(), t.track_ids[i]));
            }
        }
        ASSERT_EQ(t.lost_track_ids, lost);
        std::vector<int> sorted = t.track_ids;
        std::sort(sorted.begin(), sorted.end());
        ASSERT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "unique ids";
        previous = current;
        previous_ids = t.track_ids;
    }
}

TEST(ClusterTracker, PredictionDecidesTheAssociationOfAFastTrack) {
    ClusterTracker tracker(TrackerConfig{});
    ASSERT_EQ(tracker.Update({Eigen::Vector3f(0.f, 0.f, 1.f)}).track_ids, (std::vector<int>{0}));
    // The mover is now at x = 0.55 and a new cluster appeared at 0.05, where the mover was:
    // by the last centroid the newcomer would take id 0, by the prediction the mover keeps it.
    tracker.SetPrediction(0, Eigen::Vector2f(0.6f, 0.f));
    const auto second =
        tracker.Update({Eigen::Vector3f(0.05f, 0.f, 1.f), Eigen::Vector3f(0.55f, 0.f, 1.f)});
    EXPECT_EQ(second.track_ids, (std::vector<int>{1, 0}));
    EXPECT_EQ(second.is_new, (std::vector<bool>{true, false}));
}

TEST(ClusterTracker, PredictionForAnUnknownTrackIsIgnored) {
    ClusterTracker tracker(TrackerConfig{});
    tracker.Update({Eigen::Vector3f(0.f, 0.f, 1.f)});
    tracker.SetPrediction(7, Eigen::Vector2f(5.f, 5.f));
    EXPECT_EQ(tracker.Update({Eigen::Vector3f(0.1f, 0.f, 1.f)}).track_ids, (std::vector<int>{0}));
}

}  // namespace
}  // namespace dynobs
