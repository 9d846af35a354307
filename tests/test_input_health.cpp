/// The input checks of issue 12, each on the fault it is meant to catch and on clean input.
#include <gtest/gtest.h>

#include <random>

#include "dynobs/core/input_health.hpp"

namespace dynobs {
namespace {

/// A noisy 64x48 grey image: a sensor never takes the same one twice.
cv::Mat NoisyImage(std::uint64_t seed) {
    cv::Mat image(48, 64, CV_8UC1);
    cv::RNG rng(seed);
    rng.fill(image, cv::RNG::NORMAL, 128.0, 20.0);
    return image;
}

Eigen::Isometry3d PoseAtX(double x) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation().x() = x;
    return T;
}

/// Feeds `frames` clean 20 Hz frames of a robot at 1 m/s; returns the time of the last one.
double FeedClean(InputHealth& health, int frames) {
    double t = 0.0;
    for (int i = 0; i < frames; ++i) {
        t = 0.05 * i;
        const InputCheck c = health.Check(t, PoseAtX(t), NoisyImage(2 * i), NoisyImage(2 * i + 1));
        EXPECT_FALSE(c.skip() || c.discontinuity()) << "clean frame " << i;
    }
    return t;
}

TEST(InputHealth, DefaultConfigIsValidAndBadFieldsAreNamed) {
    EXPECT_EQ(Validate(InputHealthConfig{}), "");
    InputHealthConfig c;
    c.gap_factor = 1.0;
    EXPECT_EQ(Validate(c).rfind("gap_factor", 0), 0u);
    c = InputHealthConfig{};
    c.max_speed_mps = std::nan("");
    EXPECT_EQ(Validate(c).rfind("max_speed_mps", 0), 0u);
    c = InputHealthConfig{};
    c.min_image_stddev = -1.0;
    EXPECT_EQ(Validate(c).rfind("min_image_stddev", 0), 0u);
}

TEST(InputHealth, CleanFramesRaiseNothing) {
    InputHealth health{InputHealthConfig{}};
    FeedClean(health, 40);
}

TEST(InputHealth, RepeatedLeftImageIsFrozenAndSkipped) {
    InputHealth health{InputHealthConfig{}};
    FeedClean(health, 5);
    const cv::Mat left = NoisyImage(100);
    health.Check(0.25, PoseAtX(0.25), left, NoisyImage(101));
    const InputCheck c = health.Check(0.30, PoseAtX(0.30), left.clone(), NoisyImage(102));
    EXPECT_TRUE(c.frozen);
    EXPECT_FALSE(c.desync);
    EXPECT_TRUE(c.skip());
}

TEST(InputHealth, RepeatedRightImageAloneIsADesync) {
    InputHealth health{InputHealthConfig{}};
    FeedClean(health, 5);
    const cv::Mat right = NoisyImage(101);
    health.Check(0.25, PoseAtX(0.25), NoisyImage(100), right);
    const InputCheck c = health.Check(0.30, PoseAtX(0.30), NoisyImage(102), right.clone());
    EXPECT_TRUE(c.desync);
    EXPECT_FALSE(c.frozen);
    EXPECT_TRUE(c.skip());
}

TEST(InputHealth, BlackSaturatedAndUniformImagesAreBlank) {
    EXPECT_TRUE(IsBlank(cv::Mat::zeros(48, 64, CV_8UC1), 3.0));
    EXPECT_TRUE(IsBlank(cv::Mat(48, 64, CV_8UC3, cv::Scalar(255, 255, 255)), 3.0));
    cv::Mat dark_noise(48, 64, CV_8UC1);
    cv::RNG(7).fill(dark_noise, cv::RNG::NORMAL, 2.0, 1.0);  // a capped lens: noise only
    EXPECT_TRUE(IsBlank(dark_noise, 3.0));
    EXPECT_FALSE(IsBlank(NoisyImage(1), 3.0));
    InputHealth health{InputHealthConfig{}};
    FeedClean(health, 5);
    const InputCheck c =
        health.Check(0.25, PoseAtX(0.25), NoisyImage(100), cv::Mat::zeros(48, 64, CV_8UC1));
    EXPECT_TRUE(c.blank);
    EXPECT_TRUE(c.skip());
    // A second black image equals the first: still blank, not a repeat or a desync.
    const InputCheck again =
        health.Check(0.30, PoseAtX(0.30), NoisyImage(102), cv::Mat::zeros(48, 64, CV_8UC1));
    EXPECT_TRUE(again.blank);
    EXPECT_FALSE(again.desync || again.frozen);
}

TEST(InputHealth, TimeNotAfterThePreviousFrameIsSkippedAndTheReferenceKept) {
    InputHealth health{InputHealthConfig{}};
    const double t = FeedClean(health, 5);
    const InputCheck same = health.Check(t, PoseAtX(t), NoisyImage(100), NoisyImage(101));
    EXPECT_TRUE(same.time_not_increasing);
    EXPECT_TRUE(same.skip());
    EXPECT_TRUE(health.Check(t - 0.01, PoseAtX(t), NoisyImage(102), NoisyImage(103))
                    .time_not_increasing);
    // The next frame in order is judged against the last good one: a normal interval.
    const InputCheck next = health.Check(t + 0.05, PoseAtX(t + 0.05), NoisyImage(104),
                                         NoisyImage(105));
    EXPECT_FALSE(next.skip() || next.discontinuity());
}

TEST(InputHealth, TwoLostFramesAreAGapOneIsNot) {
    InputHealth health{InputHealthConfig{}};
    double t = FeedClean(health, 10);
    t += 0.10;  // one frame lost
    EXPECT_FALSE(health.Check(t, PoseAtX(t), NoisyImage(100), NoisyImage(101)).time_gap);
    t += 0.15;  // two lost
    const InputCheck gap = health.Check(t, PoseAtX(t), NoisyImage(102), NoisyImage(103));
    EXPECT_TRUE(gap.time_gap);
    EXPECT_TRUE(gap.discontinuity());
    EXPECT_FALSE(gap.skip());  // a gap loses the frames before it, not this one
}

TEST(InputHealth, JitterOfFiveMillisecondsIsNoGap) {
    InputHealth health{InputHealthConfig{}};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.005, 0.005);
    for (int i = 0; i < 200; ++i) {
        const double t = 0.05 * i + jitter(rng);
        const InputCheck c = health.Check(t, PoseAtX(t), NoisyImage(2 * i), NoisyImage(2 * i + 1));
        EXPECT_FALSE(c.skip() || c.discontinuity()) << i;
    }
}

TEST(InputHealth, HalfAMetreInOneFrameIsAPoseJump) {
    InputHealth health{InputHealthConfig{}};
    const double t = FeedClean(health, 5) + 0.05;
    Eigen::Isometry3d jumped = PoseAtX(t);
    jumped.translation().y() += 0.5;
    const InputCheck c = health.Check(t, jumped, NoisyImage(100), NoisyImage(101));
    EXPECT_TRUE(c.pose_jump);
    EXPECT_FALSE(c.skip());  // the images are fine; the new pose is the reference from now on
}

TEST(InputHealth, PoseJumpBoundsAreTheRobotsLimits) {
    const InputHealthConfig c;
    const Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
    // 1.2 m/s for 50 ms (scenario 11) and 30 deg/s turning (scenario 08) are motion...
    EXPECT_FALSE(IsPoseJump(start, PoseAtX(0.06), 0.05, c));
    const Eigen::Isometry3d turned(Eigen::AngleAxisd(30.0 * 0.05 * M_PI / 180.0,
                                                     Eigen::Vector3d::UnitY()));
    EXPECT_FALSE(IsPoseJump(start, turned, 0.05, c));
    // ...a quarter turn or 0.5 m within a frame is not, and a long interval allows more.
    const Eigen::Isometry3d quarter(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
    EXPECT_TRUE(IsPoseJump(start, quarter, 0.05, c));
    EXPECT_TRUE(IsPoseJump(start, PoseAtX(0.5), 0.05, c));
    EXPECT_FALSE(IsPoseJump(start, PoseAtX(0.5), 1.0, c));
}

TEST(InputHealth, CountsAddUpPerKind) {
    InputFaultCounts counts;
    InputCheck frozen;
    frozen.frozen = true;
    InputCheck jump;
    jump.pose_jump = true;
    counts.Add(frozen);
    counts.Add(jump);
    counts.Add(InputCheck{});
    EXPECT_EQ(counts.skipped_frames, 1);
    EXPECT_EQ(counts.frozen_images, 1);
    EXPECT_EQ(counts.pose_jumps, 1);
    EXPECT_EQ(counts.time_gaps, 0);
}

}  // namespace
}  // namespace dynobs
