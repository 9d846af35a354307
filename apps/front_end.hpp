#pragma once
/// What the program, not the library, decides for the whole process.
#include <atomic>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::cli {

/// Applies config.num_threads to OpenCV's process-wide thread pool (the stereo matcher's): a
/// global that the library never touches. Every command that runs the pipeline calls it once,
/// after loading the config.
void UseProcessThreads(const PipelineConfig& config);

/// Fixes glibc's mmap threshold at 128 kB (no-op elsewhere). glibc raises it whenever a large
/// block is freed (up to 32 MiB); blocks below it then come from the heap, where a freed one can
/// stay resident, and a long run's memory steps up (docs/RELIABILITY.md, "Long runs": +7.2 %
/// over 20,000 frames before, the per-frame clouds being such blocks). With it fixed, every
/// block of 128 kB or more is a mapping of its own, returned to the system when freed. A
/// process-wide setting: the program calls it once at start, the library never does.
void KeepLargeBlocksOutOfTheHeap();

/// Installs handlers for SIGINT and SIGTERM that only store the signal's number in the flag
/// returned (0 until then), for RunLimits::stop_signal: the run finishes its frame, writes its
/// summary and the command exits with 128 + the number (130 for SIGINT). A second such signal
/// ends the process at once (the handlers reset themselves).
const std::atomic<int>& StopOnInterrupt();

/// The exit code of a run that `signal` stopped early: 128 + signal; 0 when signal is 0.
int ExitCodeOfStop(int signal);

}  // namespace dynobs::cli
