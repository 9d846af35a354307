#include "bench_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "args.hpp"
#include "bench_timing.hpp"
#include "front_end.hpp"
#include "dynobs/config/config_yaml.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/ply_reader.hpp"
#include "dynobs/io/poses.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs/report/eval_io.hpp"
#include "dynobs/report/run_dataset.hpp"
#include "dynobs/report/run_evaluator.hpp"
#include "dynobs/report/suite_report.hpp"
#include "dynobs/sim_io/scenario_yaml.hpp"
#include "dynobs/sim_io/sim_writer.hpp"
#include "dynobs/viz/track_plot.hpp"

namespace dynobs::cli {
namespace {

namespace fs = std::filesystem;

/// Renders `scenario` into `dataset` unless a rendering of the same YAML text is there: the
/// YAML is kept as dataset/scenario.yaml to tell.
void EnsureRendered(const fs::path& scenario, const fs::path& dataset) {
    const std::string yaml = ReadFile(scenario.string());
    const fs::path stamp = dataset / "scenario.yaml";
    if (fs::is_regular_file(stamp) && fs::is_regular_file(dataset / "gt" / "objects.csv") &&
        ReadFile(stamp.string()) == yaml)
        return;
    fs::remove_all(dataset);
    const Scenario s = ParseScenario(yaml, scenario.string());
    const sim::Simulator sim(s.scene, s.seed, s.render);
    const double hz = WriteSimulation(sim, dataset.string(), s.writer, [](int, int) {});
    WriteFile(stamp.string(), yaml);
    std::fprintf(stderr, "bench: rendered %s, %d frames at %.1f frames/s\n", s.name.c_str(),
                 sim.num_frames(), hz);
}

/// The base config with the simulated detector (the dataset's detections.csv) on or off, or
/// as the config has it (nullopt).
PipelineConfig VariantConfig(PipelineConfig config, std::optional<bool> detector,
                             const fs::path& dataset) {
    if (!detector) return config;
    config.detect_people = *detector;
    if (*detector) {
        const fs::path detections = dataset / "detections.csv";
        if (!fs::is_regular_file(detections))
            throw InputError(detections.string() +
                             ": missing (the scenario's writer must write detections)");
        config.people_detector.backend = "file";
        config.people_detector.model = detections.string();
    }
    return config;
}

/// The Fig. 7 plot of a scored run: counted ground truth, moving tracks, camera path, map.
cv::Mat PlotRun(const std::string& name, const fs::path& dataset, const fs::path& run,
                const RunEvaluation& e) {
    TrackPlotInput in;
    in.title = name;
    in.ground_truth = e.selection.points;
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

std::string CommandLine(int argc, char** argv) {
    std::string s = "dynobs";
    for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
    return s;
}

std::vector<std::string> ScenarioFiles(const std::string& suite_dir) {
    if (!fs::is_directory(suite_dir)) throw InputError(suite_dir + ": not a folder");
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(suite_dir))
        if (entry.is_regular_file() && entry.path().extension() == ".yaml")
            files.push_back(entry.path().string());
    if (files.empty()) throw InputError(suite_dir + ": no scenario files (*.yaml)");
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

int BenchCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, {"out", "data", "config", "detector", "max-frames"},
                            {"json", "timing"});
    if (args.positional.size() != 1) throw UsageError("expects one SUITE_DIR folder of scenarios");
    if (!args.options.count("out")) throw UsageError("needs --out DIR");
    const fs::path out = args.options.at("out");
    const fs::path data = args.Get("data", (out / "data").string());
    const std::string detector = args.Get("detector", args.Has("timing") ? "off" : "both");
    if (detector != "on" && detector != "off" && detector != "both" && detector != "config")
        throw UsageError("--detector expects on, off, both or config, got '" + detector + "'");
    const PipelineConfig base = args.options.count("config")
                                    ? LoadConfig(args.options.at("config"))
                                    : PipelineConfig{};
    UseProcessThreads(base);
    const int max_frames = args.GetInt("max-frames", 1 << 30, 1);
    const std::vector<std::string> scenarios = ScenarioFiles(args.positional[0]);
    fs::create_directories(out / "plots");
    for (const std::string& file : scenarios)
        EnsureRendered(file, data / fs::path(file).stem());

    // Label, and the simulated detector on / off (nullopt: as the config says).
    std::vector<std::pair<std::string, std::optional<bool>>> variants;
    if (detector == "config") variants.push_back({"as configured", std::nullopt});
    if (detector == "on" || detector == "both") variants.push_back({"detector on", true});
    if (detector == "off" || detector == "both") variants.push_back({"detector off", false});
    if (args.Has("timing")) {
        if (variants.size() != 1) throw UsageError("--timing takes --detector on, off or config");
        std::vector<TimingJob> jobs;
        for (const std::string& file : scenarios) {
            const fs::path dataset = data / fs::path(file).stem();
            jobs.push_back({fs::path(file).stem().string(), dataset.string(),
                            VariantConfig(base, variants[0].second, dataset)});
        }
        return BenchTiming(jobs, max_frames, out.string(), args.Has("json"));
    }
    std::vector<SuiteVariant> report;
    for (const auto& [label, on] : variants) {
        SuiteVariant& v = report.emplace_back();
        v.label = label;
        for (const std::string& file : scenarios) {
            const std::string name = fs::path(file).stem().string();
            const fs::path dataset = data / name;
            const fs::path run =
                dataset / (!on ? "run_as_configured" : *on ? "run_detector_on" : "run_detector_off");
            RecorderOptions options;
            options.out_dir = run.string();
            options.grid_every = 0;
            options.pictures_every = 0;
            options.ply_every = 10;
            std::fprintf(stderr, "bench: %s, %s\n", name.c_str(), label.c_str());
            ScenarioResult& r = v.scenarios.emplace_back();
            r.name = name;
            r.run = RunDataset(dataset.string(), VariantConfig(base, on, dataset), options,
                               DatasetOptions{}, max_frames);
            r.eval = EvaluateRunFolder(dataset.string(), run.string(), GtSelectionConfig{});
            if (report.size() == 1) {
                r.plot = "plots/" + name + ".png";
                const std::string png = (out / r.plot).string();
                if (!cv::imwrite(png, PlotRun(name, dataset, run, r.eval)))
                    throw InputError(png + ": cannot be written");
            }
        }
    }
    const SuiteReportHeader header{CommandLine(argc, argv), Machine(), Today()};
    WriteFile((out / "RESULTS.md").string(), SuiteResultsMarkdown(report, header));
    const std::string json = SuiteResultsJson(report);
    WriteFile((out / "results.json").string(), json);
    if (args.Has("json")) {
        std::fputs(json.c_str(), stdout);
    } else {
        for (const SuiteVariant& v : report)
            std::printf("%s: %s\n", v.label.c_str(), SuiteTotalLine(SuiteTotalOf(v.scenarios)).c_str());
        std::printf("report: %s\n", (out / "RESULTS.md").c_str());
    }
    return 0;
}

}  // namespace dynobs::cli
