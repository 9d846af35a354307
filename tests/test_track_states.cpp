#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dynobs/pipeline/track_states.hpp"
#include "test_utils.hpp"

namespace dynobs {
namespace {

constexpr double kDt = 0.1;  // 10 Hz
constexpr int kBoxTrack = 7;

/// A cluster of `n` points around (x, y, 0.9).
Cluster ClusterAt(float x, float y, Cloud& storage, int n = 50) {
    const Cloud blob = test::MakeBlob(Eigen::Vector3f(x, y, 0.9f), n, 0.05f, 3u);
    std::vector<int> indices;
    for (const auto& p : blob) {
        indices.push_back(static_cast<int>(storage.size()));
        storage.push_back(p);
    }
    return MakeCluster(storage, indices);
}

struct Step {
    std::vector<int> ids;
    std::vector<ObjectClass> classes;
};

/// One frame through the stores in the pipeline's order; `person_box` associates the box
/// track kBoxTrack with the first cluster.
Step Frame(TrackStates& s, double t, const std::vector<Cluster>& clusters, ObjectClass vote,
           bool person_box) {
    TrackAssignment a = s.Associate(t, clusters);
    s.UpdateMotion(t, clusters, a.is_new, a.track_ids);
    std::vector<std::pair<int, int>> associations;
    if (person_box && !clusters.empty()) associations.emplace_back(kBoxTrack, a.track_ids[0]);
    s.UpdateFusion(t, associations);
    Step step{a.track_ids, s.Classify(t, a.track_ids,
                                      std::vector<ObjectClass>(clusters.size(), vote), clusters)};
    s.EndFrame(t, a.track_ids);
    return step;
}

ClassifierConfig LongTau() {
    ClassifierConfig c;
    c.tau_s = 1.0;  // the decisions before the occlusion still count after it
    return c;
}

/// A person walking at 1 m/s along x, seen for 1 s, hidden for 0.3 s, seen again.
class WalkerBehindAnOccluder : public ::testing::Test {
protected:
    TrackStates states_{TrackerConfig{}, LongTau(), MotionConfig{}, FusionConfig{}};
    Cloud points_;
    Cluster At(double t) { return ClusterAt(static_cast<float>(1.0 + t), 0.f, points_); }
};

TEST_F(WalkerBehindAnOccluder, KeepsItsIdClassAndPersonhoodAfterTheOcclusion) {
    Step step;
    for (int k = 0; k < 10; ++k)
        step = Frame(states_, k * kDt, {At(k * kDt)}, ObjectClass::kDynamic, true);
    ASSERT_EQ(step.ids, std::vector<int>{0});
    EXPECT_EQ(step.classes[0], ObjectClass::kPerson);
    for (int k = 10; k < 13; ++k) Frame(states_, k * kDt, {}, ObjectClass::kUncertain, false);
    ASSERT_EQ(states_.LostMoving().size(), 1u);
    EXPECT_EQ(states_.LostMoving()[0].track_id, 0);
    // Seen again: the tracker starts a new track, the motion model joins it with the lost one,
    // and its class decisions and box associations follow it, with no vote this frame.
    step = Frame(states_, 13 * kDt, {At(13 * kDt)}, ObjectClass::kUncertain, false);
    EXPECT_EQ(step.ids, std::vector<int>{0});
    EXPECT_EQ(step.classes[0], ObjectClass::kPerson);
    EXPECT_TRUE(states_.LostMoving().empty());
    const auto m = states_.MovingState(0);
    ASSERT_TRUE(m.has_value());
    EXPECT_NEAR(m->velocity.x(), 1.0, 0.2);
}

TEST_F(WalkerBehindAnOccluder, WithoutPeopleBoxesItStaysDynamic) {
    Step step;
    for (int k = 0; k < 10; ++k)
        step = Frame(states_, k * kDt, {At(k * kDt)}, ObjectClass::kDynamic, false);
    EXPECT_EQ(step.classes[0], ObjectClass::kDynamic);
    for (int k = 10; k < 13; ++k) Frame(states_, k * kDt, {}, ObjectClass::kUncertain, false);
    step = Frame(states_, 13 * kDt, {At(13 * kDt)}, ObjectClass::kUncertain, false);
    EXPECT_EQ(step.ids, std::vector<int>{0});
    EXPECT_EQ(step.classes[0], ObjectClass::kDynamic);
}

TEST_F(WalkerBehindAnOccluder, IsForgottenAfterTheMaximumLostTime) {
    for (int k = 0; k < 10; ++k)
        Frame(states_, k * kDt, {At(k * kDt)}, ObjectClass::kDynamic, false);
    const double lost_s = MotionConfig{}.max_lost_time_s;
    const int hidden = static_cast<int>(lost_s / kDt) + 2;
    for (int k = 10; k < 10 + hidden; ++k)
        Frame(states_, k * kDt, {}, ObjectClass::kUncertain, false);
    EXPECT_TRUE(states_.LostMoving().empty());
    EXPECT_FALSE(states_.MovingState(0).has_value());
}

TEST(TrackStates, StaticTracksHaveNoMovingState) {
    TrackStates s(TrackerConfig{}, ClassifierConfig{}, MotionConfig{}, FusionConfig{});
    Cloud points;
    Step step;
    for (int k = 0; k < 5; ++k)
        step = Frame(s, k * kDt, {ClusterAt(2.f, 1.f, points)}, ObjectClass::kStatic, false);
    EXPECT_EQ(step.classes[0], ObjectClass::kStatic);
    EXPECT_FALSE(s.MovingState(step.ids[0]).has_value());
    Frame(s, 5 * kDt, {}, ObjectClass::kUncertain, false);
    EXPECT_TRUE(s.LostMoving().empty());  // a lost static track is not predicted
}

TEST(TrackStates, MovingTracksAreAssociatedByTheirPrediction) {
    // 3 m/s at 10 Hz: 0.3 m a frame. A post appears 0.11 m from the walker's last centroid, the
    // walker is 0.3 m further on: by last centroids the post would take the walker's id.
    TrackStates s(TrackerConfig{}, ClassifierConfig{}, MotionConfig{}, FusionConfig{});
    Cloud points;
    Step step;
    for (int k = 0; k < 8; ++k)
        step = Frame(s, k * kDt, {ClusterAt(static_cast<float>(3.0 * k * kDt), 0.f, points)},
                     ObjectClass::kDynamic, false);
    ASSERT_EQ(step.classes[0], ObjectClass::kDynamic);
    const double t = 8 * kDt;
    step = Frame(s, t,
                 {ClusterAt(static_cast<float>(3.0 * 7 * kDt) + 0.05f, 0.1f, points),
                  ClusterAt(static_cast<float>(3.0 * t), 0.f, points)},
                 ObjectClass::kUncertain, false);
    EXPECT_EQ(step.ids[1], 0);  // the walker kept its id
    EXPECT_NE(step.ids[0], 0);
}

/// A trolley of 50 points rolling `travel_m` at 1 m/s along x, then standing with
/// `standing_points`; its votes turn static when it stops.
std::vector<ObjectClass> RollThenStand(TrackStates& s, double travel_m, int standing_points = 50) {
    Cloud points;
    std::vector<ObjectClass> classes;
    const int rolling = static_cast<int>(std::lround(travel_m / kDt));
    for (int k = 0; k < rolling + 20; ++k) {
        const double x = kDt * std::min(k, rolling);
        const ObjectClass vote = k < rolling ? ObjectClass::kDynamic : ObjectClass::kStatic;
        const int n = k < rolling ? 50 : standing_points;
        classes.push_back(
            Frame(s, k * kDt, {ClusterAt(static_cast<float>(x), 0.f, points, n)}, vote, false)
                .classes[0]);
    }
    return classes;
}

TEST(TrackStates, AMoverThatTravelledAndStoppedStaysDynamic) {
    ClassifierConfig c;
    c.stopped_mover_travel_m = 1.0;
    TrackStates s(TrackerConfig{}, c, MotionConfig{}, FusionConfig{});
    const std::vector<ObjectClass> classes = RollThenStand(s, 2.0);
    EXPECT_EQ(classes[15], ObjectClass::kDynamic);
    EXPECT_EQ(classes.back(), ObjectClass::kDynamic);
}

TEST(TrackStates, AMoverThatTravelledLessOrWithTheRuleOffTurnsStaticWhenItStops) {
    ClassifierConfig c;
    c.stopped_mover_travel_m = 1.0;
    TrackStates short_trip(TrackerConfig{}, c, MotionConfig{}, FusionConfig{});
    EXPECT_EQ(RollThenStand(short_trip, 0.5).back(), ObjectClass::kStatic);
    // A piece of the static world that kept the track's id: a fifth of the mover's points.
    TrackStates piece(TrackerConfig{}, c, MotionConfig{}, FusionConfig{});
    EXPECT_EQ(RollThenStand(piece, 2.0, 10).back(), ObjectClass::kStatic);
    c.stopped_mover_travel_m = 0.0;
    TrackStates off(TrackerConfig{}, c, MotionConfig{}, FusionConfig{});
    EXPECT_EQ(RollThenStand(off, 2.0).back(), ObjectClass::kStatic);
}

}  // namespace
}  // namespace dynobs
