/// Issue 13: dynobs's stereo odometry side by side with OpenCV contrib's RGB-D odometries
/// (cv::rgbd::RgbdOdometry, FastICPOdometry, RgbdICPOdometry) on the same frames and the same
/// SGBM + WLS disparity, each started at the true first pose and scored with EvaluateTrajectory
/// against the dataset's gt/poses_gt.txt. Usage:
///   dynobs_odometry_comparison DATASET... [--max-frames N]
/// Prints one Markdown table per method and a summary table to stdout.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "dynobs/core/input_health.hpp"
#include "dynobs/core/stereo.hpp"
#include "dynobs/eval/trajectory_metrics.hpp"
#include "dynobs/io/dataset.hpp"
#include "dynobs/io/poses.hpp"
#include "odometry_methods.hpp"

namespace dynobs::bench {
namespace {

struct Options {
    std::vector<std::string> datasets;
    size_t max_frames{0};  ///< 0: all
};

/// One method on one dataset.
struct MethodResult {
    std::string method, scenario;
    int frames{0}, failed{0};
    /// The ground truth moves between two of the frames beyond what a robot can (IsPoseJump):
    /// no frame-to-frame odometry can follow it (12_static_only turns 90 deg in one frame).
    bool truth_jumps{false};
    std::vector<double> ms;  ///< per frame, without the shared SGBM
    std::optional<TrajectoryEvaluation> eval;
    std::string error;  ///< why there is no evaluation
};

/// One method's run: its poses in its odometry frame, failures and times.
struct MethodRun {
    std::unique_ptr<OdometryMethod> method;
    PoseTrack T_odom_camera;
    MethodResult result;
};

template <typename F>
double TimeMs(F&& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

double Median(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

std::string Basename(std::string path) {
    while (path.size() > 1 && path.back() == '/') path.pop_back();
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// The track moved so that its first pose is the ground truth's at that time: S P_i with
/// S = Q(t_0) P_0^-1.
PoseTrack StartAtTruth(const PoseTrack& T_odom_camera, const PoseTrack& gt) {
    PoseTrack out;
    if (T_odom_camera.poses.empty()) return out;
    const StampedPose& first = T_odom_camera.poses.front();
    const auto truth = PoseAt(gt, first.time_s, TrajectoryEvalConfig{}.max_dt_s);
    if (!truth) throw std::invalid_argument("no ground truth at the first estimated pose");
    const Eigen::Isometry3d S = *truth * first.pose.inverse();
    for (const StampedPose& p : T_odom_camera.poses) out.poses.push_back({p.time_s, S * p.pose});
    return out;
}

bool TruthJumps(const PoseTrack& gt, const StereoDataset& dataset, size_t n) {
    const TrajectoryEvalConfig c;
    for (size_t i = 1; i < n; ++i) {
        const auto a = PoseAt(gt, dataset.time_s(i - 1), c.max_dt_s, c.max_gt_gap_s);
        const auto b = PoseAt(gt, dataset.time_s(i), c.max_dt_s, c.max_gt_gap_s);
        if (a && b &&
            IsPoseJump(*a, *b, dataset.time_s(i) - dataset.time_s(i - 1),
                       PipelineConfig{}.input_health))
            return true;
    }
    return false;
}

void Evaluate(const PoseTrack& gt, MethodRun& run) {
    try {
        run.result.eval =
            EvaluateTrajectory(gt, StartAtTruth(run.T_odom_camera, gt), TrajectoryEvalConfig{});
    } catch (const std::invalid_argument& e) {
        run.result.error = e.what();
    }
}

/// One frame through every method, each timed; making the RGB-D images counts for each
/// method that reads them.
void StepAll(OdometryInput& in, std::vector<MethodRun>& runs) {
    const double images_ms = TimeMs([&] { MakeRgbdImages(in); });
    for (MethodRun& run : runs) {
        OdometryStep step;
        const double ms = TimeMs([&] { step = run.method->Step(in); });
        run.result.ms.push_back(ms + (run.method->uses_rgbd_images() ? images_ms : 0.0));
        run.result.failed += step.failed ? 1 : 0;
        if (step.T_odom_camera)
            run.T_odom_camera.poses.push_back({in.frame->time_s, *step.T_odom_camera});
    }
}

std::vector<MethodResult> RunDataset(const std::string& dir, const Options& options) {
    const StereoDataset dataset = StereoDataset::Open(dir);
    const PoseTrack gt = LoadPoses(dir + "/gt/poses_gt.txt");
    SgbmDisparity sgbm(PipelineConfig{}.stereo);
    OdometryInput in;
    in.camera_d = sgbm.CameraAt(dataset.camera());
    std::vector<MethodRun> runs;
    runs.push_back({MakeDynobsOdometry(), {}, {}});
    for (const RgbdKind k : {RgbdKind::kRgbd, RgbdKind::kFastIcp, RgbdKind::kRgbdIcp})
        runs.push_back({MakeOpenCvOdometry(k, in.camera_d), {}, {}});
    const size_t n =
        options.max_frames > 0 ? std::min(options.max_frames, dataset.size()) : dataset.size();
    for (size_t i = 0; i < n; ++i) {
        const StereoFrame frame = dataset.Frame(i);
        const DisparityImage disparity = sgbm.Compute(frame.left, frame.right);  // not timed
        in.frame = &frame;
        in.disparity = &disparity;
        StepAll(in, runs);
    }
    const bool truth_jumps = TruthJumps(gt, dataset, n);
    std::vector<MethodResult> out;
    for (MethodRun& run : runs) {
        run.result.truth_jumps = truth_jumps;
        run.result.method = run.method->name();
        run.result.scenario = Basename(dir);
        run.result.frames = static_cast<int>(n);
        Evaluate(gt, run);
        out.push_back(std::move(run.result));
    }
    return out;
}

std::string Fixed(double v, int digits) {
    if (!std::isfinite(v)) return "n/a";
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
    return buf;
}

constexpr const char* kHeader =
    "| scenario | path [m] | turn [deg] | ATE RMSE [m] | ATE % of path | RPE rot [deg/s] | "
    "RPE trans [%] | failed frames | scored poses | median ms |\n"
    "|---|---|---|---|---|---|---|---|---|---|\n";

void PrintRow(const MethodResult& r) {
    const auto& e = r.eval;
    std::cout << "| " << r.scenario << (r.truth_jumps ? " (truth jumps)" : "") << " | "
              << (e ? Fixed(e->path.length_m, 2) : "n/a") << " | "
              << (e ? Fixed(e->path.rotation_deg, 0) : "n/a") << " | "
              << (e ? Fixed(e->ate.rmse_m, 3) : "n/a (" + r.error + ")") << " | "
              << (e ? Fixed(e->ate_percent_of_path.value_or(NAN), 2) : "n/a") << " | "
              << (e ? Fixed(e->rpe.rot_rmse_deg_per_s, 3) : "n/a") << " | "
              << (e ? Fixed(e->rpe.trans_percent.value_or(NAN), 2) : "n/a") << " | " << r.failed
              << " / " << r.frames << " | " << (e ? e->num_matched : 0) << " | "
              << Fixed(Median(r.ms), 1) << " |\n";
}

/// Totals over the scenarios: path summed; ATE and RPE rot pooled over all matched poses and
/// pairs (root of the weighted mean square); the percentages averaged over the scenarios.
struct Totals {
    double path_m{0}, turn_deg{0}, ate_sq{0}, rot_sq{0}, ate_pct{0}, trans_pct{0};
    int matched{0}, pairs{0}, n_ate_pct{0}, n_trans_pct{0}, failed{0}, frames{0};
    std::vector<double> ms;
};

Totals Sum(const std::vector<MethodResult>& results) {
    Totals t;
    for (const MethodResult& r : results) {
        t.failed += r.failed;
        t.frames += r.frames;
        t.ms.insert(t.ms.end(), r.ms.begin(), r.ms.end());
        if (!r.eval) continue;
        const TrajectoryEvaluation& e = *r.eval;
        t.path_m += e.path.length_m;
        t.turn_deg += e.path.rotation_deg;
        t.matched += e.num_matched;
        t.ate_sq += e.num_matched * e.ate.rmse_m * e.ate.rmse_m;
        t.pairs += e.rpe.num_pairs;
        t.rot_sq += e.rpe.num_pairs * e.rpe.rot_rmse_deg_per_s * e.rpe.rot_rmse_deg_per_s;
        if (e.ate_percent_of_path) t.ate_pct += *e.ate_percent_of_path, ++t.n_ate_pct;
        if (e.rpe.trans_percent) t.trans_pct += *e.rpe.trans_percent, ++t.n_trans_pct;
    }
    return t;
}

std::string TotalCells(const Totals& t) {
    return Fixed(std::sqrt(t.ate_sq / t.matched), 3) + " | " + Fixed(t.ate_pct / t.n_ate_pct, 2) +
           " | " + Fixed(std::sqrt(t.rot_sq / t.pairs), 3) + " | " +
           Fixed(t.trans_pct / t.n_trans_pct, 2) + " | " + std::to_string(t.failed) + " / " +
           std::to_string(t.frames) + " | " + std::to_string(t.matched) + " | " +
           Fixed(Median(t.ms), 1);
}

void PrintSummary(const std::string& title, const std::vector<std::vector<MethodResult>>& by_method,
                  bool skip_jumps) {
    std::cout << "\n### Summary, " << title << "\n\n| method | ATE RMSE [m] | ATE % of path | "
              << "RPE rot [deg/s] | RPE trans [%] | failed frames | scored poses | median ms |\n"
              << "|---|---|---|---|---|---|---|---|\n";
    for (const std::vector<MethodResult>& results : by_method) {
        std::vector<MethodResult> kept;
        for (const MethodResult& r : results)
            if (!(skip_jumps && r.truth_jumps)) kept.push_back(r);
        std::cout << "| " << results.front().method << " | " << TotalCells(Sum(kept)) << " |\n";
    }
}

void PrintTables(const std::vector<std::vector<MethodResult>>& by_method) {
    for (size_t m = 0; m < by_method.size(); ++m) {
        std::cout << "\n### " << by_method[m].front().method << "\n\n" << kHeader;
        for (const MethodResult& r : by_method[m]) PrintRow(r);
        const Totals t = Sum(by_method[m]);
        std::cout << "| **all** | " << Fixed(t.path_m, 2) << " | " << Fixed(t.turn_deg, 0) << " | "
                  << TotalCells(t) << " |\n";
    }
    std::cout
        << "\nall: path and turn summed; ATE RMSE and RPE rot pooled over every pose and "
           "pair; the percentages are means over the scenarios; median ms over every frame.\n";
    PrintSummary("all scenarios", by_method, false);
    PrintSummary("without the scenarios whose ground truth jumps", by_method, true);
}

Options Parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--max-frames" && i + 1 < argc) {
            o.max_frames = static_cast<size_t>(std::stoul(argv[++i]));
        } else if (a.rfind("--", 0) == 0) {
            throw std::invalid_argument("unknown option " + a);
        } else {
            o.datasets.push_back(a);
        }
    }
    if (o.datasets.empty()) throw std::invalid_argument("no DATASET given");
    return o;
}

int Main(int argc, char** argv) {
    const Options options = Parse(argc, argv);
    cv::setNumThreads(PipelineConfig{}.num_threads);  // as the CLI does
    std::vector<std::vector<MethodResult>> by_method;
    for (const std::string& dir : options.datasets) {
        std::cerr << "running " << dir << "\n";
        const std::vector<MethodResult> results = RunDataset(dir, options);
        if (by_method.empty()) by_method.resize(results.size());
        for (size_t m = 0; m < results.size(); ++m) by_method[m].push_back(results[m]);
    }
    std::cout << "frames per dataset: "
              << (options.max_frames ? std::to_string(options.max_frames) : "all")
              << "; OpenCV threads: " << cv::getNumThreads() << "\n";
    PrintTables(by_method);
    return 0;
}

}  // namespace
}  // namespace dynobs::bench

int main(int argc, char** argv) {
    try {
        return dynobs::bench::Main(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "dynobs_odometry_comparison: " << e.what() << "\n"
                  << "usage: dynobs_odometry_comparison DATASET... [--max-frames N]\n";
        return 2;
    }
}
