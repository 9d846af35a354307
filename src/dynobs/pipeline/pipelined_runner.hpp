#pragma once
/// Pipelined execution: while the core (filtering to cost grid) processes frame t, a worker
/// thread reads frame t+1 and computes its point cloud (Section III-A, the slowest stage). Results
/// are identical to calling Pipeline::Process frame by frame; only the timing differs.
#include <functional>
#include <optional>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs {

/// Wall-clock facts of one processed frame.
struct FrameTiming {
    double latency_ms{0.0};  ///< from the frame's images being read to its result [ms]
    double process_ms{0.0};  ///< point-cloud generation + core of this frame [ms]
};

/// The next frame, or nullopt at the end of the sequence (may throw; the error reaches Run).
using FrameSource = std::function<std::optional<StereoFrame>()>;
/// Receives each frame with its result, in frame order, on the calling thread.
using ResultSink =
    std::function<void(const StereoFrame&, const FrameResult&, const FrameTiming&)>;

/// Runs every frame of `next` through `pipeline`, one frame of look-ahead on one worker thread.
/// Returns the number of frames processed. An exception of the source or the pipeline is
/// rethrown after the worker has stopped.
int RunPipelined(Pipeline& pipeline, const FrameSource& next, const ResultSink& sink);

}  // namespace dynobs
