#include "dynobs/report/suite_timing.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "dynobs/io/dataset.hpp"
#include "dynobs/io/detector_factory.hpp"
#include "dynobs/io/number_text.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs/pipeline/pipelined_runner.hpp"
#include "dynobs/report/suite_report.hpp"

namespace dynobs {
namespace {

using Clock = std::chrono::steady_clock;

struct Timed {
    std::vector<ModuleTimes> frames;
    std::vector<double> latencies_ms;
    double wall_s{0.0};
    double cpu_s{0.0};  ///< the process's CPU time over the run, every thread
};

/// Milliseconds of process CPU time per frame, none without frames.
std::optional<double> CpuMsPerFrame(const Timed& t) {
    if (t.frames.empty()) return std::nullopt;
    return 1000.0 * t.cpu_s / static_cast<double>(t.frames.size());
}

Timed TimeJob(const TimingJob& job, int max_frames, const CoreComparer& compare,
              CoreComparison& cores) {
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
    const double cpu_start = ProcessCpuSeconds();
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
    t.cpu_s = ProcessCpuSeconds() - cpu_start;
    if (compare) compare(job.config, frames, cores);
    return t;
}

/// One scenario's entry of timing.json.
std::string ScenarioJson(const std::string& name, const Timed& t) {
    const double hz = t.wall_s > 0.0 ? t.frames.size() / t.wall_s : 0.0;
    return "{\"name\": \"" + name + "\", \"num_frames\": " + std::to_string(t.frames.size()) +
           ", \"throughput_hz\": " + JsonNumber(hz) +
           ", \"latency_ms\": " + JsonNumber(Median(t.latencies_ms)) +
           ", \"cpu_ms_per_frame\": " + JsonNumber(CpuMsPerFrame(t)) +
           ", \"timing_ms\": " + PaperTimingJson(SummarizePaperTiming(t.frames)) + "}";
}

std::string SuiteJson(const SuiteTiming& s, const Timed& all, const PipelineConfig& config,
                      const std::string& scenarios) {
    const CoreComparison& c = s.cores;
    std::optional<double> other_ms, dynobs_ms, ratio;
    if (c.num_frames > 0) {
        other_ms = Median(c.other_ms);
        dynobs_ms = Median(c.dynobs_ms);
        ratio = *other_ms / *dynobs_ms;
    }
    return "{\"num_frames\": " + std::to_string(s.num_frames) +
           ", \"detector\": " + (config.detect_people ? "true" : "false") +
           ", \"num_threads\": " + std::to_string(config.num_threads) +
           ", \"matcher\": \"" + config.stereo.matcher + "\"" +
           ",\n\"timing_ms\": " + PaperTimingJson(s.timing) +
           ",\n\"throughput_hz\": " + JsonNumber(s.throughput_hz) +
           ", \"latency_ms\": " + JsonNumber(s.latency_ms) +
           ", \"cpu_ms_per_frame\": " + JsonNumber(CpuMsPerFrame(all)) +
           ",\n\"pcl_core_ms\": " + JsonNumber(other_ms) +
           ", \"dynobs_core_ms\": " + JsonNumber(dynobs_ms) +
           ", \"pcl_ratio\": " + JsonNumber(ratio) +
           ", \"pcl_compared_frames\": " + std::to_string(c.num_frames) +
           ", \"pcl_identical_frames\": " + std::to_string(c.num_identical) +
           ",\n\"scenarios\": [" + scenarios + "]}\n";
}

}  // namespace

SuiteTiming TimeSuite(const std::vector<TimingJob>& jobs, int max_frames,
                      const std::string& out_dir, const CoreComparer& compare) {
    Timed all;
    SuiteTiming s;
    std::string scenarios;
    for (const TimingJob& job : jobs) {
        std::fprintf(stderr, "bench --timing: %s\n", job.name.c_str());
        const Timed t = TimeJob(job, max_frames, compare, s.cores);
        scenarios += (scenarios.empty() ? "\n  " : ",\n  ") + ScenarioJson(job.name, t);
        all.frames.insert(all.frames.end(), t.frames.begin(), t.frames.end());
        all.latencies_ms.insert(all.latencies_ms.end(), t.latencies_ms.begin(),
                                t.latencies_ms.end());
        all.wall_s += t.wall_s;
        all.cpu_s += t.cpu_s;
    }
    s.num_frames = all.frames.size();
    s.timing = SummarizePaperTiming(all.frames);
    s.throughput_hz = all.wall_s > 0.0 ? all.frames.size() / all.wall_s : 0.0;
    s.latency_ms = Median(all.latencies_ms);
    s.cpu_ms_per_frame = CpuMsPerFrame(all).value_or(0.0);
    s.json = SuiteJson(s, all, jobs.front().config, scenarios);
    WriteFile((std::filesystem::path(out_dir) / "timing.json").string(), s.json);
    return s;
}

}  // namespace dynobs
