#pragma once
/// The report of `dynobs bench SUITE_DIR --out DIR` (docs/evaluation.md): per scenario and
/// selection of ground truth the scores and a total over the whole suite, as JSON
/// (results.json; RESULTS.md is suite_markdown.hpp's).
/// The total is computed from the suite's summed counts (all ground-truth positions, all static
/// points, all velocity matches), never as a mean of per-scenario rates.
#include <optional>
#include <string>
#include <vector>

#include "dynobs/pipeline/timing.hpp"
#include "dynobs/report/eval_report.hpp"
#include "dynobs/report/run_recorder.hpp"

namespace dynobs {

/// One scenario: its evaluation and the run's timing.
struct ScenarioResult {
    std::string name;
    RunEvaluation eval;
    RunSummary run;
    std::string plot;  ///< the top-down plot's path relative to the report, empty when none
    /// The run's estimated poses against the true ones, when it ran on its stereo odometry.
    std::optional<TrajectoryEvaluation> odometry;
};

/// The tracking counts and scores of one ground-truth selection, of a scenario or summed over
/// the suite.
struct TrackingTotal {
    int num_gt{0}, num_matches{0}, num_misses{0}, num_false_positives{0}, num_switches{0};
    int num_standing{0};        ///< positions excluded as standing (moving agents only)
    int ignored_hypotheses{0};  ///< near an excluded position only (DropDontCare)
    double total_distance_m{0.0};
    std::optional<double> mota, motp, fn_rate, fp_rate, mismatch_rate;
    int num_velocity_matches{0};
    std::optional<double> velocity_rmse_mps;
};

/// One scenario's scores of one selection, as CLEAR MOT computed them.
TrackingTotal TrackingOf(const SelectionScore& score);

/// The suite's totals.
struct SuiteTotal {
    int num_scenarios{0};
    int num_frames{0};
    TrackingTotal all_agents;     ///< RunEvaluation::all_agents summed
    TrackingTotal moving_agents;  ///< RunEvaluation::moving_agents summed
    long long num_static_points{0}, num_static_inliers{0};
    std::optional<double> static_precision;
    double mean_hz{0.0};              ///< mean of the scenarios' throughput
    double median_latency_ms{0.0};    ///< over every frame of the suite
    PaperTiming timing;               ///< medians over every frame of the suite
};

SuiteTotal SuiteTotalOf(const std::vector<ScenarioResult>& scenarios);

/// The fraction of static points within l_e, nullopt where the run has no static points.
std::optional<double> StaticPrecisionOf(const RunEvaluation& e);

/// One configuration of the suite (e.g. "detector on"), its scenarios in order.
struct SuiteVariant {
    std::string label;
    std::vector<ScenarioResult> scenarios;
};

/// results.json: {"scenarios": [...], "total": {...}} of the first variant, and each further
/// variant as {"label", "scenarios", "total"} under "variants" (the first included). Each
/// scenario and total has its moving agents' scores under "moving", after the all-agents keys.
std::string SuiteResultsJson(const std::vector<SuiteVariant>& variants);

/// {"point_cloud_generation", "people_detector", "filtering", "classification", "remaining",
/// "core", "total"} [ms], the `timing_ms` of results.json and of `dynobs bench --timing`.
std::string PaperTimingJson(const PaperTiming& timing);

}  // namespace dynobs
