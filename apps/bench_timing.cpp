#include "bench_timing.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "core_comparison.hpp"
#include "dynobs/io/dataset.hpp"
#include "dynobs/io/detector_factory.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/number_text.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs/pipeline/pipelined_runner.hpp"
#include "dynobs/pipeline/timing.hpp"
#include "dynobs/report/suite_report.hpp"

namespace dynobs::cli {
namespace {

using Clock = std::chrono::steady_clock;

/// Every how many frames the dynobs and PCL cores are compared (each PCL core takes ~40 ms).
constexpr int kCoreComparisonStride = 2;

struct Timed {
    std::vector<ModuleTimes> frames;
    std::vector<double> latencies_ms;
    double wall_s{0.0};
};

Timed TimeJob(const TimingJob& job, int max_frames, CoreComparison& cores) {
    const StereoDataset dataset = StereoDataset::Open(job.dataset_dir, DatasetOptions{});
    RequireStereoFitsImages(job.config.stereo, dataset.camera().width, dataset.camera().height,
                            job.dataset_dir);
    const size_t total = std::min(dataset.size(), static_cast<size_t>(max_frames));
    std::vector<StereoFrame> frames;
    frames.reserve(total);
    for (size_t i = 0; i < total; ++i) frames.push_back(dataset.Frame(i));
    const std::unique_ptr<Pipeline> pipeline = MakePipeline(job.config);
    Timed t;
    size_t next = 0;
    const Clock::time_point start = Clock::now();
    RunPipelined(
        *pipeline,
        [&]() -> std::optional<StereoFrame> {
            if (next >= frames.size()) return std::nullopt;
            return frames[next++];  // shares the pixels
        },
        [&](const StereoFrame&, const FrameResult& result, const FrameTiming& timing) {
            t.frames.push_back(result.times);
            t.latencies_ms.push_back(timing.latency_ms);
        });
    t.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    Pipeline clouds(job.config, nullptr, nullptr);  // stereo only, for the core comparison
    CompareCores(clouds, job.config, frames, kCoreComparisonStride, cores);
    return t;
}

}  // namespace

int BenchTiming(const std::vector<TimingJob>& jobs, int max_frames, const std::string& out_dir,
                bool json) {
    Timed all;
    CoreComparison cores;
    std::string scenarios;
    for (const TimingJob& job : jobs) {
        std::fprintf(stderr, "bench --timing: %s\n", job.name.c_str());
        const Timed t = TimeJob(job, max_frames, cores);
        const double hz = t.wall_s > 0.0 ? t.frames.size() / t.wall_s : 0.0;
        scenarios += std::string(scenarios.empty() ? "\n  " : ",\n  ") + "{\"name\": \"" +
                     job.name + "\", \"num_frames\": " + std::to_string(t.frames.size()) +
                     ", \"throughput_hz\": " + JsonNumber(hz) +
                     ", \"latency_ms\": " + JsonNumber(Median(t.latencies_ms)) +
                     ", \"timing_ms\": " + PaperTimingJson(SummarizePaperTiming(t.frames)) + "}";
        all.frames.insert(all.frames.end(), t.frames.begin(), t.frames.end());
        all.latencies_ms.insert(all.latencies_ms.end(), t.latencies_ms.begin(),
                                t.latencies_ms.end());
        all.wall_s += t.wall_s;
    }
    const PaperTiming timing = SummarizePaperTiming(all.frames);
    const double throughput = all.wall_s > 0.0 ? all.frames.size() / all.wall_s : 0.0;
    const double latency = Median(all.latencies_ms);
    const PipelineConfig& config = jobs.front().config;
    std::optional<double> pcl_ms, dynobs_ms, ratio;
    if (cores.num_frames > 0) {
        pcl_ms = Median(cores.pcl_ms);
        dynobs_ms = Median(cores.dynobs_ms);
        ratio = *pcl_ms / *dynobs_ms;
    }
    const std::string text =
        "{\"num_frames\": " + std::to_string(all.frames.size()) +
        ", \"detector\": " + (config.detect_people ? "true" : "false") +
        ", \"num_threads\": " + std::to_string(config.num_threads) +
        ",\n\"timing_ms\": " + PaperTimingJson(timing) + ",\n\"throughput_hz\": " +
        JsonNumber(throughput) + ", \"latency_ms\": " + JsonNumber(latency) +
        ",\n\"pcl_core_ms\": " + JsonNumber(pcl_ms) + ", \"dynobs_core_ms\": " +
        JsonNumber(dynobs_ms) + ", \"pcl_ratio\": " + JsonNumber(ratio) +
        ", \"pcl_compared_frames\": " + std::to_string(cores.num_frames) +
        ", \"pcl_identical_frames\": " + std::to_string(cores.num_identical) +
        ",\n\"scenarios\": [" + scenarios + "]}\n";
    const std::string path = (std::filesystem::path(out_dir) / "timing.json").string();
    WriteFile(path, text);
    if (json) {
        std::fputs(text.c_str(), stdout);
        return 0;
    }
    std::printf("%zu frames of %zu scenarios, detector %s, %d threads\n", all.frames.size(),
                jobs.size(), config.detect_people ? "on" : "off", config.num_threads);
    std::fputs(PaperTimingTable(timing).c_str(), stdout);
    std::printf("throughput %.1f frames/s, median latency %.1f ms -> %s\n", throughput, latency,
                path.c_str());
    if (ratio)
        std::printf("core (filter, DBSCAN, votes) on %d frames: dynobs %.2f ms, PCL %.2f ms, "
                    "ratio %.1f; identical outputs on %d of %d frames\n",
                    cores.num_frames, *dynobs_ms, *pcl_ms, *ratio, cores.num_identical,
                    cores.num_frames);
    else
        std::printf("PCL baseline not built (libpcl-dev missing): no PCL comparison\n");
    return 0;
}

}  // namespace dynobs::cli
