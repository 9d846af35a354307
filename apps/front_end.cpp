#include "front_end.hpp"

#include <csignal>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <opencv2/core/utility.hpp>

namespace dynobs::cli {
namespace {

std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

void StoreStopSignal(int signal) { stop_signal.store(signal); }

}  // namespace

void UseProcessThreads(const PipelineConfig& config) { cv::setNumThreads(config.num_threads); }

void SetUpMallocForFrames() {
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 128 * 1024);
    mallopt(M_TRIM_THRESHOLD, 8 * 1024 * 1024);
    mallopt(M_ARENA_MAX, 1);
#endif
}

const std::atomic<int>& StopOnInterrupt() {
    struct sigaction action {};
    action.sa_handler = StoreStopSignal;
    sigemptyset(&action.sa_mask);
    // SA_RESETHAND: a second signal takes its default action, the end; SA_RESTART: the reads
    // and writes of every thread go on as if no signal had come.
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    for (const int signal : {SIGINT, SIGTERM}) sigaction(signal, &action, nullptr);
    return stop_signal;
}

int ExitCodeOfStop(int signal) { return signal == 0 ? 0 : 128 + signal; }

}  // namespace dynobs::cli
