#include "eval_run_commands.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "args.hpp"
#include "dynobs/io/config_yaml.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/eval_io.hpp"
#include "dynobs/io/eval_report.hpp"
#include "dynobs/io/poses.hpp"

namespace dynobs::cli {
namespace {

namespace fs = std::filesystem;


/// The true camera pose of every ground-truth frame: poses_gt.txt at the frame time, else its
/// line `frame` (one pose per frame, as the simulator writes it).
std::map<int, Eigen::Isometry3d> TruePoses(const std::vector<GtAgentRow>& rows,
                                           const PoseTrack& track) {
    std::map<int, Eigen::Isometry3d> poses;
    for (const GtAgentRow& r : rows) {
        if (poses.count(r.frame)) continue;
        if (const auto T = PoseAt(track, r.time_s, 1e-3)) {
            poses[r.frame] = *T;
        } else if (r.frame >= 0 && static_cast<size_t>(r.frame) < track.poses.size()) {
            poses[r.frame] = track.poses[static_cast<size_t>(r.frame)].pose;
        }
    }
    return poses;
}

/// Static precision and accuracy/completeness against gt/static_map.ply, with the histograms
/// written to RUN_DIR/eval/.
void EvaluateClouds(const fs::path& dataset, const fs::path& run, RunEvaluation& e) {
    const fs::path map_path = dataset / "gt" / "static_map.ply";
    if (!fs::is_regular_file(map_path)) {
        e.cloud_note = "skipped: no " + map_path.string();
        return;
    }
    const RunClouds clouds = LoadRunClouds(run.string());
    e.num_cloud_files = clouds.num_files;
    e.num_static_points = static_cast<int>(clouds.static_points.size());
    if (clouds.num_files == 0) {
        e.cloud_note = "skipped: no " + (run / "clouds" / "cloud_*.ply").string() +
                       " (run `dynobs run` with --ply-every N)";
        return;
    }
    const Cloud map = ReadPly(map_path.string()).points;
    CloudMetricsConfig config;
    config.inlier_distance_m = e.inlier_distance_m;
    e.static_precision = StaticPrecision(clouds.static_points, map, config);
    e.camera_vs_map = CompareClouds(clouds.all, map, config);
    const fs::path out = run / "eval";
    fs::create_directories(out);
    const std::pair<const char*, const DistanceSummary*> plots[] = {
        {"static_precision", &*e.static_precision},
        {"accuracy", &e.camera_vs_map->accuracy},
        {"completeness", &e.camera_vs_map->completeness}};
    for (const auto& [name, summary] : plots) {
        WriteHistogramCsv((out / (std::string(name) + "_histogram.csv")).string(),
                          summary->histogram);
        const std::string png = (out / (std::string(name) + "_histogram.png")).string();
        if (!cv::imwrite(png, PlotHistogram(summary->histogram, name, e.inlier_distance_m)))
            throw InputError("cannot write '" + png + "'");
    }
}

}  // namespace

int EvalRunCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, {"max-depth", "min-visible"}, {"json"});
    if (args.positional.size() != 2) throw UsageError("expects DATASET RUN_DIR");
    const fs::path dataset = args.positional[0], run = args.positional[1];
    RunEvaluation e;
    e.selection_config.max_depth_m = args.GetDouble("max-depth", e.selection_config.max_depth_m);
    e.selection_config.min_visible_fraction =
        args.GetDouble("min-visible", e.selection_config.min_visible_fraction);
    if (const std::string error = Validate(e.selection_config); !error.empty())
        throw UsageError(error);
    const std::vector<GtAgentRow> agents = LoadGtAgents((dataset / "gt" / "objects.csv").string());
    const PoseTrack poses = LoadPoses((dataset / "gt" / "poses_gt.txt").string());
    const std::vector<TrackRow> tracks = LoadTrackRows((run / "tracks.csv").string());
    e.selection = SelectGroundTruth(agents, TruePoses(agents, poses), e.selection_config);
    const std::vector<MotPoint> hyp = MovingTracks(tracks);
    const ClearMotConfig mot;  // 0.4 m, the paper's matching distance
    e.mot = EvaluateGroundPlane(e.selection.points, hyp, mot);
    e.velocity = VelocityRmse(MatchPerFrame(e.selection.points, hyp, mot), agents, tracks);
    EvaluateClouds(dataset, run, e);
    std::fputs((args.Has("json") ? RunEvaluationJson(e) : RunEvaluationTable(e)).c_str(), stdout);
    return 0;
}

int EvalDisparityCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, {"calib", "config"}, {"json"});
    const auto& p = args.positional;
    if (p.size() != 1 && p.size() != 3) throw UsageError("expects LEFT RIGHT GT.pfm, or DIR");
    const fs::path dir = p.size() == 1 ? fs::path(p[0]) : fs::path();
    const std::string left_path = p.size() == 1 ? (dir / "im0.png").string() : p[0];
    const std::string right_path = p.size() == 1 ? (dir / "im1.png").string() : p[1];
    const std::string gt_path = p.size() == 1 ? (dir / "disp0.pfm").string() : p[2];
    std::string calib_path = args.Get("calib", "");
    if (calib_path.empty() && p.size() == 1 && fs::is_regular_file(dir / "calib.txt"))
        calib_path = (dir / "calib.txt").string();
    const StereoConfig config = args.options.count("config")
                                    ? LoadConfig(args.options.at("config")).stereo
                                    : StereoConfig{};
    if (const std::string error = Validate(config); !error.empty()) throw UsageError(error);
    const cv::Mat left = cv::imread(left_path, cv::IMREAD_COLOR);
    const cv::Mat right = cv::imread(right_path, cv::IMREAD_COLOR);
    for (const auto& [image, path] : {std::pair{&left, left_path}, {&right, right_path}})
        if (image->empty()) throw InputError(path + ": cannot read the image");
    if (left.size() != right.size())
        throw InputError(right_path + ": not the size of " + left_path);
    const DisparityImage gt = LoadPfmDisparity(gt_path);
    if (gt.width != left.cols || gt.height != left.rows)
        throw InputError(gt_path + ": not the size of " + left_path);
    if (!calib_path.empty()) {
        const MiddleburyCalib calib = LoadMiddleburyCalib(calib_path);
        if ((calib.width && calib.width != left.cols) ||
            (calib.height && calib.height != left.rows))
            throw InputError(calib_path + ": width/height do not match " + left_path);
    }
    SgbmDisparity sgbm(config);
    // Compared at the ground truth's (full) resolution: ours upsampled, thresholds in full px.
    const DisparityMetrics m = EvaluateDisparity(
        UpsampleDisparity(sgbm.Compute(left, right), config.downsample_factor, gt.width, gt.height),
        gt);
    if (args.Has("json")) {
        std::fputs(DisparityJson(m).c_str(), stdout);
    } else {
        std::printf("SGBM%s, downsample_factor %d, num_disparities %d, vs %s\n",
                    config.wls_filter ? " + WLS" : "", config.downsample_factor,
                    config.num_disparities, gt_path.c_str());
        std::fputs(DisparityTable(m).c_str(), stdout);
    }
    return 0;
}

}  // namespace dynobs::cli
