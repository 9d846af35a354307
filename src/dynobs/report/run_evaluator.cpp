#include "dynobs/report/run_evaluator.hpp"

#include <cmath>
#include <filesystem>
#include <map>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/output_folder.hpp"
#include "dynobs/io/ply_reader.hpp"
#include "dynobs/io/poses.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs/io/yaml_file.hpp"
#include "dynobs/report/eval_io.hpp"
#include "dynobs/report/run_clouds.hpp"

namespace dynobs {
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

/// The transform from the run's world frame to the ground truth's, or nullopt when they are the
/// same: a run on external poses (summary.json's odometry.source "external", or no summary)
/// works in the dataset's frame. The stereo odometry's world is fitted to the ground below its
/// first camera; the transform puts that first camera pose on the true one, so that the
/// odometry's drift over the run counts against it.
std::optional<Eigen::Isometry3d> RunToTruth(const fs::path& run, const PoseTrack& truth) {
    const fs::path summary = run / "summary.json";
    if (!fs::is_regular_file(summary)) return std::nullopt;
    const YAML::Node source = LoadYamlFile(summary.string())["odometry"]["source"];
    if (!source || source.as<std::string>() != "stereo") return std::nullopt;
    const fs::path estimated = run / "poses_estimated.txt";
    const PoseTrack poses = LoadPoses(estimated.string());
    if (poses.poses.empty()) throw InputError(estimated.string() + ": no pose");
    const StampedPose& first = poses.poses.front();
    const auto T_truth = PoseAt(truth, first.time_s, 1e-3);
    if (!T_truth)
        throw InputError(estimated.string() + ": no true pose at its first time " +
                         std::to_string(first.time_s) + " s");
    return *T_truth * first.pose.inverse();
}

void Transform(const Eigen::Isometry3d& T, std::vector<TrackRow>& tracks) {
    for (TrackRow& r : tracks) {
        r.position = T * r.position;
        r.velocity = (T.linear() * Eigen::Vector3d(r.velocity.x(), r.velocity.y(), 0.0)).head<2>();
    }
}

void Transform(const Eigen::Isometry3d& T, Cloud& cloud) {
    const Eigen::Isometry3f Tf = T.cast<float>();
    for (Eigen::Vector3f& p : cloud) p = Tf * p;
}

/// Static precision and accuracy/completeness against gt/static_map.ply, with the histograms
/// written to RUN_DIR/eval/.
void EvaluateClouds(const fs::path& dataset, const fs::path& run,
                    const std::optional<Eigen::Isometry3d>& run_to_truth, RunEvaluation& e) {
    const fs::path map_path = dataset / "gt" / "static_map.ply";
    if (!fs::is_regular_file(map_path)) {
        e.cloud_note = "skipped: no " + map_path.string();
        return;
    }
    RunClouds clouds = LoadRunClouds(run.string());
    if (run_to_truth) {
        Transform(*run_to_truth, clouds.all);
        Transform(*run_to_truth, clouds.static_points);
    }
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
    const std::pair<const char*, const DistanceSummary*> plots[] = {
        {"static_precision", &*e.static_precision},
        {"accuracy", &e.camera_vs_map->accuracy},
        {"completeness", &e.camera_vs_map->completeness}};
    // Refused when a folder of the user's is there; each evaluation rewrites its files.
    const OutputFolder folder((run / "eval").string(), {"dynobs eval", false, {}});
    const fs::path out = folder.path();
    for (const auto& [name, summary] : plots) {
        WriteHistogramCsv((out / (std::string(name) + "_histogram.csv")).string(),
                          summary->histogram);
        WritePng((out / (std::string(name) + "_histogram.png")).string(),
                 PlotHistogram(summary->histogram, name, e.inlier_distance_m));
    }
}

}  // namespace

RunEvaluation EvaluateRunFolder(const std::string& dataset_dir, const std::string& run_dir,
                                const GtSelectionConfig& selection, double standing_hold_s) {
    if (const std::string error = Validate(selection); !error.empty())
        throw InputError("evaluation: " + error);
    if (!(std::isfinite(standing_hold_s) && standing_hold_s >= 0.0))
        throw InputError(
            "evaluation: classification.tau_s (the moving agents' hold) must be a "
            "non-negative number of seconds");
    const fs::path dataset = dataset_dir, run = run_dir;
    RunEvaluation e;
    e.selection_config = selection;
    e.standing_hold_s = standing_hold_s;
    const std::vector<GtAgentRow> agents = LoadGtAgents((dataset / "gt" / "objects.csv").string());
    const PoseTrack poses = LoadPoses((dataset / "gt" / "poses_gt.txt").string());
    std::vector<TrackRow> tracks = LoadTrackRows((run / "tracks.csv").string());
    const std::optional<Eigen::Isometry3d> run_to_truth = RunToTruth(run, poses);
    if (run_to_truth) Transform(*run_to_truth, tracks);
    e.aligned_to_truth = run_to_truth.has_value();
    const std::map<int, Eigen::Isometry3d> true_poses = TruePoses(agents, poses);
    const ClearMotConfig mot;  // 0.4 m, the paper's matching distance
    e.all_agents =
        ScoreSelection(SelectGroundTruth(agents, true_poses, selection), agents, tracks, mot);
    e.moving_agents =
        ScoreSelection(SelectMovingGroundTruth(agents, true_poses, selection, standing_hold_s),
                       agents, tracks, mot);
    EvaluateClouds(dataset, run, run_to_truth, e);
    return e;
}

}  // namespace dynobs
