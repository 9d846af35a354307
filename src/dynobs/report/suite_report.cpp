#include "dynobs/report/suite_report.hpp"

#include <cmath>

#include "dynobs/io/number_text.hpp"

namespace dynobs {
namespace {

std::optional<double> Ratio(double numerator, double denominator) {
    return denominator > 0.0 ? std::optional<double>(numerator / denominator) : std::nullopt;
}

const SelectionScore& ScoreOf(const RunEvaluation& e, bool moving) {
    return moving ? e.moving_agents : e.all_agents;
}

/// "mota", "motp", "fn_rate", "fp_rate", "mismatch_rate" of results.json (no braces).
std::string RatesJson(const TrackingTotal& t) {
    return "\"mota\": " + JsonNumber(t.mota) + ", \"motp\": " + JsonNumber(t.motp) +
           ", \"fn_rate\": " + JsonNumber(t.fn_rate) + ", \"fp_rate\": " + JsonNumber(t.fp_rate) +
           ", \"mismatch_rate\": " + JsonNumber(t.mismatch_rate);
}

/// "num_gt", "num_matches", "num_misses", "num_false_positives", "num_switches" (no braces).
std::string CountsJson(const TrackingTotal& t) {
    return "\"num_gt\": " + std::to_string(t.num_gt) +
           ", \"num_matches\": " + std::to_string(t.num_matches) +
           ", \"num_misses\": " + std::to_string(t.num_misses) +
           ", \"num_false_positives\": " + std::to_string(t.num_false_positives) +
           ", \"num_switches\": " + std::to_string(t.num_switches);
}

/// The moving agents' object of results.json (a scenario's or the total's).
std::string TrackingJson(const TrackingTotal& t) {
    return "{" + RatesJson(t) + ", " + CountsJson(t) +
           ", \"num_standing\": " + std::to_string(t.num_standing) +
           ", \"ignored_hypotheses\": " + std::to_string(t.ignored_hypotheses) +
           ", \"velocity_rmse\": " + JsonNumber(t.velocity_rmse_mps) +
           ", \"velocity_matches\": " + std::to_string(t.num_velocity_matches) + "}";
}

std::string TotalJson(const SuiteTotal& t) {
    const TrackingTotal& a = t.all_agents;
    return "{\"num_scenarios\": " + std::to_string(t.num_scenarios) +
           ", \"num_frames\": " + std::to_string(t.num_frames) + ", " + CountsJson(a) + ", " +
           RatesJson(a) + ", \"static_precision\": " + JsonNumber(t.static_precision) +
           ", \"num_static_points\": " + std::to_string(t.num_static_points) +
           ", \"velocity_rmse\": " + JsonNumber(a.velocity_rmse_mps) +
           ", \"hz\": " + JsonNumber(t.mean_hz) +
           ", \"median_latency_ms\": " + JsonNumber(t.median_latency_ms) +
           ", \"timing_ms\": " + PaperTimingJson(t.timing) +
           ", \"moving\": " + TrackingJson(t.moving_agents) + "}";
}

/// The stereo odometry's trajectory errors and flagged frames, null for external poses.
std::string OdometryJson(const ScenarioResult& s) {
    if (!s.odometry) return "null";
    std::string j = TrajectoryJson(*s.odometry);
    j.erase(j.find_last_not_of("\n }") + 1);
    return j + ", \"flagged_frames\": " + std::to_string(s.run.odometry.flagged_frames) +
           ", \"resets\": " + std::to_string(s.run.odometry.resets) + "}";
}

std::string ScenarioJson(const ScenarioResult& s) {
    const TrackingTotal all = TrackingOf(s.eval.all_agents);
    return "{\"name\": \"" + s.name + "\", " + RatesJson(all) + ", " + CountsJson(all) +
           ", \"static_precision\": " + JsonNumber(StaticPrecisionOf(s.eval)) +
           ", \"num_static_points\": " + std::to_string(s.eval.num_static_points) +
           ", \"velocity_rmse\": " + JsonNumber(all.velocity_rmse_mps) +
           ", \"hz\": " + JsonNumber(s.run.throughput_hz) +
           ", \"median_latency_ms\": " + JsonNumber(s.run.median_latency_ms) +
           ", \"num_frames\": " + std::to_string(s.run.num_frames) +
           ", \"odometry\": " + OdometryJson(s) +
           ", \"moving\": " + TrackingJson(TrackingOf(s.eval.moving_agents)) + "}";
}

std::string VariantJson(const SuiteVariant& v) {
    std::string out = "{\"label\": \"" + v.label + "\", \"scenarios\": [";
    for (size_t i = 0; i < v.scenarios.size(); ++i)
        out += (i ? ",\n    " : "\n    ") + ScenarioJson(v.scenarios[i]);
    return out + "],\n  \"total\": " + TotalJson(SuiteTotalOf(v.scenarios)) + "}";
}

/// One selection's totals summed over `scenarios`, the rates from the sums.
TrackingTotal SumTracking(const std::vector<ScenarioResult>& scenarios, bool moving) {
    TrackingTotal t;
    double velocity_sum_squared = 0.0;
    for (const ScenarioResult& s : scenarios) {
        const TrackingTotal one = TrackingOf(ScoreOf(s.eval, moving));
        t.num_gt += one.num_gt;
        t.num_matches += one.num_matches;
        t.num_misses += one.num_misses;
        t.num_false_positives += one.num_false_positives;
        t.num_switches += one.num_switches;
        t.num_standing += one.num_standing;
        t.ignored_hypotheses += one.ignored_hypotheses;
        t.total_distance_m += one.total_distance_m;
        if (one.velocity_rmse_mps) {
            velocity_sum_squared +=
                *one.velocity_rmse_mps * *one.velocity_rmse_mps * one.num_velocity_matches;
            t.num_velocity_matches += one.num_velocity_matches;
        }
    }
    const double gt = t.num_gt;
    t.mota = Ratio(gt - t.num_misses - t.num_false_positives - t.num_switches, gt);
    t.motp = Ratio(t.total_distance_m, t.num_matches);
    t.fn_rate = Ratio(t.num_misses, gt);
    t.fp_rate = Ratio(t.num_false_positives, gt);
    t.mismatch_rate = Ratio(t.num_switches, gt);
    if (const auto mean = Ratio(velocity_sum_squared, t.num_velocity_matches))
        t.velocity_rmse_mps = std::sqrt(*mean);
    return t;
}

}  // namespace

std::optional<double> StaticPrecisionOf(const RunEvaluation& e) {
    return e.static_precision ? e.static_precision->fraction_within : std::nullopt;
}

std::string PaperTimingJson(const PaperTiming& t) {
    return "{\"point_cloud_generation\": " + JsonNumber(t.point_cloud_generation) +
           ", \"people_detector\": " + JsonNumber(t.people_detector) +
           ", \"filtering\": " + JsonNumber(t.filtering) +
           ", \"classification\": " + JsonNumber(t.classification) +
           ", \"remaining\": " + JsonNumber(t.remaining) +
           ", \"odometry\": " + JsonNumber(t.odometry) + ", \"core\": " + JsonNumber(t.core) +
           ", \"total\": " + JsonNumber(t.total) + "}";
}

TrackingTotal TrackingOf(const SelectionScore& score) {
    const ClearMotResult& m = score.mot;
    TrackingTotal t;
    t.num_gt = m.num_gt;
    t.num_matches = m.num_matches;
    t.num_misses = m.num_misses;
    t.num_false_positives = m.num_false_positives;
    t.num_switches = m.num_switches;
    t.num_standing = score.selection.standing;
    t.ignored_hypotheses = score.ignored_hypotheses;
    t.total_distance_m = m.total_cost;
    t.mota = m.mota;
    t.motp = m.motp;
    t.fn_rate = m.fn_rate;
    t.fp_rate = m.fp_rate;
    t.mismatch_rate = m.mismatch_rate;
    t.num_velocity_matches = score.velocity.num_matches;
    t.velocity_rmse_mps = score.velocity.rmse_mps;
    return t;
}

SuiteTotal SuiteTotalOf(const std::vector<ScenarioResult>& scenarios) {
    SuiteTotal t;
    t.num_scenarios = static_cast<int>(scenarios.size());
    t.all_agents = SumTracking(scenarios, false);
    t.moving_agents = SumTracking(scenarios, true);
    double hz_sum = 0.0;
    std::vector<ModuleTimes> frames;
    std::vector<double> latencies;
    for (const ScenarioResult& s : scenarios) {
        t.num_frames += s.run.num_frames;
        if (const auto p = StaticPrecisionOf(s.eval)) {
            t.num_static_points += s.eval.static_precision->count;
            t.num_static_inliers += std::llround(*p * s.eval.static_precision->count);
        }
        hz_sum += s.run.throughput_hz;
        frames.insert(frames.end(), s.run.frame_times.begin(), s.run.frame_times.end());
        latencies.insert(latencies.end(), s.run.latencies_ms.begin(), s.run.latencies_ms.end());
    }
    t.static_precision =
        Ratio(static_cast<double>(t.num_static_inliers), static_cast<double>(t.num_static_points));
    t.mean_hz = scenarios.empty() ? 0.0 : hz_sum / static_cast<double>(scenarios.size());
    t.median_latency_ms = Median(std::move(latencies));
    t.timing = SummarizePaperTiming(frames);
    return t;
}

std::string SuiteResultsJson(const std::vector<SuiteVariant>& variants) {
    if (variants.empty()) return "{\"scenarios\": [], \"total\": null, \"variants\": []}\n";
    const SuiteVariant& first = variants[0];
    std::string out = "{\"scenarios\": [";
    for (size_t i = 0; i < first.scenarios.size(); ++i)
        out += (i ? ",\n  " : "\n  ") + ScenarioJson(first.scenarios[i]);
    out += "],\n\"total\": " + TotalJson(SuiteTotalOf(first.scenarios)) + ",\n\"variants\": [";
    for (size_t i = 0; i < variants.size(); ++i) out += (i ? ",\n  " : "\n  ") + VariantJson(variants[i]);
    return out + "]}\n";
}

}  // namespace dynobs
