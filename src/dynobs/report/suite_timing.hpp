#pragma once
/// `dynobs bench SUITE_DIR --out DIR --timing`: the pipeline alone, timed per module over every
/// frame of the suite (docs/PERFORMANCE.md), optionally beside another core on the same frames.
#include <functional>
#include <string>
#include <vector>

#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs/pipeline/timing.hpp"

namespace dynobs {

/// One scenario to time: its rendered dataset and the config to run it with.
struct TimingJob {
    std::string name;
    std::string dataset_dir;
    PipelineConfig config;
};

/// The dynobs core against another implementation of it on the same frames.
struct CoreComparison {
    int num_frames{0};     ///< frames compared (those with a frame about delta earlier)
    int num_identical{0};  ///< frames whose clouds, labels and votes were identical
    std::vector<double> dynobs_ms, other_ms;  ///< per frame: filter -> DBSCAN -> vote
};

/// Compares the cores on a job's frames and appends to the comparison
/// (baseline::CompareCores, the core on PCL); empty when no other core was built.
using CoreComparer = std::function<void(
    const PipelineConfig& config, const std::vector<StereoFrame>& frames, CoreComparison& out)>;

struct SuiteTiming {
    size_t num_frames{0};
    PaperTiming timing;  ///< medians over every frame of every job
    double throughput_hz{0.0};
    double latency_ms{0.0};  ///< median, images in to tracks out
    double cpu_ms_per_frame{0.0};  ///< the process's CPU time (every thread) over the frames
    CoreComparison cores;
    std::string json;  ///< what OUT_DIR/timing.json holds
};

/// Times every job (frames decoded into memory first, as a camera driver delivers them; then
/// pipelined as `dynobs run`, nothing written), compares the cores where `compare` is given,
/// and writes OUT_DIR/timing.json.
SuiteTiming TimeSuite(const std::vector<TimingJob>& jobs, int max_frames,
                      const std::string& out_dir, const CoreComparer& compare);

}  // namespace dynobs
