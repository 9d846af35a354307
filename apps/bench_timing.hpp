#pragma once
/// `dynobs bench SUITE_DIR --out DIR --timing`: the pipeline alone, timed per module over every
/// frame of the suite (docs/PERFORMANCE.md).
#include <string>
#include <vector>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::cli {

/// One scenario to time: its rendered dataset and the config to run it with.
struct TimingJob {
    std::string name;
    std::string dataset_dir;
    PipelineConfig config;
};

/// Times every job (frames decoded into memory first, as a camera driver delivers them; then
/// pipelined as `dynobs run`, nothing written), prints the Table I layout (or JSON with
/// `json`) and writes OUT_DIR/timing.json. Returns the exit code.
int BenchTiming(const std::vector<TimingJob>& jobs, int max_frames, const std::string& out_dir,
                bool json);

}  // namespace dynobs::cli
