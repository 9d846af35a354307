#include "dynobs/report/run_evaluator.hpp"

#include <filesystem>
#include <map>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/output_folder.hpp"
#include "dynobs/io/ply_reader.hpp"
#include "dynobs/io/poses.hpp"
#include "dynobs/io/writers.hpp"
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
                                const GtSelectionConfig& selection) {
    if (const std::string error = Validate(selection); !error.empty())
        throw InputError("evaluation: " + error);
    const fs::path dataset = dataset_dir, run = run_dir;
    RunEvaluation e;
    e.selection_config = selection;
    const std::vector<GtAgentRow> agents = LoadGtAgents((dataset / "gt" / "objects.csv").string());
    const PoseTrack poses = LoadPoses((dataset / "gt" / "poses_gt.txt").string());
    const std::vector<TrackRow> tracks = LoadTrackRows((run / "tracks.csv").string());
    e.selection = SelectGroundTruth(agents, TruePoses(agents, poses), selection);
    const ClearMotConfig mot;  // 0.4 m, the paper's matching distance
    const ScoredHypotheses hyp =
        DropDontCare(MovingTracks(tracks), e.selection, mot.max_distance_m);
    e.ignored_hypotheses = hyp.num_ignored;
    e.mot = EvaluateGroundPlane(e.selection.points, hyp.scored, mot);
    e.velocity = VelocityRmse(e.mot.matches, agents, tracks);
    EvaluateClouds(dataset, run, e);
    return e;
}

}  // namespace dynobs
