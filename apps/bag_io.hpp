#pragma once
/// The CLI's bags (docs/ros.md, "Bags"): `dynobs run X.bag`, `dynobs run --out-bag` and
/// `dynobs sim --bag`. The header is free of ROS; in a build without ROS (DYNOBS_HAVE_ROS
/// unset) each of them throws InputError saying so.
#include <memory>
#include <string>
#include <vector>

#include "args.hpp"
#include "dynobs/io/frame_stream.hpp"
#include "dynobs/io/stereo_recording.hpp"
#include "dynobs/report/run_dataset.hpp"
#include "dynobs/sim_io/sim_writer.hpp"

namespace dynobs::cli {

/// True when `path` names a ROS 1 bag: it ends in ".bag" or is a file that starts with
/// "#ROSBAG V2.0".
bool IsBagPath(const std::string& path);

/// The options of `dynobs run` that only a bag input takes (a folder refuses them); a ROS 2
/// recording takes them too (mcap_input.hpp).
const std::vector<std::string>& BagInputOptions();
/// The RecordingOptions of BagInputOptions and --skip-missing-poses in `args` (defaults where
/// absent); UsageError for a --max-stereo-dt that does not Validate.
RecordingOptions RecordingOptionsFrom(const Args& args);

/// The bag at `path` with the bag options of `args` (BagStream).
std::unique_ptr<FrameStream> OpenBagStream(const std::string& path, const Args& args);
/// What a bag's pass left out (BagStream::PassSummary); empty for another stream.
std::string PassSummary(const FrameStream& stream);

/// The world frame of a run's results (--out-bag, --out-mcap): the recording's (a bag's
/// --world-frame, "world" for a folder) where the poses come from it, else the stereo
/// odometry's ("dynobs_odom", as the node names it).
std::string ResultsWorldFrame(const FrameStream& stream, const PipelineConfig& config);
/// InputError when `path` is the recording that the run plays (`option`: the output's flag).
void RefuseTheRecording(const std::string& path, const FrameStream& stream,
                        const std::string& option);

/// The results bag of `dynobs run --out-bag` (ResultsBag), fed by the run's ResultObserver.
class ResultsBagOutput {
public:
    /// Claims `path` (`force`: replace a bag dynobs wrote). The results are in the world of
    /// the poses `config` takes: the recording's (a bag's world frame, "world" for a folder)
    /// or the stereo odometry's ("dynobs_odom", as the node names it).
    ResultsBagOutput(const std::string& path, const FrameStream& stream,
                     const PipelineConfig& config, bool force);
    ~ResultsBagOutput();
    ResultObserver Observer();
    /// Completes the bag; returns "PATH: N frames of results".
    std::string Close();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The bag of `dynobs sim --bag` (StereoBagWriter), fed by WriteSimulation's FrameObserver.
class SimBagOutput {
public:
    /// Claims `path` (`force`: replace a bag dynobs wrote); `compressed`: PNG CompressedImage;
    /// `people`: the simulated detector's boxes too (when the folder gets detections.csv).
    SimBagOutput(const std::string& path, const PinholeCamera& camera, bool compressed, bool people,
                 bool force);
    ~SimBagOutput();
    FrameObserver Observer();
    /// Completes the bag; returns a line telling its topics.
    std::string Close();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::cli
