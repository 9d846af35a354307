#pragma once
/// The CLI's ROS 2 recordings (docs/ros2.md, "Writing ROS 2 recordings and results"): `dynobs
/// sim --mcap` and `dynobs run --out-mcap`. The header is free of MCAP; in a build without it
/// (DYNOBS_HAVE_MCAP unset: liblz4 or libzstd missing) each of them throws InputError saying so.
#include <memory>
#include <string>

#include "args.hpp"
#include "dynobs/io/frame_stream.hpp"
#include "dynobs/report/run_dataset.hpp"
#include "dynobs/sim_io/sim_writer.hpp"

namespace dynobs::cli {

/// The results recordings of `dynobs run`: --out-mcap FILE (ROS 2 messages, ros2::ResultsMcap)
/// and --out-foxglove FILE (Foxglove's schemas, ResultSchemas::kFoxglove), fed by the run's
/// ResultObserver.
class ResultsMcapOutput {
public:
    /// Claims the files of those of the two options that `args` has (--force: replace a file
    /// dynobs wrote); the results are in the world of ResultsWorldFrame (bag_io.hpp), as
    /// --out-bag's. Neither option: nothing is written.
    ResultsMcapOutput(const Args& args, const FrameStream& stream, const PipelineConfig& config);
    ~ResultsMcapOutput();
    /// Empty when neither option is given.
    ResultObserver Observer();
    /// Completes the files; returns a line "results recording PATH: N frames of results (...)"
    /// per file.
    std::string Close();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The recording of `dynobs sim --mcap` (ros2::StereoMcapWriter), fed by WriteSimulation's
/// FrameObserver.
class SimMcapOutput {
public:
    /// Claims `path` (`force`: replace a recording dynobs wrote); `compressed`: PNG
    /// CompressedImage; `people`: the simulated detector's boxes too (when the folder gets
    /// detections.csv).
    SimMcapOutput(const std::string& path, const PinholeCamera& camera, bool compressed,
                  bool people, bool force);
    ~SimMcapOutput();
    FrameObserver Observer();
    /// Completes the recording; returns a line telling its topics.
    std::string Close();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// An observer that calls `first`, then `second` (either may be empty); empty when both are.
template <class Observer>
Observer Chain(Observer first, Observer second) {
    if (!first) return second;
    if (!second) return first;
    return [first, second](const auto&... args) {
        first(args...);
        second(args...);
    };
}

}  // namespace dynobs::cli
