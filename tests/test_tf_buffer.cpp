/// TfBuffer: the tree of frames of /tf and /tf_static without tf2, against hand-computed
/// transforms: a stamp's own transform, linear translation and slerped rotation between stamps,
/// chains through the tree in both directions, timeless static edges, the tolerance at the ends,
/// and the transforms it refuses (counted).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dynobs/io/tf_buffer.hpp"

namespace dynobs {
namespace {

constexpr std::int64_t kS = 1000000000;  // ns

StampedTransform Tf(const std::string& parent, const std::string& child, std::int64_t stamp_ns,
                    const Eigen::Vector3d& t,
                    const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
    return {parent, child, stamp_ns, t, q};
}

Eigen::Quaterniond AboutZ(double degrees) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
}

TEST(TfBuffer, AtAStampTheLookupIsThatTransformExactly) {
    TfBuffer tf;
    const Eigen::Vector3d t(1.0, 2.0, 3.0);
    ASSERT_TRUE(tf.Add(Tf("world", "cam", 5 * kS, t, AboutZ(90)), false));
    const TfBuffer::Lookup at = tf.At("world", "cam", 5 * kS, 0.0);
    ASSERT_TRUE(at.T_target_source) << at.error;
    EXPECT_TRUE(at.T_target_source->translation() == t);
    EXPECT_TRUE(at.T_target_source->linear() == AboutZ(90).normalized().toRotationMatrix());
    EXPECT_EQ(tf.dynamic_transforms(), 1u);
}

TEST(TfBuffer, BetweenStampsTranslationIsLinearAndRotationIsSlerped) {
    TfBuffer tf;
    tf.Add(Tf("world", "cam", 0, {0.0, 0.0, 0.0}), false);
    tf.Add(Tf("world", "cam", 2 * kS, {2.0, 4.0, -2.0}, AboutZ(90)), false);
    const auto T = tf.At("world", "cam", kS / 2, 0.0).T_target_source;  // a quarter of the way
    ASSERT_TRUE(T);
    EXPECT_NEAR((T->translation() - Eigen::Vector3d(0.5, 1.0, -0.5)).norm(), 0.0, 1e-12);
    const Eigen::AngleAxisd rotation(T->linear());
    EXPECT_NEAR(rotation.angle(), 22.5 * M_PI / 180.0, 1e-12);
    EXPECT_NEAR((rotation.axis() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-9);
}

TEST(TfBuffer, ChainComposesDynamicAndStaticEdgesInBothDirections) {
    TfBuffer tf;
    tf.Add(Tf("world", "base", 1 * kS, {1.0, 0.0, 0.0}), false);
    tf.Add(Tf("world", "base", 2 * kS, {2.0, 0.0, 0.0}), false);
    const Eigen::Quaterniond about_x(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
    tf.Add(Tf("base", "cam", 0, {0.0, 0.0, 1.0}, about_x), true);
    const auto T = tf.At("world", "cam", 3 * kS / 2, 0.0).T_target_source;
    ASSERT_TRUE(T);
    // cam's y axis is base's z axis; the point (0, 1, 0) in cam is (1.5, 0, 1 + 1) in world.
    EXPECT_NEAR((*T * Eigen::Vector3d(0, 1, 0) - Eigen::Vector3d(1.5, 0.0, 2.0)).norm(), 0.0,
                1e-12);
    const auto back = tf.At("cam", "world", 3 * kS / 2, 0.0).T_target_source;
    ASSERT_TRUE(back);
    EXPECT_TRUE((*back * *T).isApprox(Eigen::Isometry3d::Identity(), 1e-12));
    EXPECT_EQ(tf.static_transforms(), 1u);
    EXPECT_EQ(tf.dynamic_transforms(), 2u);
}

TEST(TfBuffer, SiblingsAreLookedUpThroughTheirCommonParent) {
    TfBuffer tf;
    tf.Add(Tf("world", "a", 0, {1.0, 0.0, 0.0}), true);
    tf.Add(Tf("world", "b", 0, {0.0, 2.0, 0.0}), true);
    const auto T_a_b = tf.At("a", "b", 0, 0.0).T_target_source;
    ASSERT_TRUE(T_a_b);
    EXPECT_NEAR((T_a_b->translation() - Eigen::Vector3d(-1.0, 2.0, 0.0)).norm(), 0.0, 1e-15);
    EXPECT_TRUE(tf.Connects("a", "b"));
    EXPECT_FALSE(tf.Connects("a", "elsewhere"));
    const TfBuffer::Lookup none = tf.At("a", "elsewhere", 0, 0.0);
    EXPECT_FALSE(none.T_target_source);
    EXPECT_NE(none.error.find("'elsewhere'"), std::string::npos) << none.error;
}

TEST(TfBuffer, StaticTransformsHoldAtAnyTime) {
    TfBuffer tf;
    tf.Add(Tf("base", "cam", 7 * kS, {0.0, 0.0, 1.0}), true);
    for (const std::int64_t t : {std::int64_t{0}, -100 * kS, 1000000 * kS})
        EXPECT_TRUE(tf.At("base", "cam", t, 0.0).T_target_source) << t;
}

TEST(TfBuffer, BeyondTheEndsOnlyTheToleranceTakesTheEndsTransform) {
    TfBuffer tf;
    tf.Add(Tf("world", "cam", 1 * kS, {1.0, 0.0, 0.0}), false);
    tf.Add(Tf("world", "cam", 2 * kS, {2.0, 0.0, 0.0}), false);
    const auto before = tf.At("world", "cam", kS - kS / 100, 0.02).T_target_source;  // 10 ms
    ASSERT_TRUE(before);
    EXPECT_EQ(before->translation().x(), 1.0);
    const auto after = tf.At("world", "cam", 2 * kS + kS / 100, 0.02).T_target_source;
    ASSERT_TRUE(after);
    EXPECT_EQ(after->translation().x(), 2.0);
    const TfBuffer::Lookup far = tf.At("world", "cam", kS / 2, 0.02);
    EXPECT_FALSE(far.T_target_source);
    EXPECT_NE(far.error.find("outside the times"), std::string::npos) << far.error;
    EXPECT_NE(far.error.find("'world' -> 'cam'"), std::string::npos) << far.error;
}

TEST(TfBuffer, RefusesWhatTf2RefusesAndCountsIt) {
    TfBuffer tf;
    const double nan = std::nan("");
    EXPECT_FALSE(tf.Add(Tf("world", "cam", 0, {nan, 0.0, 0.0}), false));
    EXPECT_FALSE(tf.Add(Tf("world", "cam", 0, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0, 0.0}), false));
    EXPECT_FALSE(tf.Add(Tf("cam", "cam", 0, {0.0, 0.0, 0.0}), false));  // its own parent
    EXPECT_FALSE(tf.Add(Tf("", "cam", 0, {0.0, 0.0, 0.0}), false));
    ASSERT_TRUE(tf.Add(Tf("world", "base", 0, {0.0, 0.0, 0.0}), false));
    EXPECT_FALSE(tf.Add(Tf("world", "base", 0, {1.0, 0.0, 0.0}), false));  // a repeated stamp
    EXPECT_FALSE(tf.Add(Tf("odom", "base", 1, {0.0, 0.0, 0.0}), false));   // a second parent
    EXPECT_FALSE(tf.Add(Tf("world", "base", 2, {0.0, 0.0, 0.0}), true));   // static and dynamic
    EXPECT_FALSE(tf.Add(Tf("base", "world", 0, {0.0, 0.0, 0.0}), true));   // a loop
    EXPECT_EQ(tf.refused_transforms(), 8u);
    EXPECT_EQ(tf.dynamic_transforms(), 1u);
    // Near unit length (|q|^2 within 0.01 of 1) is normalised, as tf2 does.
    ASSERT_TRUE(tf.Add(Tf("world", "cam", 0, {0.0, 0.0, 0.0}, {1.004, 0.0, 0.0, 0.0}), false));
    const auto T = tf.At("world", "cam", 0, 0.0).T_target_source;
    ASSERT_TRUE(T);
    EXPECT_TRUE(T->linear().isApprox(Eigen::Matrix3d::Identity(), 1e-15));
}

TEST(TfBuffer, RandomChainsComposeToTheProductOfTheirEdges) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 50; ++trial) {
        TfBuffer tf;
        Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
        const char* frames[] = {"world", "a", "b", "c"};
        for (int i = 0; i < 3; ++i) {
            const Eigen::Vector3d t(u(rng), u(rng), u(rng));
            const Eigen::Quaterniond q =
                Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
            ASSERT_TRUE(tf.Add(Tf(frames[i], frames[i + 1], kS, t, q), i == 1));
            Eigen::Isometry3d edge = Eigen::Isometry3d::Identity();
            edge.linear() = q.toRotationMatrix();
            edge.translation() = t;
            expected = expected * edge;
        }
        const auto T = tf.At("world", "c", kS, 0.0).T_target_source;
        ASSERT_TRUE(T);
        EXPECT_TRUE(T->isApprox(expected, 1e-12)) << trial;
        const auto back = tf.At("c", "world", kS, 0.0).T_target_source;
        ASSERT_TRUE(back);
        EXPECT_TRUE((*back * expected).isApprox(Eigen::Isometry3d::Identity(), 1e-12)) << trial;
    }
}

}  // namespace
}  // namespace dynobs
