#include "dynobs/pipeline/timing.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <numeric>

namespace dynobs {

const char* ToString(Module m) {
    switch (m) {
        case Module::kPointCloudGeneration: return "Point Cloud Generation";
        case Module::kPeopleDetector: return "2D People Detector";
        case Module::kFiltering: return "Point Cloud Filtering";
        case Module::kClustering: return "Clustering and 3D Tracking";
        case Module::kClassification: return "Classification as Dynamic or Static";
        case Module::kMotion: return "Motion Estimation";
        case Module::kFusion:
            return "Fusion of 2D and 3D Tracks";
        case Module::kOutput:
            return "Objects and Voting History";
        case Module::kCostGrid: return "2D Cost Grid";
        case Module::kOdometry: return "Stereo Odometry";
        case Module::kCount: break;
    }
    return "unknown";
}

double ProcessCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double ModuleTimes::total_ms() const { return std::accumulate(ms.begin(), ms.end(), 0.0); }

double Median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    const size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
    const double upper = v[mid];
    if (v.size() % 2 == 1) return upper;
    return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
}

std::vector<TimingRow> SummarizeTimes(const std::vector<ModuleTimes>& frames) {
    std::vector<TimingRow> rows;
    double sum = 0.0;
    for (int m = 0; m < static_cast<int>(Module::kCount); ++m) {
        std::vector<double> values;
        values.reserve(frames.size());
        for (const ModuleTimes& f : frames) values.push_back(f.ms[static_cast<size_t>(m)]);
        rows.push_back({ToString(static_cast<Module>(m)), Median(std::move(values)), 0.0});
        sum += rows.back().median_ms;
    }
    for (TimingRow& r : rows) r.percent = sum > 0.0 ? 100.0 * r.median_ms / sum : 0.0;
    return rows;
}

PaperTiming SummarizePaperTiming(const std::vector<ModuleTimes>& frames) {
    const auto median_of = [&](auto&& value) {
        std::vector<double> values;
        values.reserve(frames.size());
        for (const ModuleTimes& f : frames) values.push_back(value(f));
        return Median(std::move(values));
    };
    const auto ms = [](const ModuleTimes& f, Module m) { return f.ms[static_cast<size_t>(m)]; };
    const auto remaining = [&](const ModuleTimes& f) {
        return ms(f, Module::kClustering) + ms(f, Module::kMotion) + ms(f, Module::kFusion) +
               ms(f, Module::kOutput) + ms(f, Module::kCostGrid);
    };
    const auto core = [&](const ModuleTimes& f) {
        return ms(f, Module::kFiltering) + ms(f, Module::kClassification) + remaining(f);
    };
    PaperTiming t;
    t.point_cloud_generation =
        median_of([&](const ModuleTimes& f) { return ms(f, Module::kPointCloudGeneration); });
    t.people_detector =
        median_of([&](const ModuleTimes& f) { return ms(f, Module::kPeopleDetector); });
    t.filtering = median_of([&](const ModuleTimes& f) { return ms(f, Module::kFiltering); });
    t.classification =
        median_of([&](const ModuleTimes& f) { return ms(f, Module::kClassification); });
    t.remaining = median_of(remaining);
    t.odometry = median_of([&](const ModuleTimes& f) { return ms(f, Module::kOdometry); });
    t.core = median_of(core);
    t.total = median_of([](const ModuleTimes& f) { return f.total_ms(); });
    return t;
}

std::string FormatTimingTable(const std::vector<TimingRow>& rows) {
    std::string out;
    char line[128];
    std::snprintf(line, sizeof line, "%-38s %12s %12s\n", "Module", "Timing [ms]", "Portion [%]");
    out += line;
    out += std::string(64, '-') + "\n";
    double total = 0.0;
    for (const TimingRow& r : rows) {
        std::snprintf(line, sizeof line, "%-38s %12.2f %12.1f\n", r.module.c_str(), r.median_ms,
                      r.percent);
        out += line;
        total += r.median_ms;
    }
    out += std::string(64, '-') + "\n";
    std::snprintf(line, sizeof line, "%-38s %12.2f %12.1f\n", "Total (sum of medians)", total,
                  total > 0.0 ? 100.0 : 0.0);
    return out + line;
}

}  // namespace dynobs
