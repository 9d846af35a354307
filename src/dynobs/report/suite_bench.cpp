#include "dynobs/report/suite_bench.hpp"

#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/ply_reader.hpp"
#include "dynobs/io/poses.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs/report/eval_io.hpp"
#include "dynobs/report/run_dataset.hpp"
#include "dynobs/report/run_evaluator.hpp"
#include "dynobs/report/suite_markdown.hpp"
#include "dynobs/viz/track_plot.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;
using DisparityMemo = std::unordered_map<std::uint64_t, DisparityImage>;

/// A 64-bit FNV-1a style hash of an image's size, type and pixels (row by row, so any Mat),
/// eight bytes at a time.
std::uint64_t HashImage(const cv::Mat& image, std::uint64_t h) {
    const auto mix = [&h](std::uint64_t word) { h = (h ^ word) * 0x100000001b3ull; };
    mix(static_cast<std::uint64_t>(image.rows) << 32 | static_cast<std::uint32_t>(image.cols));
    mix(static_cast<std::uint64_t>(image.type()));
    const size_t row_bytes = static_cast<size_t>(image.cols) * image.elemSize();
    for (int r = 0; r < image.rows; ++r) {
        const unsigned char* row = image.ptr<unsigned char>(r);
        size_t i = 0;
        for (std::uint64_t word; i + 8 <= row_bytes; i += 8) {
            std::memcpy(&word, row + i, 8);
            mix(word);
        }
        for (; i < row_bytes; ++i) mix(row[i]);
    }
    return h;
}

/// The Fig. 7 plot of a scored run: counted ground truth, moving tracks, camera path, map.
cv::Mat PlotRun(const std::string& name, const fs::path& dataset, const fs::path& run,
                const RunEvaluation& e) {
    TrackPlotInput in;
    in.title = name;
    in.ground_truth = e.all_agents.selection.points;
    in.tracks = MovingTracks(LoadTrackRows((run / "tracks.csv").string()));
    for (const StampedPose& p : LoadPoses((dataset / "gt" / "poses_gt.txt").string()).poses)
        in.camera.push_back(p.pose.translation().head<2>());
    if (const fs::path map = dataset / "gt" / "static_map.ply"; fs::is_regular_file(map))
        in.static_map = ReadPly(map.string()).points;
    return PlotTracksTopDown(in);
}

std::string Today() {
    const std::time_t now = std::time(nullptr);
    char buffer[32];
    std::strftime(buffer, sizeof(buffer), "%Y-%m-%d", std::gmtime(&now));
    return buffer;
}

std::string Machine() {
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line, model = "unknown CPU";
    while (std::getline(cpuinfo, line))
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

/// One scenario in one variant: run, scored and, when `plot`, plotted into OUT_DIR/plots/.
ScenarioResult RunScenario(const fs::path& dataset, const BenchVariant& variant, bool plot,
                           const SuiteBenchOptions& o, const std::shared_ptr<DisparityMemo>& memo) {
    const std::string name = dataset.filename().string();
    const fs::path run = dataset / (std::string(!variant.detector  ? "run_as_configured"
                                                : *variant.detector ? "run_detector_on"
                                                                    : "run_detector_off") +
                                    (variant.odometry == "stereo" ? "_stereo_odometry" : ""));
    PipelineConfig config = VariantConfig(o.base, variant.detector, dataset.string());
    if (!variant.odometry.empty()) config.odometry.source = variant.odometry;
    // Inside the dataset's own (marked) folder: an earlier bench's run folder or a new one.
    const OutputFolder out(run.string(), {"dynobs bench", false, {}});
    RecorderOptions recorder;
    recorder.grid_every = 0;
    recorder.pictures_every = 0;
    recorder.ply_every = 10;
    std::fprintf(stderr, "bench: %s, %s\n", name.c_str(), variant.label.c_str());
    ScenarioResult r;
    r.name = name;
    r.run = RunDataset(dataset.string(), config, out, recorder, DatasetOptions{},
                       RunLimits{o.max_frames, nullptr},
                       memo ? std::make_unique<SharedDisparity>(
                                  memo, std::make_unique<SgbmDisparity>(config.stereo))
                            : nullptr);
    r.eval = EvaluateRunFolder(dataset.string(), run.string(), GtSelectionConfig{},
                               config.classification.tau_s);
    if (r.run.odometry.estimated)
        r.odometry = EvaluateTrajectory(LoadPoses((dataset / "gt" / "poses_gt.txt").string()),
                                        LoadPoses((run / "poses_estimated.txt").string()),
                                        TrajectoryEvalConfig{});
    if (plot) {
        r.plot = "plots/" + name + ".png";
        std::vector<unsigned char> bytes;
        const std::string png = (fs::path(o.out_dir) / r.plot).string();
        if (!cv::imencode(".png", PlotRun(name, dataset, run, r.eval), bytes))
            throw InputError(png + ": cannot be written");
        WriteFile(png, std::string(bytes.begin(), bytes.end()));
    }
    return r;
}

}  // namespace

PipelineConfig VariantConfig(PipelineConfig config, std::optional<bool> detector,
                             const std::string& dataset_dir) {
    if (!detector) return config;
    config.detect_people = *detector;
    if (*detector) {
        const fs::path detections = fs::path(dataset_dir) / "detections.csv";
        if (!fs::is_regular_file(detections))
            throw InputError(detections.string() +
                             ": missing (the scenario's writer must write detections)");
        config.people_detector.backend = "file";
        config.people_detector.model = detections.string();
    }
    return config;
}

SharedDisparity::SharedDisparity(std::shared_ptr<DisparityMemo> memo,
                                 std::unique_ptr<DisparitySource> source)
    : memo_(std::move(memo)), source_(std::move(source)) {}

DisparityImage SharedDisparity::Compute(const cv::Mat& left, const cv::Mat& right) {
    const std::uint64_t key = HashImage(right, HashImage(left, 0xcbf29ce484222325ull));
    if (const auto it = memo_->find(key); it != memo_->end()) return it->second;
    ++num_computed_;
    return memo_->emplace(key, source_->Compute(left, right)).first->second;
}

PinholeCamera SharedDisparity::CameraAt(const PinholeCamera& camera) const {
    return source_->CameraAt(camera);
}

std::vector<SuiteVariant> RunSuiteBench(const SuiteBenchOptions& o) {
    const fs::path out = o.out_dir;
    fs::create_directories(out / "plots");
    std::vector<SuiteVariant> report(o.variants.size());
    for (size_t k = 0; k < o.variants.size(); ++k) report[k].label = o.variants[k].label;
    // Scenario by scenario, so that a shared scenario's disparity maps are held for one only.
    for (const std::string& dataset : o.datasets) {
        const auto memo = o.share_stereo ? std::make_shared<DisparityMemo>() : nullptr;
        for (size_t k = 0; k < o.variants.size(); ++k)
            report[k].scenarios.push_back(RunScenario(dataset, o.variants[k], k == 0, o, memo));
    }
    const SuiteReportHeader header{o.command, Machine(), Today()};
    WriteFile((out / "RESULTS.md").string(), SuiteResultsMarkdown(report, header));
    WriteFile((out / "results.json").string(), SuiteResultsJson(report));
    return report;
}

}  // namespace dynobs
