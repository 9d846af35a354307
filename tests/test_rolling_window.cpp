#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "dynobs/core/rolling_window.hpp"

namespace dynobs {
namespace {

/// Naive reference: a new array, each cell read from its source or filled.
template <typename T>
std::vector<T> NaiveShift(const std::vector<T>& cells, int w, int h, const Eigen::Vector2i& s,
                          T fill) {
    std::vector<T> out(cells.size(), fill);
    for (int iy = 0; iy < h; ++iy)
        for (int ix = 0; ix < w; ++ix) {
            const int sx = ix + s.x(), sy = iy + s.y();
            if (sx >= 0 && sx < w && sy >= 0 && sy < h)
                out[static_cast<size_t>(iy * w + ix)] = cells[static_cast<size_t>(sy * w + sx)];
        }
    return out;
}

TEST(RollingWindow, ShiftCellsMatchesTheNaiveShiftOnRandomArraysAndShifts) {
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> side(1, 12), value(0, 255);
    for (int trial = 0; trial < 500; ++trial) {
        const int w = side(rng), h = side(rng);
        std::uniform_int_distribution<int> sx(-w - 1, w + 1), sy(-h - 1, h + 1);
        const Eigen::Vector2i shift(sx(rng), sy(rng));
        std::vector<std::uint8_t> bytes(static_cast<size_t>(w * h));
        std::vector<double> stamps(bytes.size());
        for (size_t i = 0; i < bytes.size(); ++i) {
            bytes[i] = static_cast<std::uint8_t>(value(rng));
            stamps[i] = 0.5 * value(rng);
        }
        const auto expected_bytes = NaiveShift(bytes, w, h, shift, std::uint8_t{7});
        const auto expected_stamps = NaiveShift(stamps, w, h, shift, -1.0);
        ShiftCells(bytes, w, h, shift, std::uint8_t{7});
        ShiftCells(stamps, w, h, shift, -1.0);
        EXPECT_EQ(bytes, expected_bytes) << w << "x" << h << " by " << shift.transpose();
        EXPECT_EQ(stamps, expected_stamps) << w << "x" << h << " by " << shift.transpose();
    }
}

TEST(RollingWindow, ParsesExactlyOffOnAndAuto) {
    EXPECT_EQ(ParseRollingMode("off"), RollingMode::kOff);
    EXPECT_EQ(ParseRollingMode("on"), RollingMode::kOn);
    EXPECT_EQ(ParseRollingMode("auto"), RollingMode::kAuto);
    for (const char* bad : {"", "true", "ON", "auto ", "rolling"})
        EXPECT_FALSE(ParseRollingMode(bad).has_value()) << bad;
}

TEST(RollingWindow, CellsToCenterTruncatesTowardsZeroAndReachIsStrict) {
    const Eigen::Vector2d origin(-10.0, -10.0), size(20.0, 20.0);
    EXPECT_EQ(CellsToCenter(origin, size, 0.05, {0.0, 0.0}), Eigen::Vector2d(0.0, 0.0));
    EXPECT_EQ(CellsToCenter(origin, size, 0.05, {0.07, -0.07}), Eigen::Vector2d(1.0, -1.0));
    EXPECT_EQ(CellsToCenter(origin, size, 0.05, {-1.0001, 2.0}), Eigen::Vector2d(-20.0, 40.0));
    EXPECT_FALSE(ReachesPastEdge(origin, size, {5.0, -5.0}, 5.0));  // exactly at the edge
    EXPECT_TRUE(ReachesPastEdge(origin, size, {5.01, 0.0}, 5.0));
    EXPECT_TRUE(ReachesPastEdge(origin, size, {0.0, -5.01}, 5.0));
    EXPECT_TRUE(ReachesPastEdge(origin, size, {0.0, 0.0}, INFINITY));
}

}  // namespace
}  // namespace dynobs
