#include "dynobs/pipeline/timing.hpp"

#include <ctime>
#include <thread>

#include <gtest/gtest.h>

namespace dynobs {
namespace {

TEST(Timing, SummaryGivesMedianPerModuleAndShares) {
    std::vector<ModuleTimes> frames(3);
    frames[0].ms[0] = 1.0;
    frames[1].ms[0] = 9.0;
    frames[2].ms[0] = 3.0;
    for (auto& f : frames) f.ms[2] = 1.0;
    const auto rows = SummarizeTimes(frames);
    ASSERT_EQ(rows.size(), static_cast<size_t>(Module::kCount));
    EXPECT_DOUBLE_EQ(rows[0].median_ms, 3.0);
    EXPECT_DOUBLE_EQ(rows[2].median_ms, 1.0);
    EXPECT_DOUBLE_EQ(rows[0].percent, 75.0);
    EXPECT_DOUBLE_EQ(rows[2].percent, 25.0);
    EXPECT_EQ(rows[0].module, "Point Cloud Generation");
}

TEST(Timing, MedianOfEvenCountIsMeanOfMiddlePair) {
    std::vector<ModuleTimes> frames(4);
    const double values[] = {4.0, 1.0, 3.0, 2.0};
    for (int i = 0; i < 4; ++i) frames[static_cast<size_t>(i)].ms[1] = values[i];
    EXPECT_DOUBLE_EQ(SummarizeTimes(frames)[1].median_ms, 2.5);
}

TEST(Timing, EmptyInputGivesZeroRows) {
    for (const auto& row : SummarizeTimes({})) {
        EXPECT_EQ(row.median_ms, 0.0);
        EXPECT_EQ(row.percent, 0.0);
    }
}

TEST(Timing, PaperGroupsAreMediansOfPerFrameSums) {
    // Clustering and cost grid peak in different frames: the median of their per-frame sum
    // (remaining) is not the sum of their medians.
    std::vector<ModuleTimes> frames(3);
    const auto set = [](ModuleTimes& f, Module m, double ms) { f.ms[static_cast<size_t>(m)] = ms; };
    set(frames[0], Module::kClustering, 10.0);
    set(frames[1], Module::kCostGrid, 10.0);
    set(frames[2], Module::kMotion, 1.0);
    for (ModuleTimes& f : frames) {
        set(f, Module::kPointCloudGeneration, 20.0);
        set(f, Module::kFiltering, 2.0);
        set(f, Module::kClassification, 3.0);
    }
    const PaperTiming t = SummarizePaperTiming(frames);
    EXPECT_DOUBLE_EQ(t.point_cloud_generation, 20.0);
    EXPECT_DOUBLE_EQ(t.people_detector, 0.0);
    EXPECT_DOUBLE_EQ(t.filtering, 2.0);
    EXPECT_DOUBLE_EQ(t.classification, 3.0);
    EXPECT_DOUBLE_EQ(t.remaining, 10.0);  // per frame 10, 10, 1; the modules' medians are 0
    EXPECT_DOUBLE_EQ(t.core, 15.0);       // 15, 15, 6
    EXPECT_DOUBLE_EQ(t.total, 35.0);
}

TEST(Timing, ScopedTimerAccumulatesElapsedTime) {
    ModuleTimes t;
    {
        ScopedTimer timer(t, Module::kFiltering);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    EXPECT_GE(t.ms[static_cast<int>(Module::kFiltering)], 1.5);
    EXPECT_DOUBLE_EQ(t.total_ms(), t.ms[static_cast<int>(Module::kFiltering)]);
}

TEST(Timing, ProcessCpuTimeCountsAWorkingThreadAndNotASleepingOne) {
    const double sleep_start = ProcessCpuSeconds();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const double asleep = ProcessCpuSeconds() - sleep_start;
    // Another thread busy for 30 ms of its own CPU time (its thread clock), while this one waits.
    const double work_start = ProcessCpuSeconds();
    std::thread([] {
        const auto thread_cpu = [] {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
        };
        const double start = thread_cpu();
        volatile double x = 0.0;
        while (thread_cpu() - start < 0.03) x = x + 1.0;
    }).join();
    const double working = ProcessCpuSeconds() - work_start;
    EXPECT_GE(working, 0.03);
    EXPECT_LT(asleep, 0.02);
}

TEST(Timing, TableListsEveryModuleAndTheTotal) {
    std::vector<ModuleTimes> frames(1);
    frames[0].ms[0] = 3.0;
    frames[0].ms[1] = 1.0;
    const std::string table = FormatTimingTable(SummarizeTimes(frames));
    EXPECT_NE(table.find("Point Cloud Generation"), std::string::npos);
    EXPECT_NE(table.find("2D People Detector"), std::string::npos);
    EXPECT_NE(table.find("75.0"), std::string::npos);
    EXPECT_NE(table.find("Total (sum of medians)"), std::string::npos);
    EXPECT_NE(table.find("4.00"), std::string::npos);
}

}  // namespace
}  // namespace dynobs
