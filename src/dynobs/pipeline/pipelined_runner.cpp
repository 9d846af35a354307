#include "dynobs/pipeline/pipelined_runner.hpp"

#include <chrono>
#include <future>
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
    std::future<std::optional<Staged>> ahead = std::async(std::launch::async, stage);
    while (true) {
        std::optional<Staged> current = ahead.get();  // rethrows the worker's exception
        if (!current) break;
        ahead = std::async(std::launch::async, stage);
        const double cloud_ms = current->cloud.times.total_ms();
        const Clock::time_point core_start = Clock::now();
        FrameResult result = pipeline.ProcessCloud(current->frame, std::move(current->cloud));
        const FrameTiming timing{MillisecondsSince(current->read_at),
                                 cloud_ms + MillisecondsSince(core_start)};
        // A sink that throws leaves `ahead` running; its destructor waits for it.
        sink(current->frame, result, timing);
        ++count;
    }
    return count;
}

}  // namespace dynobs
