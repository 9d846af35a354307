#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynobs/core/motion.hpp"

namespace dynobs {
namespace {

constexpr double kDt = 0.05;  // 20 Hz

/// A person walking at 1.2 m/s along x from (0, 1).
Eigen::Vector2d Walker(double t) { return {1.2 * t, 1.0}; }

/// Feeds track `id` (moving) at 20 Hz from t0 to t1 inclusive; returns the next frame time.
double Feed(MotionEstimator& motion, int id, double t0, double t1, bool moving = true) {
    double t = t0;
    for (; t <= t1 + 1e-9; t += kDt)
        EXPECT_TRUE(motion.Update(t, {{id, Walker(t), t == t0, moving}}).empty());
    return t;
}

/// Frames with no measurement from t0 while t < t1; returns the next frame time.
double Silence(MotionEstimator& motion, double t0, double t1) {
    double t = t0;
    for (; t < t1 - 1e-9; t += kDt) EXPECT_TRUE(motion.Update(t, {}).empty());
    return t;
}

TEST(Motion, DefaultsAreTheAgreedValuesAndValid) {
    const MotionConfig c;
    EXPECT_DOUBLE_EQ(c.max_lost_time_s, 1.0);
    EXPECT_DOUBLE_EQ(c.min_reassociation_likelihood, 0.02);
    EXPECT_DOUBLE_EQ(c.kalman.process_noise, KalmanConfig{}.process_noise);
    EXPECT_DOUBLE_EQ(c.kalman.measurement_noise_m, KalmanConfig{}.measurement_noise_m);
    EXPECT_EQ(Validate(c), "");
}

TEST(Motion, ValidateRejectsEachBadField) {
    const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
    MotionConfig c;
    c.kalman.measurement_noise_m = 0.0;
    EXPECT_EQ(Validate(c).rfind("kalman.measurement_noise_m", 0), 0u) << Validate(c);
    for (const double v : {-0.1, nan, inf}) {
        MotionConfig m;
        m.max_lost_time_s = v;
        EXPECT_NE(Validate(m).find("max_lost_time_s"), std::string::npos);
    }
    for (const double v : {0.0, -1.0, nan, inf}) {
        MotionConfig m;
        m.min_reassociation_likelihood = v;
        EXPECT_NE(Validate(m).find("min_reassociation_likelihood"), std::string::npos);
    }
    MotionConfig zero;
    zero.max_lost_time_s = 0.0;
    EXPECT_EQ(Validate(zero), "");
}

TEST(Motion, MeasuredTrackEstimatesVelocityAndLostOnePredicts) {
    MotionEstimator motion{MotionConfig{}};
    double t = Feed(motion, 7, 0.0, 2.0);
    const auto o = motion.Find(7);
    ASSERT_TRUE(o.has_value());
    EXPECT_FALSE(o->lost);
    EXPECT_EQ(o->num_updates, 41);
    EXPECT_LT((o->velocity - Eigen::Vector2d(1.2, 0.0)).norm(), 1e-3);
    EXPECT_LT((o->position - Walker(2.0)).norm(), 1e-3);
    t = Silence(motion, t, 2.5);
    const std::vector<MovingObject> all = motion.Objects();
    ASSERT_EQ(all.size(), 1u);
    EXPECT_TRUE(all[0].lost);
    EXPECT_EQ(all[0].num_updates, 41);
    EXPECT_LT((all[0].position - Walker(t - kDt)).norm(), 1e-3);  // predicted, not frozen
    EXPECT_GT(all[0].covariance(0, 0), o->covariance(0, 0));
}

TEST(Motion, TrackLostHalfASecondIsReassociatedNearPrediction) {
    MotionEstimator motion{MotionConfig{}};
    double t = Feed(motion, 0, 0.0, 1.0);
    t = Silence(motion, t, 1.5);
    const Eigen::Vector2d near = Walker(t) + Eigen::Vector2d(0.1, -0.1);
    const std::map<int, int> relabel = motion.Update(t, {{3, near, true, false}});
    EXPECT_EQ(relabel, (std::map<int, int>{{3, 0}}));
    EXPECT_FALSE(motion.Find(3).has_value());
    const auto o = motion.Find(0);
    ASSERT_TRUE(o.has_value());
    EXPECT_FALSE(o->lost);
    EXPECT_EQ(o->num_updates, 22);
    EXPECT_EQ(motion.Objects().size(), 1u);
    // The joined track stays a candidate: lost again, it can join a later new track.
    t = Silence(motion, t + kDt, t + 0.3);
    EXPECT_EQ(motion.Update(t, {{4, Walker(t), true, false}}), (std::map<int, int>{{4, 0}}));
}

TEST(Motion, NewTrackFarFromPredictionIsNotReassociated) {
    MotionEstimator motion{MotionConfig{}};
    double t = Feed(motion, 0, 0.0, 1.0);
    t = Silence(motion, t, 1.5);
    const Eigen::Vector2d far = Walker(t) + Eigen::Vector2d(0.0, 2.5);
    EXPECT_TRUE(motion.Update(t, {{3, far, true, false}}).empty());
    ASSERT_TRUE(motion.Find(3).has_value());
    EXPECT_FALSE(motion.Find(3)->lost);
    ASSERT_TRUE(motion.Find(0).has_value());
    EXPECT_TRUE(motion.Find(0)->lost);
}

TEST(Motion, APartSplitOffAMovingTrackStartsWithItsVelocity) {
    MotionEstimator motion{MotionConfig{}};
    const double t = Feed(motion, 0, 0.0, 1.0);
    // Track 0 keeps a fragment; the body, 0.2 m aside, starts track 5.
    motion.Update(
        t, {{0, Walker(t), false, true}, {5, Walker(t) + Eigen::Vector2d(0.0, 0.2), true, false}});
    const auto part = motion.Find(5);
    ASSERT_TRUE(part.has_value());
    EXPECT_LT((part->velocity - Eigen::Vector2d(1.2, 0.0)).norm(), 0.05);
    EXPECT_LT(part->covariance(2, 2), 0.1 * KalmanConfig{}.initial_velocity_std_mps);
    EXPECT_LT((part->position - (Walker(t) + Eigen::Vector2d(0.0, 0.2))).norm(), 1e-9);
}

TEST(Motion, ATrackBornAwayFromMovingOnesOrBesideAStaticOneStartsAtRest) {
    for (const bool moving : {true, false}) {
        MotionEstimator motion{MotionConfig{}};
        const double t = Feed(motion, 0, 0.0, 1.0, moving);
        const Eigen::Vector2d beside = Walker(t) + Eigen::Vector2d(0.0, moving ? 2.0 : 0.2);
        motion.Update(t, {{0, Walker(t), false, moving}, {5, beside, true, false}});
        ASSERT_TRUE(motion.Find(5).has_value());
        EXPECT_EQ(motion.Find(5)->velocity, Eigen::Vector2d::Zero()) << moving;
    }
}

TEST(Motion, WithoutVelocityInheritanceASplitPartStartsAtRest) {
    MotionConfig c;
    c.inherit_velocity = false;
    MotionEstimator motion(c);
    const double t = Feed(motion, 0, 0.0, 1.0);
    motion.Update(
        t, {{0, Walker(t), false, true}, {5, Walker(t) + Eigen::Vector2d(0.0, 0.2), true, false}});
    ASSERT_TRUE(motion.Find(5).has_value());
    EXPECT_EQ(motion.Find(5)->velocity, Eigen::Vector2d::Zero());
}

TEST(Motion, TrackLostLongerThanMaxLostTimeIsDropped) {
    MotionConfig c;
    c.max_lost_time_s = 0.5;
    MotionEstimator motion(c);
    double t = Feed(motion, 0, 0.0, 1.0);  // last update at 1.0
    t = Silence(motion, t, 1.5);           // lost 0.45 s: kept
    ASSERT_TRUE(motion.Find(0).has_value());
    EXPECT_TRUE(motion.Update(1.55, {}).empty());  // lost 0.55 s: dropped
    EXPECT_FALSE(motion.Find(0).has_value());
    EXPECT_TRUE(motion.Objects().empty());
    EXPECT_TRUE(motion.Update(1.6, {{3, Walker(1.6), true, false}}).empty());
}

TEST(Motion, OnlyLostMovingFiltersAreCandidates) {
    MotionEstimator motion{MotionConfig{}};
    double t = Feed(motion, 0, 0.0, 1.0, /*moving=*/false);
    t = Silence(motion, t, 1.2);
    EXPECT_TRUE(motion.Update(t, {{3, Walker(t), true, false}}).empty());
    // A filter measured in the previous frame is not lost yet, even if absent now.
    MotionEstimator fresh{MotionConfig{}};
    t = Feed(fresh, 0, 0.0, 1.0);
    EXPECT_TRUE(fresh.Update(t, {{3, Walker(t), true, false}}).empty());
    // A track that is not new is never re-associated.
    MotionEstimator old{MotionConfig{}};
    t = Feed(old, 0, 0.0, 1.0);
    old.Update(t, {{9, {20.0, 20.0}, true, false}});
    t = Silence(old, t + kDt, 1.3);
    EXPECT_TRUE(old.Update(t, {{9, Walker(t), false, false}}).empty());
}

TEST(Motion, EachLostFilterJoinsAtMostOneNewTrackTheMostLikely) {
    MotionEstimator motion{MotionConfig{}};
    for (double t = 0.0; t <= 1.0 + 1e-9; t += kDt)
        motion.Update(t, {{0, Walker(t), t == 0.0, true},
                          {1, Walker(t) + Eigen::Vector2d(0.0, 3.0), t == 0.0, true}});
    const double t = Silence(motion, 1.05, 1.3);
    const Eigen::Vector2d p0 = Walker(t), p1 = Walker(t) + Eigen::Vector2d(0.0, 3.0);
    // Two new tracks near filter 0 (the second closer) and one near filter 1.
    const std::map<int, int> relabel =
        motion.Update(t, {{5, p0 + Eigen::Vector2d(0.2, 0.0), true, false},
                          {6, p1 + Eigen::Vector2d(0.0, 0.05), true, false},
                          {7, p0 + Eigen::Vector2d(0.05, 0.0), true, false}});
    EXPECT_EQ(relabel, (std::map<int, int>{{6, 1}, {7, 0}}));
    ASSERT_TRUE(motion.Find(5).has_value());
    EXPECT_EQ(motion.Find(5)->num_updates, 1);
    EXPECT_EQ(motion.Objects().size(), 3u);
}

}  // namespace
}  // namespace dynobs
