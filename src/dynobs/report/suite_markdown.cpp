#include "dynobs/report/suite_markdown.hpp"

#include <algorithm>
#include <cstdio>

namespace dynobs {
namespace {

std::string Format(const char* format, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), format, value);
    return buffer;
}

std::string Percent(std::optional<double> v) { return v ? Format("%.1f %%", 100.0 * *v) : "n/a"; }
std::string Fixed(std::optional<double> v, const char* f = "%.3f") {
    return v ? Format(f, *v) : "n/a";
}

/// The Markdown row of one scenario or of the total.
struct Row {
    std::string name;
    TrackingTotal tracking;
    std::optional<double> static_precision;
    double hz{0.0};
};

/// A row's cells; `moving` adds the standing positions after the counted ones.
std::string MarkdownRow(const Row& r, bool moving) {
    const TrackingTotal& t = r.tracking;
    return "| " + r.name + " | " + std::to_string(t.num_gt) + " | " +
           (moving ? std::to_string(t.num_standing) + " | " : "") + Percent(t.mota) + " | " +
           Fixed(t.motp) + " | " + Percent(t.fn_rate) + " | " + Percent(t.fp_rate) + " | " +
           Percent(t.mismatch_rate) + " | " + std::to_string(t.num_switches) + " | " +
           Percent(r.static_precision) + " | " + Fixed(t.velocity_rmse_mps) + " | " +
           Format("%.1f", r.hz) + " |\n";
}

std::string ScenarioTable(const SuiteVariant& v, const SuiteTotal& total, bool moving) {
    std::string out = std::string("| scenario | GT positions | ") +
                      (moving ? "standing (excluded) | " : "") +
                      "MOTA | MOTP [m] | FN rate | FP rate | mismatch rate | ID switches | "
                      "static precision | velocity RMSE [m/s] | Hz |\n|---|---|---|---|---|---|"
                      "---|---|---|---|---|" +
                      (moving ? "---|\n" : "\n");
    for (const ScenarioResult& s : v.scenarios)
        out += MarkdownRow({s.name, TrackingOf(moving ? s.eval.moving_agents : s.eval.all_agents),
                            StaticPrecisionOf(s.eval), s.run.throughput_hz},
                           moving);
    return out + MarkdownRow({"**total**", moving ? total.moving_agents : total.all_agents,
                              total.static_precision, total.mean_hz},
                             moving);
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

std::string TrackingLine(const TrackingTotal& t) {
    return "MOTA " + Percent(t.mota) + ", MOTP " + Fixed(t.motp) + " m, velocity RMSE " +
           Fixed(t.velocity_rmse_mps) + " m/s over " + std::to_string(t.num_gt) +
           " ground-truth positions";
}

/// " (speed above V m/s, or within tau = T s after)" of the first scenario's evaluation (one
/// rule for the whole bench), empty without scenarios.
std::string MovingRule(const std::vector<SuiteVariant>& variants) {
    if (variants.empty() || variants[0].scenarios.empty()) return "";
    const RunEvaluation& e = variants[0].scenarios[0].eval;
    return " (speed above " + Format("%g", e.selection_config.min_speed_mps) +
           " m/s, or within tau = " + Format("%g", e.standing_hold_s) + " s after)";
}

/// MOTA (all agents, moving agents) and static precision of each variant, a row per scenario.
std::string SideBySide(const std::vector<SuiteVariant>& variants) {
    const auto cell = [&](const SuiteVariant& v, size_t i, auto value) {
        return " " + (i < v.scenarios.size() ? Percent(value(v.scenarios[i].eval)) : "") + " |";
    };
    const auto all = [](const RunEvaluation& e) { return e.all_agents.mot.mota; };
    const auto moving = [](const RunEvaluation& e) { return e.moving_agents.mot.mota; };
    std::string out = "\n## Side by side\n\n| scenario |";
    for (const SuiteVariant& v : variants) out += " MOTA " + v.label + " |";
    for (const SuiteVariant& v : variants) out += " static precision " + v.label + " |";
    for (const SuiteVariant& v : variants) out += " MOTA moving agents " + v.label + " |";
    out += "\n|---|";
    for (size_t i = 0; i < 3 * variants.size(); ++i) out += "---|";
    out += "\n";
    for (size_t i = 0; i < variants[0].scenarios.size(); ++i) {
        out += "| " + variants[0].scenarios[i].name + " |";
        for (const SuiteVariant& v : variants) out += cell(v, i, all);
        for (const SuiteVariant& v : variants) out += cell(v, i, StaticPrecisionOf);
        for (const SuiteVariant& v : variants) out += cell(v, i, moving);
        out += "\n";
    }
    return out;
}

/// The `n` scenarios of `v` with the lowest MOTA of all agents (those that have one), a table
/// of both selections and their plots.
std::string WorstScenarios(const SuiteVariant& v, size_t n) {
    std::vector<const ScenarioResult*> worst;
    for (const ScenarioResult& s : v.scenarios)
        if (s.eval.all_agents.mot.mota) worst.push_back(&s);
    std::stable_sort(worst.begin(), worst.end(),
                     [](const ScenarioResult* a, const ScenarioResult* b) {
                         return *a->eval.all_agents.mot.mota < *b->eval.all_agents.mot.mota;
                     });
    worst.resize(std::min(n, worst.size()));
    const std::string what =
        worst.size() == 1 ? "scenario" : std::to_string(worst.size()) + " scenarios";
    std::string out = "\n## The worst " + what + " (" + v.label +
                      "): lowest MOTA of all agents\n\n| scenario | MOTA all agents | FN rate | "
                      "FP rate | ID switches | MOTA moving agents | FN rate | FP rate | ID "
                      "switches |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const ScenarioResult* s : worst) {
        out += "| " + s->name + " |";
        for (const SelectionScore* score : {&s->eval.all_agents, &s->eval.moving_agents})
            out += " " + Percent(score->mot.mota) + " | " + Percent(score->mot.fn_rate) + " | " +
                   Percent(score->mot.fp_rate) + " | " + std::to_string(score->mot.num_switches) +
                   " |";
        out += "\n";
    }
    for (const ScenarioResult* s : worst)
        if (!s->plot.empty()) out += "\n" + s->name + ":\n\n![" + s->name + "](" + s->plot + ")\n";
    return out;
}

}  // namespace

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
    out +=
        "| all modules, median of per-frame sums | " + Format("%.2f", t.total) + " | | 119.0 | |\n";
    return out;
}

std::string SuiteTotalLine(const SuiteTotal& t) {
    return "all agents: " + TrackingLine(t.all_agents) +
           "; moving agents: " + TrackingLine(t.moving_agents) + "; static precision " +
           Percent(t.static_precision) + "; " + std::to_string(t.num_scenarios) + " scenarios, " +
           Format("%.1f", t.mean_hz) + " Hz";
}

std::string SuiteResultsMarkdown(const std::vector<SuiteVariant>& variants,
                                 const SuiteReportHeader& header) {
    std::string out = "# Scenario suite results\n\nWritten by `" + header.command + "` on " +
                      header.date + " (" + header.machine +
                      "). The rules of every figure are in docs/evaluation.md; the total row is "
                      "computed over all ground-truth positions (and all static points, all "
                      "velocity matches) of the suite, not as a mean of rates. Hz is each "
                      "scenario's pipelined throughput with its outputs written; the total's is "
                      "their mean. Each variant is scored against two ground truths: **all "
                      "agents** in every frame, and **moving agents** only" +
                      MovingRule(variants) +
                      ", where hypotheses on a standing agent are neither matches nor false "
                      "positives.\n";
    std::vector<SuiteTotal> totals;
    for (const SuiteVariant& v : variants) {
        totals.push_back(SuiteTotalOf(v.scenarios));
        out +=
            "\n## " + v.label + "\n\n### All agents\n\n" + ScenarioTable(v, totals.back(), false);
        out += "\n### Moving agents\n\n" + ScenarioTable(v, totals.back(), true);
        out += "\n" + SuiteTotalLine(totals.back()) + ".\n";
        if (!v.scenarios.empty() && v.scenarios.front().odometry)
            out +=
                "\nThe stereo odometry against the true poses (ATE after a rigid alignment, RPE "
                "over 1 s; docs/evaluation.md):\n\n" +
                OdometryTable(v);
    }
    if (variants.size() >= 2) out += SideBySide(variants);
    if (!variants.empty()) {
        out +=
            "\n## Per-module timing (" + variants[0].label +
            "), in the layout of the paper's Table I\n\nMedians over every frame of the "
            "suite, pipelined on this machine; the paper's columns are its own CPU and data.\n\n" +
            PaperTimingTable(totals[0].timing);
        out += WorstScenarios(variants[0], 3);
        out += "\n## Ground truth against estimated tracks (" + variants[0].label +
               "), as the paper's Fig. 7\n\n";
        for (const ScenarioResult& s : variants[0].scenarios)
            if (!s.plot.empty()) out += "![" + s.name + "](" + s.plot + ")\n";
    }
    return out;
}

}  // namespace dynobs
