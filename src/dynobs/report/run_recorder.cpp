#include "dynobs/report/run_recorder.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/poses.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs/report/frame_sample.hpp"
#include "dynobs/report/process_memory.hpp"
#include "dynobs/report/run_clouds.hpp"
#include "dynobs/viz/birds_eye.hpp"
#include "dynobs/viz/visualization.hpp"

namespace dynobs {

namespace fs = std::filesystem;

namespace {

std::string Numbered(const std::string& dir, const char* stem, int index, const char* ext) {
    char name[64];
    std::snprintf(name, sizeof name, "%s_%06d%s", stem, index, ext);
    return (fs::path(dir) / name).string();
}

void MakeDir(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir.string() + ": cannot create the output folder: " + ec.message());
}

/// The four layers of the grid at time_s under their file stems.
void WriteGridLayers(const std::string& dir, int index, double time_s, const CostGrid& grid) {
    WriteGridMap(Numbered(dir, "static", index, ""), grid.static_layer());
    WriteGridMap(Numbered(dir, "dynamic", index, ""), grid.dynamic_layer());
    WriteGridMap(Numbered(dir, "uncertain", index, ""), grid.uncertain_layer(time_s));
    const GridLayer aggregate = grid.Aggregate(time_s);
    WriteGridMap(Numbered(dir, "aggregate", index, ""), aggregate);
    WriteGridRaw(Numbered(dir, "aggregate", index, ".raw"), aggregate);
}

/// The counts of the input checks as (summary.json key, count).
std::vector<std::pair<const char*, int>> InputFaultFields(const InputFaultCounts& c) {
    return {{"skipped_frames", c.skipped_frames}, {"time_not_increasing", c.time_not_increasing},
            {"frozen_images", c.frozen_images},   {"desyncs", c.desyncs},
            {"blank_images", c.blank_images},     {"time_gaps", c.time_gaps},
            {"pose_jumps", c.pose_jumps}};
}

/// summary.json: the frame count, whether a signal stopped the run, rates, memory, classes, the
/// input checks' counts, the odometry, whether the cost grid rolled, and timing.
std::string SummaryJson(const RunSummary& summary) {
    std::ostringstream out;
    out << "{\n  \"num_frames\": " << summary.num_frames
        << ",\n  \"interrupted\": " << (summary.stop_signal != 0 ? "true" : "false")
        << ",\n  \"throughput_hz\": " << summary.throughput_hz
        << ",\n  \"mean_process_hz\": " << summary.mean_process_hz
        << ",\n  \"median_latency_ms\": " << summary.median_latency_ms
        << ",\n  \"peak_rss_mb\": " << summary.peak_rss_mb
        << ",\n  \"tracks_by_class\": {";
    const char* sep = "";
    for (const auto& [c, n] : summary.tracks_by_class) {
        out << sep << "\"" << ToString(c) << "\": " << n;
        sep = ", ";
    }
    out << "},\n  \"input_faults\": {";
    sep = "";
    for (const auto& [key, n] : InputFaultFields(summary.input_faults)) {
        out << sep << "\"" << key << "\": " << n;
        sep = ", ";
    }
    const OdometrySummary& o = summary.odometry;
    const GroundFit& g = o.ground;
    out << "},\n  \"odometry\": {\"source\": \"" << (o.estimated ? "stereo" : "external")
        << "\", \"frames\": " << o.frames << ", \"initialising_frames\": " << o.initialising_frames
        << ", \"flagged_frames\": " << o.flagged_frames << ", \"resets\": " << o.resets
        << ", \"keyframes\": " << o.keyframes << ", \"median_inliers\": " << o.median_inliers
        << ", \"ground_fit\": {\"ok\": " << (g.ok ? "true" : "false")
        << ", \"camera_height_m\": " << g.camera_height_m << ", \"pitch_deg\": " << g.pitch_deg
        << ", \"roll_deg\": " << g.roll_deg << ", \"inliers\": " << g.inliers << "}";
    out << "},\n  \"cost_grid\": {\"rolling\": " << (summary.grid_rolling ? "true" : "false");
    out << "},\n  \"timing_median_ms\": {";
    sep = "";
    for (const TimingRow& r : summary.timing) {
        out << sep << "\"" << r.module << "\": " << r.median_ms;
        sep = ", ";
    }
    out << "}\n}\n";
    return out.str();
}

/// A row of memory.csv: the frame, its time and the process's memory now (nothing where the
/// system has no /proc/self/status).
void AppendMemory(AppendOnlyFile& file, int index, double time_s) {
    const std::optional<ProcessMemory> m = ReadProcessMemory();
    if (!m) return;
    char row[96];
    std::snprintf(row, sizeof row, "%d,%.4f,%lld,%lld\n", index, time_s, m->rss_kb, m->peak_rss_kb);
    file.Append(row);
}

/// `left` and `right` next to each other, `right` scaled to the height of `left`; BGR.
cv::Mat SideBySide(const cv::Mat& left, const cv::Mat& right) {
    cv::Mat scaled;
    const double s = static_cast<double>(left.rows) / right.rows;
    cv::resize(right, scaled, cv::Size(static_cast<int>(right.cols * s + 0.5), left.rows));
    cv::Mat both;
    cv::hconcat(left, scaled, both);
    return both;
}

}  // namespace

struct RunRecorder::Impl {
    std::string out_dir;
    RecorderOptions options;
    TracksCsvWriter tracks;
    AppendOnlyFile memory;
    AppendOnlyFile poses;
    std::optional<AppendOnlyFile> odometry_csv;  ///< created at the first estimated pose
    OdometrySummary odometry;
    std::map<int, int> inlier_counts;  ///< frames by inlier count, for the median
    BirdsEyeTrails trails;
    std::optional<VideoSink> video;
    /// The frames the timing medians come from: all of a run of up to kTimedFrames, a uniform
    /// sample of that many of a longer one (memory stays flat on long runs).
    static constexpr size_t kTimedFrames = 8192;
    struct FrameTimes {
        ModuleTimes modules;
        double latency_ms{0.0};
    };
    FrameSample<FrameTimes> timed{kTimedFrames};
    double process_ms_sum{0.0};
    std::chrono::steady_clock::time_point first_add;
    /// Frames per class for every track id.
    std::map<int, std::map<ObjectClass, int>> class_counts;
    InputFaultCounts input_faults;
    int last_index{-1};
    double last_time_s{0.0};

    Impl(const std::string& dir, const RecorderOptions& o)
        : out_dir(dir),
          options(o),
          tracks(dir),
          memory(Dir("memory.csv"), "frame,time,rss_kb,peak_rss_kb\n"),
          poses(Dir("poses_estimated.txt"), kPosesHeader) {}
    void AddOdometry(int index, const FrameResult& r) {
        const OdometryStatus& o = r.odometry;
        if (!r.input.skip() && !o.initialising) poses.Append(PoseLine({r.time_s, r.T_world_camera}));
        if (!o.estimated) return;
        if (!odometry_csv)
            odometry_csv.emplace(Dir("odometry.csv"),
                                 "frame,time,initialising,flagged,reset,keyframe,features,with_depth,"
                                 "correspondences,excluded,kept_uncertain,inliers,"
                                 "reprojection_rms_px\n");
        char row[192];
        std::snprintf(row, sizeof row, "%d,%.4f,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%.3f\n", index,
                      r.time_s, o.initialising, o.flagged, o.reset, o.keyframe, o.features,
                      o.with_depth, o.correspondences, o.excluded, o.kept_uncertain, o.inliers,
                      o.reprojection_rms_px);
        odometry_csv->Append(row);
        odometry.estimated = true;
        odometry.initialising_frames += o.initialising;
        if (o.initialising) return;
        ++odometry.frames;
        odometry.flagged_frames += o.flagged;
        odometry.resets += o.reset;
        odometry.keyframes += o.keyframe;
        if (!o.flagged) ++inlier_counts[o.inliers];
    }
    std::string Dir(const char* sub) const { return (fs::path(out_dir) / sub).string(); }
    /// The video's name until it is finished (VideoSink wants a name ending in .mp4).
    std::string PartialVideo() const { return Dir(".video.partial.mp4"); }
    /// Renames the finished video from its hidden name to video.mp4.
    void FinishVideo() {
        if (!video) return;
        video.reset();
        if (std::rename(PartialVideo().c_str(), Dir("video.mp4").c_str()) != 0)
            throw InputError(Dir("video.mp4") + ": cannot be written: " + std::strerror(errno));
    }
};

RunRecorder::RunRecorder(const OutputFolder& out, const RecorderOptions& options) {
    for (const char* sub : {"grid", "images", "clouds"}) MakeDir(fs::path(out.path()) / sub);
    impl_ = std::make_unique<Impl>(out.path(), options);
}

RunRecorder::~RunRecorder() = default;

void RunRecorder::Add(int index, const StereoFrame& frame, const FrameResult& result,
                      const CostGrid& grid, const FrameTiming& timing) {
    Impl& s = *impl_;
    if (s.timed.seen() == 0) s.first_add = std::chrono::steady_clock::now();
    s.tracks.Write(index, result);
    s.timed.Add({result.times, timing.latency_ms});
    s.process_ms_sum += timing.process_ms;
    s.last_index = index;
    s.last_time_s = result.time_s;
    s.input_faults.Add(result.input);
    s.AddOdometry(index, result);
    for (const TrackedObject& o : result.objects) ++s.class_counts[o.track_id][o.object_class];
    s.trails.Add(result);

    const auto every = [&](int n) { return n > 0 && index % n == 0; };
    if (every(s.options.memory_every)) AppendMemory(s.memory, index, result.time_s);
    if (every(s.options.grid_every)) WriteGridLayers(s.Dir("grid"), index, result.time_s, grid);
    if (every(s.options.ply_every))
        WriteClassifiedPly(Numbered(s.Dir("clouds"), "cloud", index, ".ply"), result);
    const bool pictures = every(s.options.pictures_every);
    if (!pictures && !s.options.video) return;
    const cv::Mat overlay = DrawImageOverlay(frame.left, result, frame.camera, result.T_world_camera,
                                             result.people);
    const cv::Mat birds_eye = DrawBirdsEye(result, grid.Aggregate(result.time_s),
                                           result.T_world_camera, s.trails, frame.camera,
                                           s.options.birds_eye);
    if (pictures) {
        WritePng(Numbered(s.Dir("images"), "overlay", index, ".png"), overlay);
        WritePng(Numbered(s.Dir("images"), "birds_eye", index, ".png"), birds_eye);
    }
    if (s.options.video) {
        const cv::Mat both = SideBySide(overlay, birds_eye);
        // Hidden until Finish: a killed run leaves no truncated video.mp4.
        if (!s.video) s.video.emplace(s.PartialVideo(), s.options.video_fps, both.size());
        s.video->Write(both);
    }
}

RunSummary RunRecorder::Finish(const CostGrid& grid, int stop_signal, const GroundFit& ground) {
    Impl& s = *impl_;
    if (s.last_index >= 0) WriteGridLayers(s.Dir("grid"), s.last_index, s.last_time_s, grid);
    s.FinishVideo();
    RunSummary summary;
    summary.stop_signal = stop_signal;
    summary.num_frames = static_cast<int>(s.timed.seen());
    for (const Impl::FrameTimes& f : s.timed.values()) {
        summary.frame_times.push_back(f.modules);
        summary.latencies_ms.push_back(f.latency_ms);
    }
    summary.mean_process_hz =
        s.process_ms_sum > 0.0 ? 1000.0 * summary.num_frames / s.process_ms_sum : 0.0;
    // The first frame's add marks the start: num_frames - 1 intervals until now.
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - s.first_add).count();
    summary.throughput_hz = summary.num_frames > 1 && wall_s > 0.0 ? (summary.num_frames - 1) / wall_s : 0.0;
    summary.median_latency_ms = Median(summary.latencies_ms);
    summary.timing = SummarizeTimes(summary.frame_times);
    summary.out_dir = s.out_dir;
    if (const auto memory = ReadProcessMemory()) summary.peak_rss_mb = memory->peak_rss_kb / 1024.0;
    summary.input_faults = s.input_faults;
    summary.odometry = s.odometry;
    summary.odometry.ground = ground;
    summary.grid_rolling = grid.rolling();
    int counted = 0, total = 0;
    for (const auto& [inliers, n] : s.inlier_counts) total += n;
    for (const auto& [inliers, n] : s.inlier_counts) {
        counted += n;
        if (2 * counted >= total) {
            summary.odometry.median_inliers = inliers;
            break;
        }
    }
    for (const auto& [id, counts] : s.class_counts) {
        auto best = counts.begin();
        for (auto it = counts.begin(); it != counts.end(); ++it)
            if (it->second > best->second) best = it;
        ++summary.tracks_by_class[best->first];
    }
    WriteFile(s.Dir("summary.json"), SummaryJson(summary));
    return summary;
}

std::string FormatSummary(const RunSummary& s) {
    std::string out = "frames: " + std::to_string(s.num_frames);
    char rate[160];
    std::snprintf(rate, sizeof rate,
                  ", %.1f Hz throughput (pipelined, writing included), %.1f Hz of processing time, "
                  "median latency %.1f ms\n",
                  s.throughput_hz, s.mean_process_hz, s.median_latency_ms);
    out += rate;
    out += "tracks by class (most frequent class of each track id):";
    for (const ObjectClass c : {ObjectClass::kStatic, ObjectClass::kDynamic, ObjectClass::kPerson,
                                ObjectClass::kUncertain}) {
        const auto it = s.tracks_by_class.find(c);
        out += std::string(" ") + ToString(c) + " " +
               std::to_string(it == s.tracks_by_class.end() ? 0 : it->second);
    }
    if (s.peak_rss_mb > 0.0) {
        char memory[64];
        std::snprintf(memory, sizeof memory, "\npeak memory: %.0f MiB", s.peak_rss_mb);
        out += memory;
    }
    out += "\ninput checks (frames):";
    for (const auto& [key, n] : InputFaultFields(s.input_faults))
        out += std::string(" ") + key + " " + std::to_string(n);
    if (s.odometry.estimated) {
        char odometry[256];
        std::snprintf(odometry, sizeof odometry,
                      "\nstereo odometry: %d frames, %d flagged, %d resets, %d keyframes, median "
                      "%.0f inliers; ground fit: camera %.3f m above it, pitch %.2f deg, roll %.2f deg",
                      s.odometry.frames, s.odometry.flagged_frames, s.odometry.resets,
                      s.odometry.keyframes, s.odometry.median_inliers,
                      s.odometry.ground.camera_height_m, s.odometry.ground.pitch_deg,
                      s.odometry.ground.roll_deg);
        out += odometry;
    }
    out += "\nper-module median times (paper Table I layout):\n" + FormatTimingTable(s.timing);
    return out + "results in " + s.out_dir + "/\n";
}

}  // namespace dynobs
