#pragma once
/// The report of `dynobs bench SUITE_DIR --out DIR` (docs/evaluation.md): one row per
/// scenario and a total over the whole suite, as Markdown (RESULTS.md) and JSON (results.json).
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

/// The suite's totals.
struct SuiteTotal {
    int num_scenarios{0};
    int num_frames{0};
    int num_gt{0}, num_matches{0}, num_misses{0}, num_false_positives{0}, num_switches{0};
    double total_distance_m{0.0};
    std::optional<double> mota, motp, fn_rate, fp_rate, mismatch_rate;
    long long num_static_points{0}, num_static_inliers{0};
    std::optional<double> static_precision;
    int num_velocity_matches{0};
    std::optional<double> velocity_rmse_mps;
    double mean_hz{0.0};              ///< mean of the scenarios' throughput
    double median_latency_ms{0.0};    ///< over every frame of the suite
    PaperTiming timing;               ///< medians over every frame of the suite
};

SuiteTotal SuiteTotalOf(const std::vector<ScenarioResult>& scenarios);

/// One configuration of the suite (e.g. "detector on"), its scenarios in order.
struct SuiteVariant {
    std::string label;
    std::vector<ScenarioResult> scenarios;
};

/// What the report says about how it was made (command, machine, date).
struct SuiteReportHeader {
    std::string command;
    std::string machine;
    std::string date;
};

/// RESULTS.md: per variant the table of scenarios with its total row; the Table I timing of the
/// first variant; with two variants a side-by-side table; the plots of the first variant.
std::string SuiteResultsMarkdown(const std::vector<SuiteVariant>& variants,
                                 const SuiteReportHeader& header);

/// results.json: {"scenarios": [...], "total": {...}} of the first variant, and each further
/// variant as {"label", "scenarios", "total"} under "variants" (the first included).
std::string SuiteResultsJson(const std::vector<SuiteVariant>& variants);

/// {"point_cloud_generation", "people_detector", "filtering", "classification", "remaining",
/// "core", "total"} [ms], the `timing_ms` of results.json and of `dynobs bench --timing`.
std::string PaperTimingJson(const PaperTiming& timing);

/// The timing as a Markdown table in the rows of the paper's Table I, beside the paper's values.
std::string PaperTimingTable(const PaperTiming& timing);

/// The README's one-line summary of a total ("MOTA 93.1 %, MOTP 0.052 m, ...").
std::string SuiteTotalLine(const SuiteTotal& total);

}  // namespace dynobs
