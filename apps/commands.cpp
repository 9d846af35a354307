#include "commands.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "args.hpp"
#include "bag_io.hpp"
#include "command_specs.hpp"
#include "demo_scenario.hpp"
#include "dynobs/config/config_yaml.hpp"
#include "dynobs/io/dataset.hpp"
#include "dynobs/io/output_folder.hpp"
#include "dynobs/report/run_dataset.hpp"
#include "dynobs/report/run_recorder.hpp"
#include "dynobs/sim_io/scenario_yaml.hpp"
#include "dynobs/sim_io/sim_writer.hpp"
#include "foxglove_live.hpp"
#include "front_end.hpp"
#include "mcap_input.hpp"
#include "mcap_output.hpp"

namespace dynobs::cli {

namespace {

/// The --config file's config (the defaults without one), with its thread count applied to the
/// process.
PipelineConfig ConfigFrom(const Args& args) {
    const PipelineConfig config = args.options.count("config")
                                      ? LoadConfig(args.options.at("config"))
                                      : PipelineConfig{};
    UseProcessThreads(config);
    return config;
}

RecorderOptions RecorderFrom(const Args& args) {
    RecorderOptions o;
    o.grid_every = args.GetInt("grid-every", o.grid_every, 0);
    o.pictures_every = args.GetInt("pictures-every", o.pictures_every, 0);
    o.ply_every = args.GetInt("ply-every", o.ply_every, 0);
    o.video = args.Has("video");
    return o;
}

/// How an output folder is claimed for `writer`: --force moves a foreign one aside; the
/// entries `replaces` of an earlier output are removed.
OutputFolderOptions OutFolder(const Args& args, const char* writer,
                              const std::vector<std::string>& replaces = {}) {
    return {writer, args.Has("force"), replaces};
}

/// Runs the recording into `out` (and `observer`) within `limits` or until SIGINT/SIGTERM;
/// prints the summary and returns the exit code (128 + the signal when one stopped the run).
int RunAndReport(FrameStream& stream, const PipelineConfig& config, const OutputFolder& out,
                 const Args& args, const RunLimits& limits, const ResultObserver& observer = {}) {
    const RunSummary summary = RunStream(stream, config, out, RecorderFrom(args), limits, observer);
    std::fputs(FormatSummary(summary).c_str(), stdout);
    if (summary.stop_signal != 0)
        std::fprintf(stderr, "dynobs: stopped by signal %d after %d frames; the summary is %s\n",
                     summary.stop_signal, summary.num_frames,
                     (std::filesystem::path(out.path()) / "summary.json").c_str());
    return ExitCodeOfStop(summary.stop_signal);
}

/// The recording of `dynobs run`: a ROS 2 recording (mcap_input.hpp), a bag (bag_io.hpp), or a
/// dataset folder, which refuses the options of a bag.
std::unique_ptr<FrameStream> OpenRecording(const Args& args) {
    const std::string& path = args.positional[0];
    if (IsMcapPath(path)) return OpenMcapStream(path, args);
    RefuseMcapOptions(args, path);
    if (IsBagPath(path)) return OpenBagStream(path, args);
    for (const std::string& name : BagInputOptions())
        if (args.Has(name) || args.options.count(name))
            throw UsageError("--" + name + " is an option of a bag input, and " + path +
                             " is a dataset folder");
    DatasetOptions options;
    options.skip_frames_without_pose = args.Has("skip-missing-poses");
    return std::make_unique<DatasetStream>(path, options);
}

/// --realtime: holds each result until the wall clock has advanced as far as the frame times
/// since the first frame, so that the run (and a live view of it) keeps the recording's rate. A
/// gap of over a second (a pause in the recording, a frame time going back) is not waited out:
/// the clock starts again from that frame.
ResultObserver PaceToFrameTimes() {
    using Clock = std::chrono::steady_clock;
    struct Start {
        bool set{false};
        double time_s{0.0};
        Clock::time_point wall;
    };
    const auto start = std::make_shared<Start>();
    return [start](const StereoFrame&, const FrameResult& result, const CostGrid&) {
        const Clock::time_point now = Clock::now();
        const auto due = start->wall + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(result.time_s -
                                                                         start->time_s));
        if (!start->set || due < now - std::chrono::seconds(1) ||
            due > now + std::chrono::seconds(1)) {
            *start = {true, result.time_s, now};
            return;
        }
        std::this_thread::sleep_until(due);
    };
}

}  // namespace

int RunCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, RunSpec());
    args.RequirePositional(1, "one DATASET folder, RECORDING.bag, RECORDING.mcap or ROSBAG2 folder");
    const PipelineConfig config = ConfigFrom(args);
    RunLimits limits{args.GetInt("max-frames", 1 << 30, 1), &StopOnInterrupt()};
    limits.loops = args.GetInt("loop", 1, 1);
    const std::unique_ptr<FrameStream> stream = OpenRecording(args);
    const OutputFolder out(args.Get("out", kRunDefaultOut), OutFolder(args, "dynobs run"));
    ReportMovedAside(out, "dynobs run");
    std::unique_ptr<ResultsBagOutput> bag;
    if (args.options.count("out-bag"))
        bag = std::make_unique<ResultsBagOutput>(args.options.at("out-bag"), *stream, config,
                                                 args.Has("force"));
    ResultsMcapOutput mcap(args, *stream, config);  // --out-mcap, --out-foxglove
    FoxgloveLiveOutput live(args, *stream, config);  // --foxglove
    const ResultObserver outputs =
        Chain(Chain(bag ? bag->Observer() : ResultObserver{}, mcap.Observer()), live.Observer());
    const int code = RunAndReport(*stream, config, out, args, limits,
                                  Chain(outputs, args.Has("realtime") ? PaceToFrameTimes()
                                                                      : ResultObserver{}));
    if (const std::string pass = PassSummary(*stream) + McapPassSummary(*stream); !pass.empty())
        std::fprintf(stderr, "dynobs run: %s\n", pass.c_str());
    if (bag) std::printf("results bag %s\n", bag->Close().c_str());
    std::fputs(mcap.Close().c_str(), stdout);
    std::fputs(live.Close().c_str(), stdout);
    return code;
}

int DemoCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, DemoSpec());
    args.RequirePositional(0, "no positional arguments");
    const PipelineConfig config = ConfigFrom(args);
    const OutputFolder out(args.Get("out", kDemoDefaultOut), OutFolder(args, "dynobs demo"));
    ReportMovedAside(out, "dynobs demo");
    // An earlier demo's dataset is replaced; anything else there is refused or moved aside.
    const OutputFolder dataset(
        (std::filesystem::path(out.path()) / "dataset").string(),
        OutFolder(args, "dynobs demo (the rendered dataset)", SimulationEntries()));
    ReportMovedAside(dataset, "dynobs demo");
    const std::string& dataset_dir = dataset.path();
    Scenario scenario = ParseScenario(kDemoScenarioYaml, kDemoScenarioSource);
    if (args.options.count("seed"))
        scenario.seed = static_cast<std::uint64_t>(args.GetInt("seed", 1, 0));
    const sim::Simulator sim(scenario.scene, scenario.seed, scenario.render);
    ProgressBar bar("render", sim.num_frames());
    const auto start = std::chrono::steady_clock::now();
    const double render_hz = WriteSimulation(sim, dataset_dir, scenario.writer, [&](int done, int) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        bar.Update(done, done / std::max(s, 1e-9));
    });
    std::printf("rendered the built-in scenario %s: %d stereo frames at %.1f frames/s into %s\n",
                scenario.name.c_str(), sim.num_frames(), render_hz, dataset_dir.c_str());
    DatasetStream stream(dataset_dir, DatasetOptions{});
    return RunAndReport(stream, config, out, args, RunLimits{1 << 30, &StopOnInterrupt()});
}

int ConfigCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, ConfigSpec());
    if (args.Has("dump")) {
        std::fputs(DumpConfig(PipelineConfig{}).c_str(), stdout);
    } else if (args.Has("reference")) {
        std::fputs(ConfigReferenceTable().c_str(), stdout);
    } else if (args.options.count("check")) {
        LoadConfig(args.options.at("check"));
        std::printf("%s: valid\n", args.options.at("check").c_str());
    } else {
        throw UsageError("expects --dump, --reference or --check FILE");
    }
    return 0;
}

}  // namespace dynobs::cli
