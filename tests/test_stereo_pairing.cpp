/// StereoPairer: left and right images paired by stamp as a bag streams them (record order).
#include <gtest/gtest.h>

#include <vector>

#include "dynobs/io/stereo_pairing.hpp"

namespace dynobs {
namespace {

using Pairer = StereoPairer<int>;
constexpr std::int64_t kMs = 1000000;  // ns

/// Every pair `p` gives now, as (left value, right value).
std::vector<std::pair<int, int>> Drain(Pairer& p, bool final) {
    std::vector<std::pair<int, int>> out;
    while (auto pair = p.Next(final)) out.emplace_back(pair->left.value, pair->right.value);
    return out;
}

TEST(StereoPairing, EqualStampsPairAtOnceInEitherOrder) {
    Pairer p({});
    p.AddLeft(0, 10);
    EXPECT_TRUE(Drain(p, false).empty());
    p.AddRight(0, 20);
    EXPECT_EQ(Drain(p, false), (std::vector<std::pair<int, int>>{{10, 20}}));
    p.AddRight(50 * kMs, 21);  // the right image first this time
    p.AddLeft(50 * kMs, 11);
    EXPECT_EQ(Drain(p, false), (std::vector<std::pair<int, int>>{{11, 21}}));
    EXPECT_EQ(p.left_dropped() + p.right_dropped(), 0u);
}

TEST(StereoPairing, ExactModeDropsALeftImageOnceALaterRightOneHasCome) {
    Pairer p({});
    p.AddLeft(0, 10);
    p.AddRight(3 * kMs, 20);  // never equal: left 0 can no longer pair
    EXPECT_TRUE(Drain(p, false).empty());
    EXPECT_EQ(p.left_dropped(), 1u);
    ASSERT_TRUE(p.nearest_unpaired_gap_ns());
    EXPECT_EQ(*p.nearest_unpaired_gap_ns(), 3 * kMs);
    EXPECT_TRUE(Drain(p, true).empty());  // the end: the right one is dropped too
    EXPECT_EQ(p.right_dropped(), 1u);
}

TEST(StereoPairing, NearestModeWaitsUntilNoNearerRightImageCanCome) {
    Pairer p({10 * kMs, 30});
    p.AddLeft(100 * kMs, 1);
    p.AddRight(94 * kMs, 2);  // within 10 ms, but one at 100..110 ms may still come
    EXPECT_TRUE(Drain(p, false).empty());
    p.AddRight(103 * kMs, 3);  // nearer
    EXPECT_TRUE(Drain(p, false).empty());
    p.AddRight(150 * kMs, 4);  // past 110 ms: decided
    EXPECT_EQ(Drain(p, false), (std::vector<std::pair<int, int>>{{1, 3}}));
    EXPECT_EQ(p.right_dropped(), 1u);  // 94 ms, older than the one taken
    p.AddLeft(200 * kMs, 5);           // 50 ms from 150: no partner within 10 ms
    EXPECT_TRUE(Drain(p, true).empty());
    EXPECT_EQ(p.left_dropped(), 1u);
    EXPECT_EQ(*p.nearest_unpaired_gap_ns(), 6 * kMs);  // 94 ms's gap to left 100
}

TEST(StereoPairing, ImagesWithoutAPartnerDoNotGrowTheQueues) {
    // A right camera whose clock is 7 ms off: nothing pairs exactly, memory stays bounded.
    Pairer p({0, 5});
    for (int i = 0; i < 10000; ++i) {
        p.AddLeft(i * 50 * kMs, i);
        p.AddRight(i * 50 * kMs + 7 * kMs, i);
        EXPECT_TRUE(Drain(p, false).empty());
    }
    Drain(p, true);
    EXPECT_EQ(p.left_dropped(), 10000u);
    EXPECT_EQ(p.right_dropped(), 10000u);
    EXPECT_EQ(*p.nearest_unpaired_gap_ns(), 7 * kMs);
    // Only right images (the left topic ended): the queue keeps the newest queue_size.
    Pairer only_right({0, 5});
    for (int i = 0; i < 100; ++i) only_right.AddRight(i * kMs, i);
    EXPECT_EQ(only_right.right_dropped(), 95u);
}

TEST(StereoPairing, ClearStartsAgain) {
    Pairer p({});
    p.AddLeft(0, 1);
    p.AddRight(5, 2);
    Drain(p, true);
    p.Clear();
    EXPECT_EQ(p.left_dropped() + p.right_dropped(), 0u);
    EXPECT_FALSE(p.nearest_unpaired_gap_ns());
    p.AddLeft(0, 1);
    p.AddRight(0, 2);
    EXPECT_EQ(Drain(p, false).size(), 1u);
}

TEST(StereoPairing, DefaultsAreExactStampsAndAQueueOfThirty) {
    const StereoPairingConfig d;
    EXPECT_EQ(d.max_dt_ns, 0);
    EXPECT_EQ(d.queue_size, 30u);
}

}  // namespace
}  // namespace dynobs
