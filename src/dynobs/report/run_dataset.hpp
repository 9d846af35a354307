#pragma once
/// Running the pipeline over a dataset folder, shared by `dynobs run`, `demo` and `bench`.
#include <string>

#include "dynobs/io/dataset.hpp"
#include "dynobs/report/run_recorder.hpp"

namespace dynobs {

/// Frames done of total and the rate on stderr: one line redrawn in place on a terminal, a
/// line every 10 % otherwise (logs of CI runs stay short).
class ProgressBar {
public:
    ProgressBar(const char* label, int total);
    void Update(int done, double hz);

private:
    const char* label_;
    int total_;
    bool tty_;
    int last_decile_{-1};
};

/// Runs the pipeline (pipelined, detector per config) over the first max_frames frames of
/// dataset_dir, writing what `options` asks for; returns the run's summary.
RunSummary RunDataset(const std::string& dataset_dir, const PipelineConfig& config,
                      const RecorderOptions& options, const DatasetOptions& dataset_options,
                      int max_frames);

}  // namespace dynobs
