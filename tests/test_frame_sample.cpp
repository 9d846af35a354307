#include "dynobs/report/frame_sample.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace dynobs {
namespace {

TEST(FrameSample, KeepsEveryValueInOrderUpToItsCapacity) {
    FrameSample<int> sample(5);
    for (int i = 0; i < 5; ++i) sample.Add(i);
    EXPECT_EQ(sample.values(), (std::vector<int>{0, 1, 2, 3, 4}));
    EXPECT_EQ(sample.seen(), 5u);
}

TEST(FrameSample, StaysAtItsCapacityAndKeepsAUniformSampleOfALongRun) {
    FrameSample<int> sample(1000, 7);
    const int n = 100000;
    for (int i = 0; i < n; ++i) sample.Add(i);
    ASSERT_EQ(sample.values().size(), 1000u);
    EXPECT_EQ(sample.seen(), static_cast<std::uint64_t>(n));
    std::vector<int> sorted = sample.values();
    std::sort(sorted.begin(), sorted.end());
    // Uniform over [0, n): the median within ~3 standard errors (n / (2 sqrt(1000)) ~ 1600).
    EXPECT_NEAR(sorted[500], n / 2, 5000);
    // Values from the whole run, not only its start or end.
    EXPECT_LT(sorted.front(), n / 10);
    EXPECT_GT(sorted.back(), n - n / 10);
}

TEST(FrameSample, IsTheSameForTheSameSeed) {
    FrameSample<int> a(10, 3), b(10, 3);
    for (int i = 0; i < 1000; ++i) {
        a.Add(i);
        b.Add(i);
    }
    EXPECT_EQ(a.values(), b.values());
}

}  // namespace
}  // namespace dynobs
