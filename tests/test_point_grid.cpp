#include "dynobs/core/point_grid.hpp"

#include <random>

#include <gtest/gtest.h>

namespace dynobs {
namespace {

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

}  // namespace
}  // namespace dynobs
