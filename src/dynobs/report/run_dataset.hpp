#pragma once
/// Running the pipeline over a recorded sequence (a dataset folder, a bag), shared by
/// `dynobs run`, `demo` and `bench`.
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "dynobs/io/frame_stream.hpp"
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

/// How much of the dataset a run plays.
struct RunLimits {
    int max_frames{1 << 30};  ///< the first max_frames frames only (of all loops)
    /// Set (to a signal number) by the program's signal handler: no frame is read after it
    /// turns non-zero; the frames already read are finished and the summary is written.
    const std::atomic<int>* stop_signal{nullptr};
    /// Plays the recording this many times, each pass later than the one before by its
    /// duration plus one frame period (same images and poses): a long run from a short
    /// recording, for the memory check of docs/RELIABILITY.md.
    int loops{1};
};

/// Called with each frame's result and the cost grid after it, in frame order on the calling
/// thread, beside what the recorder writes (e.g. the results bag of `dynobs run --out-bag`).
using ResultObserver =
    std::function<void(const StereoFrame&, const FrameResult&, const CostGrid&)>;

/// Runs the pipeline (pipelined, detector per config) over `stream` within `limits`, writing
/// into `out` what `options` asks for and telling `observer` (if set) each result; returns the
/// run's summary.
/// `disparity`: the pipeline's disparity source (null: SGBM + WLS of config.stereo).
RunSummary RunStream(FrameStream& stream, const PipelineConfig& config, const OutputFolder& out,
                     const RecorderOptions& options, const RunLimits& limits,
                     const ResultObserver& observer = {},
                     std::unique_ptr<DisparitySource> disparity = nullptr);

/// RunStream over the dataset folder dataset_dir.
RunSummary RunDataset(const std::string& dataset_dir, const PipelineConfig& config,
                      const OutputFolder& out, const RecorderOptions& options,
                      const DatasetOptions& dataset_options, const RunLimits& limits,
                      std::unique_ptr<DisparitySource> disparity = nullptr);

}  // namespace dynobs
