#include "dynobs/core/point_grid.hpp"

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "test_utils.hpp"

namespace dynobs {
namespace {

std::vector<int> Visited(const PointGrid& grid, const Eigen::Vector3f& q, float r) {
    std::vector<int> out;
    grid.VisitWithin(q, r, [&](int i) {
        out.push_back(i);
        return true;
    });
    return out;
}

/// What VisitWithin promises: the points within r (inclusive), ordered by cell (z, then y, then
/// x) and, within a cell, by input index.
std::vector<int> BruteForceVisitOrder(const Cloud& points, const PointGrid& grid,
                                      const Eigen::Vector3f& q, float r) {
    std::vector<std::tuple<int, int, int, int>> found;
    for (size_t i = 0; i < points.size(); ++i)
        if ((points[i] - q).squaredNorm() <= r * r) {
            const Eigen::Vector3i c = grid.CellOf(points[i]);
            found.emplace_back(c.z(), c.y(), c.x(), static_cast<int>(i));
        }
    std::sort(found.begin(), found.end());
    std::vector<int> order;
    for (const auto& f : found) order.push_back(std::get<3>(f));
    return order;
}

TEST(PointGrid, CountMatchesBruteForceOnRandomCloud) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-2.f, 2.f);
    Cloud points(2000);
    for (auto& p : points) p = {u(rng), u(rng), u(rng)};
    const PointGrid grid(points, 0.3f);
    for (int q = 0; q < 100; ++q) {
        const Eigen::Vector3f query(u(rng), u(rng), u(rng));
        for (const float r : {0.1f, 0.3f, 0.7f}) {
            int brute = 0;
            for (const auto& p : points) brute += (p - query).squaredNorm() <= r * r;
            EXPECT_EQ(grid.CountWithin(query, r, 1 << 30), brute);
            EXPECT_EQ(grid.AnyWithin(query, r), brute > 0);
        }
    }
}

TEST(PointGrid, CountStopsAtLimit) {
    const Cloud points(50, Eigen::Vector3f(1.f, 1.f, 1.f));
    const PointGrid grid(points, 0.1f);
    EXPECT_EQ(grid.CountWithin({1.f, 1.f, 1.f}, 0.05f, 10), 10);
}

TEST(PointGrid, NegativeCoordinatesFallInTheirOwnCells) {
    const Cloud points{{-0.01f, 0.f, 0.f}, {0.01f, 0.f, 0.f}};
    const PointGrid grid(points, 1.f);
    EXPECT_NE(grid.CellOf(points[0]).x(), grid.CellOf(points[1]).x());
    EXPECT_EQ(grid.CountWithin({0.f, 0.f, 0.f}, 0.02f, 10), 2);
}

TEST(PointGrid, CompactCloudIsDenseAndFarSpreadCloudFallsBackToHash) {
    const Cloud compact = test::RandomCloud(500, -1.f, 1.f, 3);
    EXPECT_TRUE(PointGrid(compact, 0.1f).dense());
    // Two points 1 km apart at 1 cm cells: a box of 1e15 cells, far over the dense limit.
    EXPECT_FALSE(PointGrid(Cloud{{0.f, 0.f, 0.f}, {1e3f, 1e3f, 1e3f}}, 0.01f).dense());
    EXPECT_FALSE(PointGrid(Cloud{}, 0.1f).dense());
}

TEST(PointGrid, DenseAndHashVisitTheSameNeighboursInCellThenInputOrder) {
    // Points on cell borders and duplicates, so that cells hold several points and ties occur.
    Cloud points = test::RandomCloud(3000, -1.f, 1.f, 11);
    for (int i = 0; i < 200; ++i)
        points.push_back(points[static_cast<size_t>(i * 7)].array().round() * 0.5f);
    Cloud spread = points;
    spread.push_back({5e3f, -5e3f, 5e3f});  // far from every query; forces the hash map
    const PointGrid dense(points, 0.25f), hash(spread, 0.25f);
    ASSERT_TRUE(dense.dense());
    ASSERT_FALSE(hash.dense());
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> u(-1.2f, 1.2f);
    for (int q = 0; q < 60; ++q) {
        const Eigen::Vector3f query(u(rng), u(rng), u(rng));
        for (const float r : {0.1f, 0.25f, 0.6f}) {
            const std::vector<int> expected = BruteForceVisitOrder(points, dense, query, r);
            EXPECT_EQ(Visited(dense, query, r), expected);
            EXPECT_EQ(Visited(hash, query, r), expected);
        }
    }
}

TEST(PointGrid, HashFallbackCountsMatchBruteForce) {
    Cloud points = test::RandomCloud(2000, -2.f, 2.f, 8);
    points.push_back({-4e3f, 4e3f, 0.f});
    const PointGrid grid(points, 0.3f);
    ASSERT_FALSE(grid.dense());
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(-2.f, 2.f);
    for (int q = 0; q < 50; ++q) {
        const Eigen::Vector3f query(u(rng), u(rng), u(rng));
        int brute = 0;
        for (const auto& p : points) brute += (p - query).squaredNorm() <= 0.5f * 0.5f;
        EXPECT_EQ(grid.CountWithin(query, 0.5f, 1 << 30), brute);
        EXPECT_EQ(grid.CountWithin(query, 0.5f, 5), std::min(brute, 5));
    }
}

TEST(PointGrid, CollectWithinGivesTheVisitOrderOnBothStorages) {
    Cloud points = test::RandomCloud(2000, -1.f, 1.f, 5);
    const PointGrid dense(points, 0.2f);
    points.push_back({3e3f, 3e3f, 3e3f});
    const PointGrid hash(points, 0.2f);
    ASSERT_TRUE(dense.dense());
    ASSERT_FALSE(hash.dense());
    for (const Eigen::Vector3f& q : {points[0], points[17], Eigen::Vector3f(0.05f, -0.1f, 0.3f)})
        for (const PointGrid* grid : {&dense, &hash}) {
            std::vector<int> collected{-7};  // appended to, not replaced
            grid->CollectWithin(q, 0.45f, collected);
            std::vector<int> expected{-7};
            const std::vector<int> visited = Visited(*grid, q, 0.45f);
            expected.insert(expected.end(), visited.begin(), visited.end());
            EXPECT_EQ(collected, expected);
        }
}

TEST(PointGrid, CountsMatchBruteForceAndStopAtTheLimitOnBothStorages) {
    Cloud points = test::RandomCloud(3000, -1.f, 1.f, 21);
    const PointGrid dense(points, 0.5f);
    points.push_back({-3e3f, 3e3f, 3e3f});
    const PointGrid hash(points, 0.5f);
    std::mt19937 rng(22);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    for (int q = 0; q < 40; ++q) {
        const Eigen::Vector3f query(u(rng), u(rng), u(rng));
        int brute = 0;
        for (const auto& p : points) brute += (p - query).squaredNorm() <= 0.5f * 0.5f;
        for (const PointGrid* grid : {&dense, &hash})
            for (const int stop : {1, 7, 31, 1 << 30})  // stops inside and between blocks
                EXPECT_EQ(grid->CountWithin(query, 0.5f, stop), std::min(brute, stop));
    }
}

TEST(PointGrid, StopAtBelowOneStopsAtTheFirstPoint) {
    const Cloud points(5, Eigen::Vector3f(0.f, 0.f, 0.f));
    const PointGrid grid(points, 0.1f);
    EXPECT_EQ(grid.CountWithin({0.f, 0.f, 0.f}, 0.1f, 0), 1);
    EXPECT_EQ(grid.CountWithin({1.f, 0.f, 0.f}, 0.1f, 0), 0);
}

TEST(PointGrid, AnyCloserThanExcludesThePointAtExactlyTheRadius) {
    const Cloud points{{0.5f, 0.f, 0.f}};
    const PointGrid grid(points, 0.25f);
    EXPECT_TRUE(grid.AnyWithin({0.f, 0.f, 0.f}, 0.5f));
    EXPECT_FALSE(grid.AnyCloserThan({0.f, 0.f, 0.f}, 0.5f));
    EXPECT_TRUE(grid.AnyCloserThan({0.01f, 0.f, 0.f}, 0.5f));
}

TEST(PointGrid, KeepsItsOwnCopyOfThePoints) {
    Cloud points{{0.f, 0.f, 0.f}, {0.1f, 0.f, 0.f}};
    const PointGrid grid(points, 0.5f);
    points.assign(2, Eigen::Vector3f(9.f, 9.f, 9.f));
    EXPECT_EQ(grid.CountWithin({0.f, 0.f, 0.f}, 0.2f, 10), 2);
}

}  // namespace
}  // namespace dynobs
