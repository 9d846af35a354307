#include "dynobs/core/dbscan.hpp"

#include <algorithm>
#include <limits>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "dynobs/core/filters.hpp"
#include "test_utils.hpp"

namespace dynobs {
namespace {

/// Textbook O(n^2) DBSCAN (Ester et al. 1996, as in the usual pseudocode): seeds in index order,
/// a label is set when a point is taken from the seed list, noise reached later becomes border.
std::vector<int> NaiveDbscan(const Cloud& points, const DbscanConfig& config) {
    constexpr int kUndefined = -2;
    const float eps = static_cast<float>(config.eps_m);
    const auto range_query = [&](size_t q) {
        std::vector<size_t> out;
        for (size_t j = 0; j < points.size(); ++j)
            if ((points[j] - points[q]).squaredNorm() <= eps * eps) out.push_back(j);
        return out;
    };
    std::vector<int> labels(points.size(), kUndefined);
    int cluster = 0;
    for (size_t p = 0; p < points.size(); ++p) {
        if (labels[p] != kUndefined) continue;
        std::vector<size_t> seeds = range_query(p);
        if (static_cast<int>(seeds.size()) < config.min_points) {
            labels[p] = kNoise;
            continue;
        }
        labels[p] = cluster;
        for (size_t k = 0; k < seeds.size(); ++k) {
            const size_t q = seeds[k];
            if (labels[q] == kNoise) labels[q] = cluster;
            if (labels[q] != kUndefined) continue;
            labels[q] = cluster;
            const std::vector<size_t> nq = range_query(q);
            if (static_cast<int>(nq.size()) >= config.min_points)
                seeds.insert(seeds.end(), nq.begin(), nq.end());
        }
        ++cluster;
    }
    return labels;
}

/// Several blobs of different density plus uniform noise in a 4 m cube.
Cloud BlobsAndNoise(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-2.f, 2.f);
    Cloud points;
    for (int b = 0; b < 6; ++b) {
        const Eigen::Vector3f center(u(rng), u(rng), u(rng));
        const float sigma = 0.05f + 0.05f * static_cast<float>(b % 3);
        points = test::Concat(points, test::MakeBlob(center, 150 + 50 * b, sigma, seed * 10 + b));
    }
    for (int i = 0; i < 600; ++i) points.emplace_back(u(rng), u(rng), u(rng));
    std::shuffle(points.begin(), points.end(), rng);
    return points;
}

/// A person-like column: surface points of a 0.4 x 0.3 x 1.6 m box every 1 cm, with its
/// footprint's minimum corner at (x0, 0) and its bottom at z = 0.2 m.
Cloud Column(float x0) {
    Cloud points;
    for (float z = 0.2f; z <= 1.8f; z += 0.01f)
        for (float x = 0.f; x <= 0.4f; x += 0.01f)
            for (float y = 0.f; y <= 0.3f; y += 0.01f) {
                const bool edge_x = x < 0.005f || x > 0.395f;
                const bool edge_y = y < 0.005f || y > 0.295f;
                if (edge_x || edge_y) points.emplace_back(x0 + x, y, z);
            }
    return points;
}

TEST(Dbscan, DefaultsAreProjectValuesAndValid) {
    const DbscanConfig config;
    EXPECT_EQ(config.eps_m, 0.15);  // three voxels of l_l = 0.05 m
    EXPECT_EQ(config.min_points, 10);
    EXPECT_EQ(config.min_cluster_points, 20);
    EXPECT_EQ(Validate(config), "");
}

TEST(Dbscan, ValidateRejectsEachBadFieldByName) {
    for (const double eps : {0.0, -0.1, std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity()}) {
        DbscanConfig config;
        config.eps_m = eps;
        EXPECT_NE(Validate(config).find("eps_m"), std::string::npos) << eps;
    }
    DbscanConfig config;
    config.min_points = 0;
    EXPECT_NE(Validate(config).find("min_points"), std::string::npos);
    config = DbscanConfig{};
    config.min_cluster_points = 0;
    EXPECT_NE(Validate(config).find("min_cluster_points"), std::string::npos);
    config.min_cluster_points = 1;
    config.min_points = 1;
    EXPECT_EQ(Validate(config), "");
}

TEST(Dbscan, MatchesNaiveReferenceExactly) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const Cloud points = BlobsAndNoise(seed);
        for (const auto& [eps, min_points] :
             std::vector<std::pair<double, int>>{{0.15, 10}, {0.1, 5}, {0.3, 20}, {0.05, 1}}) {
            SCOPED_TRACE(::testing::Message() << "seed " << seed << " eps " << eps);
            const DbscanConfig config{eps, min_points};
            const std::vector<int> labels = Dbscan(points, config);
            EXPECT_EQ(labels, NaiveDbscan(points, config));
            const std::set<int> ids(labels.begin(), labels.end());
            EXPECT_GE(ids.size(), 2u);  // not trivially all noise or all one cluster
        }
    }
}

TEST(Dbscan, ClusterIdsAreConsecutiveInOrderOfFirstSeed) {
    const std::vector<int> labels = Dbscan(BlobsAndNoise(3), DbscanConfig{});
    int next = 0;
    for (const int label : labels) {
        if (label == kNoise || label < next) continue;
        EXPECT_EQ(label, next);
        ++next;
    }
    EXPECT_GE(next, 3);
}

TEST(Dbscan, EmptyAndSinglePoint) {
    EXPECT_TRUE(Dbscan({}, DbscanConfig{}).empty());
    EXPECT_EQ(Dbscan({{1.f, 2.f, 3.f}}, DbscanConfig{0.15, 1}), std::vector<int>{0});
    EXPECT_EQ(Dbscan({{1.f, 2.f, 3.f}}, DbscanConfig{0.15, 2}), std::vector<int>{kNoise});
}

TEST(Dbscan, PointExactlyAtEpsIsANeighbour) {
    const Cloud pair{{0, 0, 0}, {0.5f, 0, 0}};
    EXPECT_EQ(Dbscan(pair, DbscanConfig{0.5, 2}), (std::vector<int>{0, 0}));
    EXPECT_EQ(Dbscan(pair, DbscanConfig{0.49, 2}), (std::vector<int>{kNoise, kNoise}));
}

TEST(Dbscan, BorderPointGoesToFirstClusterThatReachesIt) {
    // Two lines of points at x <= -0.5 and x >= 0.5 (spacing 0.25, eps 0.5, min 4). The origin
    // has 3 points within eps (itself, -0.5, 0.5), so it is not core but lies within eps of a
    // core point of each line. It comes first, so it starts as noise, and must end up in
    // cluster 0, the left line, whose seed (index 1) comes first.
    Cloud points{{0.f, 0.f, 0.f}};
    for (int i = 0; i < 5; ++i) points.emplace_back(-0.5f - 0.25f * static_cast<float>(i), 0, 0);
    for (int i = 0; i < 5; ++i) points.emplace_back(0.5f + 0.25f * static_cast<float>(i), 0, 0);
    const DbscanConfig config{0.5, 4};
    const std::vector<int> labels = Dbscan(points, config);
    EXPECT_EQ(labels, NaiveDbscan(points, config));
    EXPECT_EQ(labels[0], 0);
    for (int i = 1; i <= 5; ++i) EXPECT_EQ(labels[static_cast<size_t>(i)], 0);
    for (int i = 6; i <= 10; ++i) EXPECT_EQ(labels[static_cast<size_t>(i)], 1);
}

TEST(Dbscan, TwoBlobsOneMetreApartAreTwoClusters) {
    const Cloud a = test::MakeBlob({0.f, 0.f, 1.f}, 300, 0.05f, 1);
    const Cloud b = test::MakeBlob({1.f, 0.f, 1.f}, 300, 0.05f, 2);
    const std::vector<int> labels = Dbscan(test::Concat(a, b), DbscanConfig{});
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(labels[i], labels[0]);
    for (size_t i = a.size(); i < labels.size(); ++i) EXPECT_EQ(labels[i], labels[a.size()]);
    EXPECT_EQ(labels[0], 0);
    EXPECT_EQ(labels[a.size()], 1);
}

TEST(Dbscan, VoxelisedColumnsThirtyCentimetresApartStaySeparate) {
    const Cloud left = VoxelFilter(Column(0.f), 0.05);
    const Cloud right = VoxelFilter(Column(0.7f), 0.05);  // 0.3 m gap between the boxes
    const std::vector<int> labels = Dbscan(test::Concat(left, right), DbscanConfig{});
    for (size_t i = 0; i < left.size(); ++i) ASSERT_EQ(labels[i], 0) << i;
    for (size_t i = left.size(); i < labels.size(); ++i) ASSERT_EQ(labels[i], 1) << i;
}

}  // namespace
}  // namespace dynobs
