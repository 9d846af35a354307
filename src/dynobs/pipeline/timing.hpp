#pragma once
/// Per-module wall-clock times, in the rows of the paper's Table I.
#include <array>
#include <chrono>
#include <string>
#include <vector>

namespace dynobs {

enum class Module : int {
    kPointCloudGeneration,  ///< matching + WLS + reprojection
    kPeopleDetector,
    kFiltering,
    kClustering,      ///< clustering, box refinement and 3-D tracking
    kClassification,  ///< per-point voting, the class over tau, the person rule
    kMotion,          ///< Kalman filters and re-association
    kFusion,          ///< people boxes to cluster tracks, association frequency (III-F)
    kOutput,          ///< the frame's objects and labels, the voting history kept
    kCostGrid,
    kOdometry,  ///< corner tracking (stereo worker) and the pose (core), issue 13
    kCount
};
const char* ToString(Module m);

/// CPU time the whole process has used so far, every thread, user and system [s]
/// (CLOCK_PROCESS_CPUTIME_ID): the difference over a run, divided by its frames, is what a frame
/// costs the cores a robot shares with its planner.
double ProcessCpuSeconds();

/// Milliseconds per module for one frame.
struct ModuleTimes {
    std::array<double, static_cast<int>(Module::kCount)> ms{};
    double total_ms() const;
};

/// Times a scope into ModuleTimes: `{ ScopedTimer t(times, Module::kFiltering); ... }`.
class ScopedTimer {
public:
    ScopedTimer(ModuleTimes& times, Module m)
        : times_(times), m_(m), start_(std::chrono::steady_clock::now()) {}
    ~ScopedTimer() {
        const auto dt = std::chrono::steady_clock::now() - start_;
        times_.ms[static_cast<int>(m_)] += std::chrono::duration<double, std::milli>(dt).count();
    }
    ScopedTimer(const ScopedTimer&) = delete;
    ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
    ModuleTimes& times_;
    Module m_;
    std::chrono::steady_clock::time_point start_;
};

/// Median of each module over frames, and its share of the summed medians [%], as Table I.
struct TimingRow {
    std::string module;
    double median_ms{0.0};
    double percent{0.0};
};
std::vector<TimingRow> SummarizeTimes(const std::vector<ModuleTimes>& frames);
/// The median of `values` (the mean of the middle pair for an even count); 0 when empty.
double Median(std::vector<double> values);

/// Medians over frames of the groups of the paper's Table I [ms]. Each group is summed per
/// frame before the median is taken, so core is the median of the per-frame core time.
struct PaperTiming {
    double point_cloud_generation{0.0};
    double people_detector{0.0};
    double filtering{0.0};
    double classification{0.0};
    /// clustering + 3-D tracking, motion estimation, fusion, output, cost grid
    double remaining{0.0};
    /// The stereo odometry's corner tracking and pose (issue 13; the paper's poses are external)
    double odometry{0.0};
    double core{0.0};       ///< filtering + classification + remaining (paper: 21 ms)
    double total{0.0};      ///< every module
};

PaperTiming SummarizePaperTiming(const std::vector<ModuleTimes>& frames);

/// The rows as a text table in the layout of the paper's Table I, with a total row.
std::string FormatTimingTable(const std::vector<TimingRow>& rows);

}  // namespace dynobs
