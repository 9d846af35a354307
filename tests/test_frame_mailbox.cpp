#include "dynobs/pipeline/frame_mailbox.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace dynobs {
namespace {

TEST(FrameMailbox, TakeGetsTheLatestValueAndCountsTheReplacedOnesAsDropped) {
    FrameMailbox<int> box;
    box.Put(1);
    box.Put(2);
    box.Put(3);
    EXPECT_EQ(box.Take(), 3);
    EXPECT_EQ(box.put(), 3u);
    EXPECT_EQ(box.dropped(), 2u);
    box.Put(4);
    EXPECT_EQ(box.Take(), 4);
    EXPECT_EQ(box.dropped(), 2u);
}

TEST(FrameMailbox, CloseWakesAWaitingTakeAndLaterPutsAreIgnored) {
    FrameMailbox<int> box;
    std::optional<int> got = 7;
    std::thread consumer([&] { got = box.Take(); });
    box.Close();
    consumer.join();
    EXPECT_FALSE(got.has_value());
    box.Put(5);
    EXPECT_FALSE(box.Take().has_value());
    EXPECT_EQ(box.put(), 0u);
}

TEST(FrameMailbox, ASlowConsumerSeesIncreasingValuesAndEveryValueIsTakenOrDropped) {
    FrameMailbox<int> box;
    constexpr int kValues = 20000;
    std::vector<int> taken;
    std::thread consumer([&] {
        while (const std::optional<int> v = box.Take()) {
            taken.push_back(*v);
            if (*v == kValues - 1) break;
        }
    });
    for (int i = 0; i < kValues; ++i) box.Put(i);
    consumer.join();
    ASSERT_FALSE(taken.empty());
    EXPECT_EQ(taken.back(), kValues - 1);
    for (size_t i = 1; i < taken.size(); ++i) EXPECT_LT(taken[i - 1], taken[i]);
    EXPECT_EQ(taken.size() + box.dropped(), static_cast<size_t>(kValues));
}

}  // namespace
}  // namespace dynobs
