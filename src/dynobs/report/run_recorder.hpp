#pragma once
/// Everything `dynobs run` writes for a sequence: tracks.csv, cost-grid layers, classified clouds,
/// pictures (image overlay and bird's-eye view), an optional MP4, memory.csv (the process's
/// memory every so many frames) and summary.json at the end.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dynobs/io/output_folder.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs/pipeline/pipelined_runner.hpp"
#include "dynobs/viz/birds_eye.hpp"

namespace dynobs {

struct RecorderOptions {
    int grid_every{10};      ///< write the cost-grid layers every N frames (and the last frame)
    int pictures_every{10};  ///< write the overlay and bird's-eye PNGs every N frames
    int ply_every{0};        ///< write a classified PLY every N frames (0 = never)
    /// Append the process's resident and peak memory to memory.csv every N frames (0 = never).
    int memory_every{100};
    bool video{false};       ///< also write video.mp4: overlay and bird's-eye side by side
    double video_fps{20.0};  ///< frame rate of the video [Hz]
    BirdsEyeConfig birds_eye;  ///< the bird's-eye pictures (RunDataset fits it to l_d)
};

/// What a run found, for the summary printed at the end.
/// Where a run's poses came from and how the stereo odometry did (issue 13).
struct OdometrySummary {
    bool estimated{false};       ///< the stereo odometry's poses (false: external)
    int frames{0};               ///< frames with a pose of the odometry
    int initialising_frames{0};  ///< frames before the ground fit succeeded (not used)
    int flagged_frames{0};       ///< too few inliers: a constant-velocity prediction
    int resets{0};               ///< new keyframes at a predicted pose
    int keyframes{0};
    double median_inliers{0.0};  ///< over the frames that were not flagged
    GroundFit ground;            ///< the world frame's fit to the ground
};

struct RunSummary {
    int num_frames{0};
    double throughput_hz{0.0};  ///< frames / wall time of the whole run (reading and writing included)
    double mean_process_hz{0.0};  ///< frames / summed processing time (cloud + core)
    double median_latency_ms{0.0};  ///< images read -> tracks out
    /// Distinct track ids by the class they had most often.
    std::map<ObjectClass, int> tracks_by_class;
    /// Frames with each finding of the input checks (FrameResult::input), skipped ones included.
    InputFaultCounts input_faults;
    OdometrySummary odometry;
    bool grid_rolling{false};  ///< the cost grid's window followed the robot (CostGrid::rolling)
    std::vector<TimingRow> timing;
    /// Per frame, for medians over several runs: every frame of a run of up to 8192 frames, a
    /// uniform sample of 8192 of a longer one (FrameSample).
    std::vector<ModuleTimes> frame_times;
    std::vector<double> latencies_ms;  ///< the same frames'
    double peak_rss_mb{0.0};  ///< the process's peak resident memory at the end (0: unknown) [MiB]
    std::string out_dir;
    int stop_signal{0};  ///< the signal that ended the run before its last frame, 0 if none
};

class RunRecorder {
public:
    /// Writes into `out` (held by the caller for the recorder's life) and creates its
    /// sub-folders; throws InputError when it cannot. Every file is written whole or not at all
    /// (WriteFile), tracks.csv a frame at a time, video.mp4 under a hidden name until finished.
    RunRecorder(const OutputFolder& out, const RecorderOptions& options);
    ~RunRecorder();
    /// Records frame `index` with its wall-clock timing; the pose of a frame the pipeline used
    /// goes to poses_estimated.txt (TUM), whatever its source.
    void Add(int index, const StereoFrame& frame, const FrameResult& result, const CostGrid& grid,
             const FrameTiming& timing);
    /// Writes the last grid and summary.json (`stop_signal`: see RunSummary; `ground`: the
    /// pipeline's ground fit when it estimated the poses); returns the summary.
    RunSummary Finish(const CostGrid& grid, int stop_signal = 0, const GroundFit& ground = {});

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The human-readable summary: tracks by class, mean rate and the Table I timing layout.
std::string FormatSummary(const RunSummary& summary);

}  // namespace dynobs
