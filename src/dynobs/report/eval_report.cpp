#include "dynobs/report/eval_report.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>
#include <opencv2/imgproc.hpp>

#include "dynobs/io/mot_csv.hpp"
#include "dynobs/io/number_text.hpp"
#include "dynobs/io/writers.hpp"

namespace dynobs {
namespace {

std::string Percent(std::optional<double> value) {
    if (!value) return "n/a";
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.2f %%", 100.0 * *value);
    return buffer;
}

std::string Metres(std::optional<double> value, const char* unit = "m") {
    if (!value) return "n/a";
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.4f %s", *value, unit);
    return buffer;
}

std::string Row(const std::string& label, const std::string& value) {
    char buffer[128];
    std::snprintf(buffer, sizeof(buffer), "%-34s %s\n", label.c_str(), value.c_str());
    return buffer;
}

std::string SummaryJson(const std::optional<DistanceSummary>& s) {
    if (!s) return "null";
    return "{\"count\": " + std::to_string(s->count) +
           ", \"fraction_within\": " + JsonNumber(s->fraction_within) +
           ", \"mean_m\": " + JsonNumber(s->mean_m) + ", \"median_m\": " + JsonNumber(s->median_m) + "}";
}

std::string SummaryRows(const std::string& name, const std::optional<DistanceSummary>& s,
                        double l_e) {
    if (!s) return "";
    char within[64];
    std::snprintf(within, sizeof(within), "%s: fraction d <= %g m", name.c_str(), l_e);
    return Row(within, Percent(s->fraction_within) + " of " + std::to_string(s->count)) +
           Row(name + ": mean / median d", Metres(s->mean_m) + " / " + Metres(s->median_m));
}

/// The counts and scores of one selection; `moving` adds its standing exclusions.
std::string SelectionTable(const SelectionScore& score, bool moving) {
    const GtSelection& s = score.selection;
    std::string t = Row("ground-truth rows", std::to_string(s.num_rows) + " (" +
                                                 std::to_string(s.points.size()) + " counted)");
    t += Row("excluded: out of FOV", std::to_string(s.out_of_fov));
    t += Row("excluded: too far", std::to_string(s.too_far));
    t += Row("excluded: occluded", std::to_string(s.occluded));
    if (moving) t += Row("excluded: standing", std::to_string(s.standing));
    t += Row("excluded: no true pose", std::to_string(s.no_pose));
    t += Row("hypotheses ignored (near excluded only)", std::to_string(score.ignored_hypotheses));
    t += MotResultTable(score.mot, "m");
    return t + Row("velocity RMSE (" + std::to_string(score.velocity.num_matches) + " matches)",
                   Metres(score.velocity.rmse_mps, "m/s"));
}

/// "mot", "gt_rows", "excluded" and "ignored_hypotheses" of one selection (no braces);
/// `moving` adds "standing" to "excluded".
std::string SelectionJson(const SelectionScore& score, bool moving) {
    std::string mot = MotResultJson(score.mot);
    mot.erase(mot.find_last_not_of("\n") + 1);
    const GtSelection& s = score.selection;
    return "\"mot\": " + mot + ",\n\"gt_rows\": " + std::to_string(s.num_rows) +
           ",\n\"excluded\": {\"out_of_fov\": " + std::to_string(s.out_of_fov) +
           ", \"too_far\": " + std::to_string(s.too_far) +
           ", \"occluded\": " + std::to_string(s.occluded) +
           ", \"no_pose\": " + std::to_string(s.no_pose) +
           (moving ? ", \"standing\": " + std::to_string(s.standing) : "") +
           "},\n\"ignored_hypotheses\": " + std::to_string(score.ignored_hypotheses);
}

}  // namespace

std::string RunEvaluationTable(const RunEvaluation& e) {
    char rule[160];
    std::snprintf(rule, sizeof(rule), "in FOV, depth <= %g m, visible >= %g",
                  e.selection_config.max_depth_m, e.selection_config.min_visible_fraction);
    std::string t = "CLEAR MOT of dynamic/person tracks, match <= 0.4 m\n";
    t += Row("ground-truth rule", rule);
    t += Row("run's world frame", e.aligned_to_truth
                                      ? "its stereo odometry's, first pose put on the true one"
                                      : "the dataset's");
    t += "\nall agents (every agent of gt/objects.csv)\n" + SelectionTable(e.all_agents, false);
    char moving[160];
    std::snprintf(moving, sizeof(moving),
                  "\nmoving agents (speed > %g m/s, or within tau = %g s after)\n",
                  e.selection_config.min_speed_mps, e.standing_hold_s);
    t += moving + SelectionTable(e.moving_agents, true) + "\n";
    if (!e.cloud_note.empty()) return t + "point clouds: " + e.cloud_note + "\n";
    t += Row("clouds", std::to_string(e.num_cloud_files) + " files, " +
                           std::to_string(e.num_static_points) + " static points");
    t += SummaryRows("static precision", e.static_precision, e.inlier_distance_m);
    if (e.camera_vs_map) {
        t +=
            SummaryRows("accuracy (camera -> map)", e.camera_vs_map->accuracy, e.inlier_distance_m);
        t += SummaryRows("completeness (map -> camera)", e.camera_vs_map->completeness,
                         e.inlier_distance_m);
    }
    return t;
}

std::string RunEvaluationJson(const RunEvaluation& e) {
    const SelectionScore& all = e.all_agents;
    std::string j = "{\n" + SelectionJson(all, false) + ",\n";
    j += std::string("\"aligned_to_truth\": ") + (e.aligned_to_truth ? "true" : "false") + ",\n";
    j += "\"max_depth_m\": " + JsonNumber(e.selection_config.max_depth_m) +
         ",\n\"min_visible_fraction\": " + JsonNumber(e.selection_config.min_visible_fraction) + ",\n";
    j += "\"velocity_rmse_mps\": " + JsonNumber(all.velocity.rmse_mps) +
         ",\n\"velocity_matches\": " + std::to_string(all.velocity.num_matches) + ",\n";
    j += "\"inlier_distance_m\": " + JsonNumber(e.inlier_distance_m) +
         ",\n\"cloud_files\": " + std::to_string(e.num_cloud_files) + ",\n";
    j += "\"static_precision\": " +
         (e.static_precision ? JsonNumber(e.static_precision->fraction_within) : "null") + ",\n";
    j += "\"static\": " + SummaryJson(e.static_precision) + ",\n";
    const auto acc = e.camera_vs_map ? std::optional(e.camera_vs_map->accuracy) : std::nullopt;
    const auto com = e.camera_vs_map ? std::optional(e.camera_vs_map->completeness) : std::nullopt;
    j += "\"accuracy\": " + SummaryJson(acc) + ",\n\"completeness\": " + SummaryJson(com) + ",\n";
    const SelectionScore& m = e.moving_agents;
    j += "\"moving\": {\n" + SelectionJson(m, true) + ",\n\"velocity_rmse_mps\": " +
         JsonNumber(m.velocity.rmse_mps) +
         ",\n\"velocity_matches\": " + std::to_string(m.velocity.num_matches) +
         ",\n\"min_speed_mps\": " + JsonNumber(e.selection_config.min_speed_mps) +
         ",\n\"hold_s\": " + JsonNumber(e.standing_hold_s) + "}\n}\n";
    return j;
}

void WriteHistogramCsv(const std::string& path, const Histogram& h) {
    std::ostringstream out;
    long long total = h.underflow + h.overflow;
    for (const int c : h.counts) total += c;
    const auto fraction = [&](int c) {
        return JsonNumber(total > 0 ? std::optional(double(c) / total) : std::nullopt);
    };
    out << "bin_min_m,bin_max_m,count,fraction\n";
    for (size_t i = 0; i < h.counts.size(); ++i)
        out << ShortestText(h.edges_m[i]) << ',' << ShortestText(h.edges_m[i + 1]) << ',' << h.counts[i] << ','
            << fraction(h.counts[i]) << '\n';
    out << ShortestText(h.edges_m.back()) << ",inf," << h.overflow << ',' << fraction(h.overflow) << '\n';
    WriteFile(path, out.str());
}

cv::Mat PlotHistogram(const Histogram& h, const std::string& title, double marker_m) {
    const int width = 640, height = 400, left = 60, right = 20, top = 40, bottom = 50;
    cv::Mat plot(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
    long long total = h.underflow + h.overflow;
    for (const int c : h.counts) total += c;
    const double max_fraction =
        total > 0
            ? std::max(1e-9, double(*std::max_element(h.counts.begin(), h.counts.end())) / total)
            : 1.0;
    const double x0 = h.edges_m.front(), x1 = h.edges_m.back();
    const auto px = [&](double x) {
        return left + int((x - x0) / (x1 - x0) * (width - left - right));
    };
    const auto py = [&](double f) {
        return height - bottom - int(f / max_fraction * (height - top - bottom));
    };
    for (size_t i = 0; i < h.counts.size() && total > 0; ++i)
        cv::rectangle(plot, cv::Point(px(h.edges_m[i]), py(double(h.counts[i]) / total)),
                      cv::Point(px(h.edges_m[i + 1]) - 1, py(0.0)), cv::Scalar(40, 40, 220),
                      cv::FILLED);
    cv::line(plot, {left, py(0.0)}, {width - right, py(0.0)}, cv::Scalar(0, 0, 0));
    cv::line(plot, {left, py(0.0)}, {left, top}, cv::Scalar(0, 0, 0));
    if (marker_m >= x0 && marker_m <= x1)
        cv::line(plot, {px(marker_m), top}, {px(marker_m), py(0.0)}, cv::Scalar(0, 140, 0), 2);
    const auto text = [&](const std::string& s, cv::Point at) {
        cv::putText(plot, s, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
                    cv::LINE_AA);
    };
    char label[64];
    for (int k = 0; k <= 4; ++k) {
        std::snprintf(label, sizeof(label), "%.2f", x0 + k * (x1 - x0) / 4);
        text(label, {px(x0 + k * (x1 - x0) / 4) - 15, height - bottom + 18});
        std::snprintf(label, sizeof(label), "%.2f", k * max_fraction / 4);
        text(label, {5, py(k * max_fraction / 4) + 5});
    }
    std::snprintf(label, sizeof(label), "d [m]   (line: l_e = %.2f m; beyond %.2f m: %d)", marker_m,
                  x1, h.overflow);
    text(label, {left, height - 12});
    text(title, {left, 25});
    return plot;
}

std::string DisparityTable(const DisparityMetrics& m) {
    return Row("valid ground-truth pixels", std::to_string(m.num_gt_valid)) +
           Row("density (estimated / valid GT)", Percent(m.density)) +
           Row("bad1 (|error| > 1 px)", Percent(m.bad1)) +
           Row("bad2 (|error| > 2 px)", Percent(m.bad2)) +
           Row("bad3 (|error| > 3 px)", Percent(m.bad3)) +
           Row("mean absolute error", Metres(m.mae_px, "px"));
}

std::string DisparityJson(const DisparityMetrics& m) {
    return "{\"num_gt_valid\": " + std::to_string(m.num_gt_valid) +
           ", \"num_estimated\": " + std::to_string(m.num_estimated) +
           ", \"bad1\": " + JsonNumber(m.bad1) + ", \"bad2\": " + JsonNumber(m.bad2) +
           ", \"bad3\": " + JsonNumber(m.bad3) + ", \"mae_px\": " + JsonNumber(m.mae_px) +
           ", \"density\": " + JsonNumber(m.density) + "}\n";
}

std::string TrajectoryTable(const TrajectoryEvaluation& e) {
    const AteResult& a = e.ate;
    const RpeResult& r = e.rpe;
    char buffer[160];
    std::snprintf(buffer, sizeof(buffer), "%.4f m, %.2f deg", e.path.length_m, e.path.rotation_deg);
    std::string t = Row("matched poses", std::to_string(e.num_matched) + " (" +
                                             std::to_string(e.num_unmatched) + " unmatched)") +
                    Row("ground-truth path", buffer);
    std::snprintf(buffer, sizeof(buffer), "%.4f / %.4f / %.4f / %.4f m", a.rmse_m, a.mean_m,
                  a.median_m, a.max_m);
    t += Row("ATE rmse / mean / median / max", buffer);
    t += Row("ATE rmse / path length",
             e.ate_percent_of_path ? Percent(*e.ate_percent_of_path / 100.0) : "n/a");
    std::snprintf(buffer, sizeof(buffer), "%d over %g s", r.num_pairs, r.delta_s);
    t += Row("RPE pairs", buffer);
    t += Row("RPE translation", Metres(r.trans_rmse_m) + " rmse, " +
                                    (r.trans_percent ? Percent(*r.trans_percent / 100.0) : "n/a") +
                                    " of the distance travelled");
    std::snprintf(buffer, sizeof(buffer), "%.4f deg/s rmse", r.rot_rmse_deg_per_s);
    return t + Row("RPE rotation", buffer);
}

std::string TrajectoryJson(const TrajectoryEvaluation& e) {
    const auto field = [](const char* key, const std::string& value) {
        return "\"" + std::string(key) + "\": " + value;
    };
    const std::vector<std::string> fields = {
        field("matched", std::to_string(e.num_matched)),
        field("unmatched", std::to_string(e.num_unmatched)),
        field("path_length_m", JsonNumber(e.path.length_m)),
        field("rotation_deg", JsonNumber(e.path.rotation_deg)),
        field("ate_rmse_m", JsonNumber(e.ate.rmse_m)),
        field("ate_mean_m", JsonNumber(e.ate.mean_m)),
        field("ate_median_m", JsonNumber(e.ate.median_m)),
        field("ate_max_m", JsonNumber(e.ate.max_m)),
        field("ate_percent_of_path", JsonNumber(e.ate_percent_of_path)),
        field("rpe_delta_s", JsonNumber(e.rpe.delta_s)),
        field("rpe_pairs", std::to_string(e.rpe.num_pairs)),
        field("rpe_trans_rmse_m", JsonNumber(e.rpe.trans_rmse_m)),
        field("rpe_trans_percent", JsonNumber(e.rpe.trans_percent)),
        field("rpe_rot_deg_per_s", JsonNumber(e.rpe.rot_rmse_deg_per_s))};
    std::string j = "{";
    for (size_t i = 0; i < fields.size(); ++i) j += (i ? ",\n " : "") + fields[i];
    return j + "}\n";
}

}  // namespace dynobs
