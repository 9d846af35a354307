#include "dynobs/report/suite_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dynobs/io/number_text.hpp"

namespace dynobs {
namespace {

std::string Format(const char* format, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), format, value);
    return buffer;
}

std::string Percent(std::optional<double> v) { return v ? Format("%.1f %%", 100.0 * *v) : "n/a"; }
std::string Fixed(std::optional<double> v, const char* f = "%.3f") { return v ? Format(f, *v) : "n/a"; }

std::optional<double> Ratio(double numerator, double denominator) {
    return denominator > 0.0 ? std::optional<double>(numerator / denominator) : std::nullopt;
}

std::optional<double> StaticPrecisionOf(const RunEvaluation& e) {
    return e.static_precision ? e.static_precision->fraction_within : std::nullopt;
}

/// The Markdown row of one scenario or of the total.
struct Row {
    std::string name;
    int num_gt{0};
    std::optional<double> mota, motp, fn, fp, mismatch, static_precision, velocity_rmse;
    double hz{0.0};
};

Row RowOf(const ScenarioResult& s) {
    const ClearMotResult& m = s.eval.mot;
    return {s.name,         m.num_gt,           m.mota,
            m.motp,         m.fn_rate,          m.fp_rate,
            m.mismatch_rate, StaticPrecisionOf(s.eval), s.eval.velocity.rmse_mps,
            s.run.throughput_hz};
}

Row RowOf(const SuiteTotal& t) {
    return {"**total**",      t.num_gt,  t.mota,           t.motp, t.fn_rate,
            t.fp_rate,        t.mismatch_rate, t.static_precision, t.velocity_rmse_mps,
            t.mean_hz};
}

std::string MarkdownRow(const Row& r) {
    return "| " + r.name + " | " + std::to_string(r.num_gt) + " | " + Percent(r.mota) + " | " +
           Fixed(r.motp) + " | " + Percent(r.fn) + " | " + Percent(r.fp) + " | " +
           Percent(r.mismatch) + " | " + Percent(r.static_precision) + " | " +
           Fixed(r.velocity_rmse) + " | " + Format("%.1f", r.hz) + " |\n";
}

std::string ScenarioTable(const SuiteVariant& v, const SuiteTotal& total) {
    std::string out =
        "| scenario | GT positions | MOTA | MOTP [m] | FN rate | FP rate | mismatch rate | "
        "static precision | velocity RMSE [m/s] | Hz |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ScenarioResult& s : v.scenarios) out += MarkdownRow(RowOf(s));
    return out + MarkdownRow(RowOf(total));
}

std::string TotalJson(const SuiteTotal& t) {
    return "{\"num_scenarios\": " + std::to_string(t.num_scenarios) +
           ", \"num_frames\": " + std::to_string(t.num_frames) +
           ", \"num_gt\": " + std::to_string(t.num_gt) +
           ", \"num_matches\": " + std::to_string(t.num_matches) +
           ", \"num_misses\": " + std::to_string(t.num_misses) +
           ", \"num_false_positives\": " + std::to_string(t.num_false_positives) +
           ", \"num_switches\": " + std::to_string(t.num_switches) +
           ", \"mota\": " + JsonNumber(t.mota) + ", \"motp\": " + JsonNumber(t.motp) +
           ", \"fn_rate\": " + JsonNumber(t.fn_rate) + ", \"fp_rate\": " + JsonNumber(t.fp_rate) +
           ", \"mismatch_rate\": " + JsonNumber(t.mismatch_rate) +
           ", \"static_precision\": " + JsonNumber(t.static_precision) +
           ", \"num_static_points\": " + std::to_string(t.num_static_points) +
           ", \"velocity_rmse\": " + JsonNumber(t.velocity_rmse_mps) +
           ", \"hz\": " + JsonNumber(t.mean_hz) +
           ", \"median_latency_ms\": " + JsonNumber(t.median_latency_ms) +
           ", \"timing_ms\": " + PaperTimingJson(t.timing) + "}";
}

/// The stereo odometry's trajectory errors and flagged frames, null for external poses.
std::string OdometryJson(const ScenarioResult& s) {
    if (!s.odometry) return "null";
    std::string j = TrajectoryJson(*s.odometry);
    j.erase(j.find_last_not_of("\n }") + 1);
    return j + ", \"flagged_frames\": " + std::to_string(s.run.odometry.flagged_frames) +
           ", \"resets\": " + std::to_string(s.run.odometry.resets) + "}";
}

/// Per scenario the odometry's path, ATE and RPE (docs/evaluation.md), for a variant on it.
std::string OdometryTable(const SuiteVariant& v) {
    std::string out =
        "| scenario | path [m] | turned [deg] | ATE RMSE [m] | ATE [% of path] | RPE 1 s [%] | "
        "RPE 1 s [deg/s] | flagged frames | resets |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const ScenarioResult& s : v.scenarios) {
        if (!s.odometry) continue;
        const TrajectoryEvaluation& e = *s.odometry;
        out += "| " + s.name + " | " + Format("%.2f", e.path.length_m) + " | " +
               Format("%.1f", e.path.rotation_deg) + " | " + Format("%.3f", e.ate.rmse_m) + " | " +
               (e.ate_percent_of_path ? Format("%.2f", *e.ate_percent_of_path) : "n/a") + " | " +
               (e.rpe.trans_percent ? Format("%.2f", *e.rpe.trans_percent) : "n/a") + " | " +
               Format("%.3f", e.rpe.rot_rmse_deg_per_s) + " | " +
               std::to_string(s.run.odometry.flagged_frames) + " | " +
               std::to_string(s.run.odometry.resets) + " |\n";
    }
    return out;
}

std::string ScenarioJson(const ScenarioResult& s) {
    const ClearMotResult& m = s.eval.mot;
    return "{\"name\": \"" + s.name + "\", \"mota\": " + JsonNumber(m.mota) +
           ", \"motp\": " + JsonNumber(m.motp) + ", \"fn_rate\": " + JsonNumber(m.fn_rate) +
           ", \"fp_rate\": " + JsonNumber(m.fp_rate) +
           ", \"mismatch_rate\": " + JsonNumber(m.mismatch_rate) +
           ", \"num_gt\": " + std::to_string(m.num_gt) +
           ", \"num_matches\": " + std::to_string(m.num_matches) +
           ", \"num_misses\": " + std::to_string(m.num_misses) +
           ", \"num_false_positives\": " + std::to_string(m.num_false_positives) +
           ", \"num_switches\": " + std::to_string(m.num_switches) +
           ", \"static_precision\": " + JsonNumber(StaticPrecisionOf(s.eval)) +
           ", \"num_static_points\": " + std::to_string(s.eval.num_static_points) +
           ", \"velocity_rmse\": " + JsonNumber(s.eval.velocity.rmse_mps) +
           ", \"hz\": " + JsonNumber(s.run.throughput_hz) +
           ", \"median_latency_ms\": " + JsonNumber(s.run.median_latency_ms) +
           ", \"num_frames\": " + std::to_string(s.run.num_frames) +
           ", \"odometry\": " + OdometryJson(s) + "}";
}

std::string VariantJson(const SuiteVariant& v) {
    std::string out = "{\"label\": \"" + v.label + "\", \"scenarios\": [";
    for (size_t i = 0; i < v.scenarios.size(); ++i)
        out += (i ? ",\n    " : "\n    ") + ScenarioJson(v.scenarios[i]);
    return out + "],\n  \"total\": " + TotalJson(SuiteTotalOf(v.scenarios)) + "}";
}

}  // namespace

std::string PaperTimingJson(const PaperTiming& t) {
    return "{\"point_cloud_generation\": " + JsonNumber(t.point_cloud_generation) +
           ", \"people_detector\": " + JsonNumber(t.people_detector) +
           ", \"filtering\": " + JsonNumber(t.filtering) +
           ", \"classification\": " + JsonNumber(t.classification) +
           ", \"remaining\": " + JsonNumber(t.remaining) +
           ", \"odometry\": " + JsonNumber(t.odometry) + ", \"core\": " + JsonNumber(t.core) +
           ", \"total\": " + JsonNumber(t.total) + "}";
}

std::string PaperTimingTable(const PaperTiming& t) {
    const std::pair<const char*, double> rows[] = {
        {"Point Cloud Generation", t.point_cloud_generation},
        {"2D People Detector", t.people_detector},
        {"Point Cloud Filtering", t.filtering},
        {"Classification as Dynamic or Static", t.classification},
        {"Remaining modules (clustering and 3-D tracking, Kalman filters, 2D-3D fusion, objects, "
         "cost grid)",
         t.remaining},
        {"Stereo Odometry (issue 13; the paper's poses are external)", t.odometry}};
    const std::pair<const char*, const char*> paper[] = {{"55.2", "46.4"}, {"42.4", "35.6"},
                                                         {"9.9", "8.3"},   {"8.2", "6.9"},
                                                         {"3.3", "2.8"},   {"-", "-"}};
    double sum = 0.0;
    for (const auto& r : rows) sum += r.second;
    std::string out =
        "| Module | Timing [ms] | Portion [%] | paper Table I [ms] | paper portion [%] |\n"
        "|---|---|---|---|---|\n";
    for (size_t i = 0; i < std::size(rows); ++i)
        out += std::string("| ") + rows[i].first + " | " + Format("%.2f", rows[i].second) + " | " +
               Format("%.1f", sum > 0.0 ? 100.0 * rows[i].second / sum : 0.0) + " | " +
               paper[i].first + " | " + paper[i].second + " |\n";
    out += "| core (filtering + classification + remaining), median of per-frame sums | " +
           Format("%.2f", t.core) + " | | 21 | |\n";
    out += "| all modules, median of per-frame sums | " + Format("%.2f", t.total) +
           " | | 119.0 | |\n";
    return out;
}

SuiteTotal SuiteTotalOf(const std::vector<ScenarioResult>& scenarios) {
    SuiteTotal t;
    t.num_scenarios = static_cast<int>(scenarios.size());
    double velocity_sum_squared = 0.0, hz_sum = 0.0;
    std::vector<ModuleTimes> frames;
    std::vector<double> latencies;
    for (const ScenarioResult& s : scenarios) {
        const ClearMotResult& m = s.eval.mot;
        t.num_frames += s.run.num_frames;
        t.num_gt += m.num_gt;
        t.num_matches += m.num_matches;
        t.num_misses += m.num_misses;
        t.num_false_positives += m.num_false_positives;
        t.num_switches += m.num_switches;
        t.total_distance_m += m.total_cost;
        if (const auto p = StaticPrecisionOf(s.eval)) {
            t.num_static_points += s.eval.static_precision->count;
            t.num_static_inliers += std::llround(*p * s.eval.static_precision->count);
        }
        if (const auto& v = s.eval.velocity; v.rmse_mps) {
            velocity_sum_squared += *v.rmse_mps * *v.rmse_mps * v.num_matches;
            t.num_velocity_matches += v.num_matches;
        }
        hz_sum += s.run.throughput_hz;
        frames.insert(frames.end(), s.run.frame_times.begin(), s.run.frame_times.end());
        latencies.insert(latencies.end(), s.run.latencies_ms.begin(), s.run.latencies_ms.end());
    }
    const double gt = t.num_gt;
    t.mota = Ratio(gt - t.num_misses - t.num_false_positives - t.num_switches, gt);
    t.motp = Ratio(t.total_distance_m, t.num_matches);
    t.fn_rate = Ratio(t.num_misses, gt);
    t.fp_rate = Ratio(t.num_false_positives, gt);
    t.mismatch_rate = Ratio(t.num_switches, gt);
    t.static_precision =
        Ratio(static_cast<double>(t.num_static_inliers), static_cast<double>(t.num_static_points));
    if (const auto mean = Ratio(velocity_sum_squared, t.num_velocity_matches))
        t.velocity_rmse_mps = std::sqrt(*mean);
    t.mean_hz = scenarios.empty() ? 0.0 : hz_sum / static_cast<double>(scenarios.size());
    t.median_latency_ms = Median(std::move(latencies));
    t.timing = SummarizePaperTiming(frames);
    return t;
}

std::string SuiteTotalLine(const SuiteTotal& t) {
    return "MOTA " + Percent(t.mota) + ", MOTP " + Fixed(t.motp) + " m, static precision " +
           Percent(t.static_precision) + ", velocity RMSE " + Fixed(t.velocity_rmse_mps) +
           " m/s over " + std::to_string(t.num_gt) + " ground-truth positions of " +
           std::to_string(t.num_scenarios) + " scenarios, " + Format("%.1f", t.mean_hz) + " Hz";
}

std::string SuiteResultsMarkdown(const std::vector<SuiteVariant>& variants,
                                 const SuiteReportHeader& header) {
    std::string out = "# Scenario suite results\n\nWritten by `" + header.command + "` on " +
                      header.date + " (" + header.machine +
                      "). The rules of every figure are in docs/evaluation.md; the total row is "
                      "computed over all ground-truth positions (and all static points, all "
                      "velocity matches) of the suite, not as a mean of rates. Hz is each "
                      "scenario's pipelined throughput with its outputs written; the total's is "
                      "their mean.\n";
    std::vector<SuiteTotal> totals;
    for (const SuiteVariant& v : variants) {
        totals.push_back(SuiteTotalOf(v.scenarios));
        out += "\n## " + v.label + "\n\n" + ScenarioTable(v, totals.back());
        out += "\n" + SuiteTotalLine(totals.back()) + ".\n";
        if (!v.scenarios.empty() && v.scenarios.front().odometry)
            out += "\nThe stereo odometry against the true poses (ATE after a rigid alignment, RPE "
                   "over 1 s; docs/evaluation.md):\n\n" + OdometryTable(v);
    }
    if (variants.size() >= 2) {
        out += "\n## Side by side\n\n| scenario |";
        for (const SuiteVariant& v : variants) out += " MOTA " + v.label + " |";
        for (const SuiteVariant& v : variants) out += " static precision " + v.label + " |";
        out += "\n|---|";
        for (size_t i = 0; i < 2 * variants.size(); ++i) out += "---|";
        out += "\n";
        const size_t n = variants[0].scenarios.size();
        for (size_t i = 0; i < n; ++i) {
            out += "| " + variants[0].scenarios[i].name + " |";
            for (const SuiteVariant& v : variants)
                out += " " + (i < v.scenarios.size() ? Percent(v.scenarios[i].eval.mot.mota) : "") +
                       " |";
            for (const SuiteVariant& v : variants)
                out += " " +
                       (i < v.scenarios.size() ? Percent(StaticPrecisionOf(v.scenarios[i].eval))
                                              : "") +
                       " |";
            out += "\n";
        }
    }
    if (!variants.empty()) {
        out += "\n## Per-module timing (" + variants[0].label +
               "), in the layout of the paper's Table I\n\nMedians over every frame of the "
               "suite, pipelined on this machine; the paper's columns are its own CPU and data.\n\n" +
               PaperTimingTable(totals[0].timing);
        out += "\n## Ground truth against estimated tracks (" + variants[0].label +
               "), as the paper's Fig. 7\n\n";
        for (const ScenarioResult& s : variants[0].scenarios)
            if (!s.plot.empty()) out += "![" + s.name + "](" + s.plot + ")\n";
    }
    return out;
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
