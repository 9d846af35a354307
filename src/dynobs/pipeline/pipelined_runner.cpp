#include "dynobs/pipeline/pipelined_runner.hpp"

#include <chrono>
#include <future>

#include "dynobs/pipeline/worker_thread.hpp"
#include <utility>

namespace dynobs {

namespace {

using Clock = std::chrono::steady_clock;

double MillisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// A frame read and through Section III-A, waiting for the core.
struct Staged {
    StereoFrame frame;
    CameraCloud cloud;
    Clock::time_point read_at;
};

}  // namespace

int RunPipelined(Pipeline& pipeline, const FrameSource& next, const ResultSink& sink) {
    const auto stage = [&]() -> std::optional<Staged> {
        std::optional<StereoFrame> frame = next();
        if (!frame) return std::nullopt;
        const Clock::time_point read_at = Clock::now();
        CameraCloud cloud = pipeline.GenerateCloud(*frame);
        return Staged{std::move(*frame), std::move(cloud), read_at};
    };
    int count = 0;
    // One stage thread for the run (not one per frame). A sink that throws leaves `ahead`
    // queued: the worker's destructor runs it to the end before `stage` goes.
    WorkerThread worker;
    std::future<std::optional<Staged>> ahead = worker.Run(stage);
    while (true) {
        std::optional<Staged> current = ahead.get();  // rethrows the worker's exception
        if (!current) break;
        ahead = worker.Run(stage);
        const double cloud_ms = current->cloud.times.total_ms();
        const Clock::time_point core_start = Clock::now();
        FrameResult result = pipeline.ProcessCloud(current->frame, std::move(current->cloud));
        const FrameTiming timing{MillisecondsSince(current->read_at),
                                 cloud_ms + MillisecondsSince(core_start)};
        sink(current->frame, result, timing);
        ++count;
    }
    return count;
}

}  // namespace dynobs
