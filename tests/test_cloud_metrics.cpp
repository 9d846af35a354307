#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "dynobs/eval/cloud_metrics.hpp"

using namespace dynobs;

TEST(CloudMetrics, DefaultsArePaperValues) {
    const CloudMetricsConfig config;
    EXPECT_DOUBLE_EQ(config.inlier_distance_m, 0.4);
    ASSERT_EQ(config.bin_edges_m.size(), 33u);
    EXPECT_DOUBLE_EQ(config.bin_edges_m.front(), 0.0);
    EXPECT_NEAR(config.bin_edges_m.back(), 1.6, 1e-12);
    EXPECT_EQ(Validate(config), "");
}

TEST(CloudMetrics, ValidateRejectsBadEdgesAndThreshold) {
    CloudMetricsConfig c;
    c.bin_edges_m = {0.0};
    EXPECT_NE(Validate(c), "");
    c.bin_edges_m = {0.0, 0.2, 0.2};
    EXPECT_NE(Validate(c), "");
    c.bin_edges_m = {-0.1, 0.2};
    EXPECT_NE(Validate(c), "");
    c = CloudMetricsConfig{};
    c.inlier_distance_m = -1.0;
    EXPECT_NE(Validate(c), "");
}

TEST(CloudMetrics, NearestNeighbourDistancesByHand) {
    const Cloud to{{0.f, 0.f, 0.f}, {1.f, 0.f, 0.f}};
    const Cloud from{{0.f, 0.f, 0.f}, {0.4f, 0.f, 0.f}, {1.f, 3.f, 4.f}, {0.5f, 0.f, 0.f}};
    const std::vector<double> d = NearestNeighbourDistances(from, to);
    ASSERT_EQ(d.size(), 4u);
    EXPECT_DOUBLE_EQ(d[0], 0.0);
    EXPECT_NEAR(d[1], 0.4, 1e-6);
    EXPECT_NEAR(d[2], 5.0, 1e-6);
    EXPECT_NEAR(d[3], 0.5, 1e-6);
}

TEST(CloudMetrics, EmptyTargetGivesInfiniteDistances) {
    const std::vector<double> d = NearestNeighbourDistances({{1.f, 2.f, 3.f}}, {});
    ASSERT_EQ(d.size(), 1u);
    EXPECT_TRUE(std::isinf(d[0]));
    EXPECT_TRUE(NearestNeighbourDistances({}, {{1.f, 2.f, 3.f}}).empty());
}

TEST(CloudMetrics, KdTreeAgreesWithBruteForce) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-2.f, 2.f);
    Cloud a(300), b(500);
    for (auto& p : a) p = {u(rng), u(rng), u(rng)};
    for (auto& p : b) p = {u(rng), u(rng), u(rng)};
    const std::vector<double> d = NearestNeighbourDistances(a, b);
    for (size_t i = 0; i < a.size(); ++i) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& q : b) best = std::min(best, (a[i] - q).cast<double>().norm());
        ASSERT_NEAR(d[i], best, 1e-9) << "point " << i;
    }
}

TEST(CloudMetrics, HistogramBinsAreHalfOpenWithOverflow) {
    const Histogram h = MakeHistogram(
        {0.0, 0.1, 0.2, 0.25, 0.3, 5.0, std::numeric_limits<double>::infinity(), -1.0},
        {0.0, 0.2, 0.3});
    ASSERT_EQ(h.counts.size(), 2u);
    EXPECT_EQ(h.counts[0], 2);  // 0.0, 0.1
    EXPECT_EQ(h.counts[1], 2);  // 0.2, 0.25
    EXPECT_EQ(h.overflow, 3);   // 0.3 (the last edge), 5, inf
    EXPECT_EQ(h.underflow, 1);
}

TEST(CloudMetrics, StaticPrecisionCountsDistancesUpToInclusiveThreshold) {
    // Map points on the x axis every metre; static points at d = 0, 0.25, 0.5, 0.5 (y offsets
    // exactly representable in float so that d == l_e at 0.5 stays exact).
    const Cloud map{{0.f, 0.f, 0.f}, {1.f, 0.f, 0.f}, {2.f, 0.f, 0.f}};
    const Cloud points{{0.f, 0.f, 0.f}, {1.f, 0.25f, 0.f}, {2.f, 0.5f, 0.f}, {0.f, 0.f, 0.75f}};
    CloudMetricsConfig config;
    config.inlier_distance_m = 0.5;
    const DistanceSummary s = StaticPrecision(points, map, config);
    EXPECT_EQ(s.count, 4);
    ASSERT_TRUE(s.fraction_within);
    EXPECT_DOUBLE_EQ(*s.fraction_within, 0.75);
    ASSERT_TRUE(s.mean_m && s.median_m);
    EXPECT_DOUBLE_EQ(*s.mean_m, 1.5 / 4.0);
    EXPECT_DOUBLE_EQ(*s.median_m, 0.25);  // the lower middle of {0, 0.25, 0.5, 0.75}
}

TEST(CloudMetrics, AccuracyAndCompletenessGoBothWays) {
    // The camera sees one of two map points exactly, plus one flying point 1 m away.
    const Cloud map{{0.f, 0.f, 0.f}, {3.f, 0.f, 0.f}};
    const Cloud camera{{0.f, 0.f, 0.f}, {0.f, 1.f, 0.f}};
    const CloudComparison c = CompareClouds(camera, map, CloudMetricsConfig{});
    EXPECT_DOUBLE_EQ(*c.accuracy.fraction_within, 0.5);
    EXPECT_DOUBLE_EQ(*c.accuracy.mean_m, 0.5);
    EXPECT_DOUBLE_EQ(*c.completeness.fraction_within, 0.5);
    EXPECT_DOUBLE_EQ(*c.completeness.mean_m, 1.5);    // (0 + 3) / 2
    EXPECT_EQ(c.completeness.histogram.overflow, 1);  // 3 m > 1.6 m
}

TEST(CloudMetrics, EmptyInputHasUndefinedStatistics) {
    const DistanceSummary none = Summarise({}, CloudMetricsConfig{});
    EXPECT_EQ(none.count, 0);
    EXPECT_FALSE(none.fraction_within);
    EXPECT_FALSE(none.mean_m);
    const DistanceSummary far = StaticPrecision({{0.f, 0.f, 0.f}}, {}, CloudMetricsConfig{});
    EXPECT_DOUBLE_EQ(*far.fraction_within, 0.0);
    EXPECT_FALSE(far.mean_m);  // only infinite distances
    EXPECT_EQ(far.histogram.overflow, 1);
}
