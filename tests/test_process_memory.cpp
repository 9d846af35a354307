#include "dynobs/report/process_memory.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace dynobs {
namespace {

TEST(ProcessMemory, ParsesResidentAndPeakFromProcStatus) {
    const std::string status =
        "Name:\tdynobs\nVmPeak:\t  900000 kB\nVmHWM:\t  123456 kB\nVmRSS:\t  100000 kB\n"
        "Threads:\t3\n";
    const auto m = ParseProcStatus(status);
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->rss_kb, 100000);
    EXPECT_EQ(m->peak_rss_kb, 123456);
}

TEST(ProcessMemory, IsUnknownWhenAFieldIsMissing) {
    EXPECT_FALSE(ParseProcStatus("VmRSS:\t100 kB\n").has_value());
    EXPECT_FALSE(ParseProcStatus("").has_value());
}

TEST(ProcessMemory, PeakOfThisProcessFollowsAnAllocationItTouches) {
    const auto before = ReadProcessMemory();
    ASSERT_TRUE(before.has_value()) << "no /proc/self/status on this system";
    EXPECT_GE(before->peak_rss_kb, before->rss_kb);
    std::vector<char> block(64 << 20, 1);  // 64 MiB, every page written
    const auto after = ReadProcessMemory();
    ASSERT_TRUE(after.has_value());
    EXPECT_GE(after->peak_rss_kb, before->rss_kb + (60 << 10)) << int{block[12345]};
}

}  // namespace
}  // namespace dynobs
