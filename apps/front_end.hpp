#pragma once
/// What the program, not the library, decides for the whole process.
#include <atomic>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::cli {

/// Applies config.num_threads to OpenCV's process-wide thread pool (the stereo matcher's): a
/// global that the library never touches. Every command that runs the pipeline calls it once,
/// after loading the config.
void UseProcessThreads(const PipelineConfig& config);

/// Installs handlers for SIGINT and SIGTERM that only store the signal's number in the flag
/// returned (0 until then), for RunLimits::stop_signal: the run finishes its frame, writes its
/// summary and the command exits with 128 + the number (130 for SIGINT). A second such signal
/// ends the process at once (the handlers reset themselves).
const std::atomic<int>& StopOnInterrupt();

/// The exit code of a run that `signal` stopped early: 128 + signal; 0 when signal is 0.
int ExitCodeOfStop(int signal);

}  // namespace dynobs::cli
