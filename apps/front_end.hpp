#pragma once
/// What the program, not the library, decides for the whole process.
#include <atomic>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::cli {

/// Applies config.num_threads to OpenCV's process-wide thread pool (the stereo matcher's): a
/// global that the library never touches. Every command that runs the pipeline calls it once,
/// after loading the config.
void UseProcessThreads(const PipelineConfig& config);

/// Sets glibc's allocator up for a process that allocates and frees frame-sized blocks every
/// frame (no-op elsewhere). A process-wide setting: the program calls it once at start, the
/// library never does.
/// - The mmap threshold fixed at 128 kB: glibc raises it whenever a large block is freed (up to
///   32 MiB); blocks below it then come from the heap, where a freed one can stay resident, and
///   a long run's memory steps up (docs/RELIABILITY.md, "Long runs": +7.2 % over 20,000 frames
///   before, the per-frame clouds being such blocks). With it fixed, every block of 128 kB or
///   more is a mapping of its own, returned to the system when freed.
/// - The trim threshold at 8 MiB and one arena for all threads: with the fixed threshold glibc
///   also stops adapting its trim threshold (128 kB), so it gave the top of the heap back to the
///   system after every frame, and the stereo worker's arena was unmapped whenever it emptied;
///   the next frame faulted all of it in again (docs/RELIABILITY.md, "Allocator": 30 % of a
///   run's time in page faults and zeroing). At most 8 MiB of freed heap stays resident.
void SetUpMallocForFrames();

/// Installs handlers for SIGINT and SIGTERM that only store the signal's number in the flag
/// returned (0 until then), for RunLimits::stop_signal: the run finishes its frame, writes its
/// summary and the command exits with 128 + the number (130 for SIGINT). A second such signal
/// ends the process at once (the handlers reset themselves).
const std::atomic<int>& StopOnInterrupt();

/// The exit code of a run that `signal` stopped early: 128 + signal; 0 when signal is 0.
int ExitCodeOfStop(int signal);

}  // namespace dynobs::cli
