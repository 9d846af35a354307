#pragma once
/// The outputs of `dynobs eval`, `dynobs eval-disparity` and `dynobs eval-odometry`
/// (docs/evaluation.md): readable tables, one JSON object each, and the nearest-neighbour
/// histogram as CSV and PNG (Fig. 9).
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "dynobs/eval/cloud_metrics.hpp"
#include "dynobs/eval/disparity_metrics.hpp"
#include "dynobs/eval/run_metrics.hpp"
#include "dynobs/eval/trajectory_metrics.hpp"

namespace dynobs {

/// Everything `dynobs eval DATASET RUN_DIR` measures.
struct RunEvaluation {
    GtSelectionConfig selection_config;
    /// How long an agent counts as moving after it last was [s]: the run's classification.tau_s.
    double standing_hold_s{0.0};
    SelectionScore all_agents;     ///< every agent (SelectGroundTruth)
    SelectionScore moving_agents;  ///< the agents that move (SelectMovingGroundTruth)
    double inlier_distance_m{0.4};  ///< l_e
    int num_cloud_files{0};
    int num_static_points{0};
    std::optional<DistanceSummary> static_precision;  ///< static points -> static map
    std::optional<CloudComparison> camera_vs_map;     ///< all classified points <-> static map
    std::string cloud_note;  ///< why the cloud metrics are missing, empty when present
    /// The run's poses were its own stereo odometry's: its tracks and clouds were moved into the
    /// ground truth's frame by the transform that puts its first pose on the true one.
    bool aligned_to_truth{false};
};

/// Both selections' tracking scores, then the clouds'.
std::string RunEvaluationTable(const RunEvaluation& e);
/// One JSON object: {"mot": {MotResultJson keys}, "excluded": {...}, "velocity_rmse_mps",
/// "static_precision", "accuracy", "completeness", ...} with all agents, and "moving": {"mot",
/// "gt_rows", "excluded" (+ "standing"), "ignored_hypotheses", "velocity_rmse_mps",
/// "velocity_matches", "min_speed_mps", "hold_s"}; undefined values are null.
std::string RunEvaluationJson(const RunEvaluation& e);

/// CSV `bin_min_m,bin_max_m,count,fraction`: one row per bin, then the overflow row
/// (bin_max_m = inf); fractions of all values. InputError when it cannot write.
void WriteHistogramCsv(const std::string& path, const Histogram& histogram);

/// A bar plot of the normalised histogram (x = d [m], y = fraction) with a vertical line at
/// marker_m (l_e), in the layout of the paper's Fig. 9 (BGR, 640 x 400).
cv::Mat PlotHistogram(const Histogram& histogram, const std::string& title, double marker_m);

std::string DisparityTable(const DisparityMetrics& m);
/// {"num_gt_valid", "num_estimated", "bad1", "bad2", "bad3", "mae_px", "density"}.
std::string DisparityJson(const DisparityMetrics& m);

std::string TrajectoryTable(const TrajectoryEvaluation& e);
/// {"matched", "unmatched", "path_length_m", "rotation_deg", "ate_rmse_m", "ate_mean_m",
/// "ate_median_m", "ate_max_m", "ate_percent_of_path", "rpe_delta_s", "rpe_pairs",
/// "rpe_trans_rmse_m", "rpe_trans_percent", "rpe_rot_deg_per_s"}; undefined values are null.
std::string TrajectoryJson(const TrajectoryEvaluation& e);

}  // namespace dynobs
