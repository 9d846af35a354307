#include "commands.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include <unistd.h>

#include "args.hpp"
#include "dynobs/io/config_yaml.hpp"
#include "dynobs/io/dataset.hpp"
#include "dynobs/io/detector_factory.hpp"
#include "demo_scenario.hpp"
#include "dynobs/io/run_recorder.hpp"
#include "dynobs/io/scenario_yaml.hpp"
#include "dynobs/io/sim_writer.hpp"
#include "dynobs/pipeline/pipelined_runner.hpp"

namespace dynobs::cli {

namespace {

/// Frames done of total and the rate on stderr: one line redrawn in place on a terminal, a
/// line every 10 % otherwise (logs of CI runs stay short).
class ProgressBar {
public:
    ProgressBar(const char* label, int total)
        : label_(label), total_(total), tty_(isatty(fileno(stderr)) != 0) {}
    void Update(int done, double hz) {
        const int decile = total_ > 0 ? 10 * done / total_ : 10;
        if (!tty_ && decile == last_decile_ && done != total_) return;
        last_decile_ = decile;
        constexpr int kWidth = 30;
        const int filled = total_ > 0 ? kWidth * done / total_ : kWidth;
        std::fprintf(stderr, "%s%-7s [%s%s] %d/%d frames %6.1f Hz%s", tty_ ? "\r" : "", label_,
                     std::string(static_cast<size_t>(filled), '#').c_str(),
                     std::string(static_cast<size_t>(kWidth - filled), '.').c_str(), done, total_,
                     hz, tty_ && done != total_ ? "" : "\n");
    }

private:
    const char* label_;
    int total_;
    bool tty_;
    int last_decile_{-1};
};

PipelineConfig ConfigFrom(const Args& args) {
    return args.options.count("config") ? LoadConfig(args.options.at("config"))
                                        : PipelineConfig{};
}

/// Runs the pipeline over a dataset folder, writing everything to options.out_dir.
int RunDataset(const std::string& dataset_dir, const PipelineConfig& config,
               const RecorderOptions& options, const DatasetOptions& dataset_options,
               int max_frames) {
    const StereoDataset dataset = StereoDataset::Open(dataset_dir, dataset_options);
    for (const std::string& m : dataset.messages()) std::fprintf(stderr, "dynobs: %s\n", m.c_str());
    Pipeline pipeline(config, nullptr,
                      config.detect_people ? MakePeopleDetector(config.people_detector) : nullptr);
    RunRecorder recorder(options);
    const int total = std::min(static_cast<int>(dataset.size()), max_frames);
    ProgressBar bar("run", total);
    int read = 0, done = 0;
    const auto start = std::chrono::steady_clock::now();
    // Frame t+1 is read and matched while the core and the writers work on frame t.
    RunPipelined(
        pipeline,
        [&]() -> std::optional<StereoFrame> {
            if (read >= total) return std::nullopt;
            return dataset.Frame(static_cast<size_t>(read++));
        },
        [&](const StereoFrame& frame, const FrameResult& result, const FrameTiming& timing) {
            recorder.Add(done++, frame, result, pipeline.cost_grid(), timing);
            const double s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            bar.Update(done, done / s);
        });
    std::fputs(FormatSummary(recorder.Finish(pipeline.cost_grid())).c_str(), stdout);
    return 0;
}

RecorderOptions RecorderFrom(const Args& args, const std::string& default_out) {
    RecorderOptions o;
    o.out_dir = args.Get("out", default_out);
    o.grid_every = args.GetInt("grid-every", o.grid_every, 0);
    o.pictures_every = args.GetInt("pictures-every", o.pictures_every, 0);
    o.ply_every = args.GetInt("ply-every", o.ply_every, 0);
    o.video = args.Has("video");
    return o;
}

}  // namespace

int RunCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2,
                            {"config", "out", "grid-every", "pictures-every", "ply-every",
                             "max-frames"},
                            {"video", "skip-missing-poses"});
    if (args.positional.size() != 1) throw UsageError("expects one DATASET folder");
    DatasetOptions dataset_options;
    dataset_options.skip_frames_without_pose = args.Has("skip-missing-poses");
    return RunDataset(args.positional[0], ConfigFrom(args), RecorderFrom(args, "out/run"),
                      dataset_options, args.GetInt("max-frames", 1 << 30, 1));
}

int DemoCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, {"config", "out", "seed"}, {"video"});
    if (!args.positional.empty()) throw UsageError("takes no positional arguments");
    const PipelineConfig config = ConfigFrom(args);
    const RecorderOptions options = RecorderFrom(args, "out/demo");
    const std::string dataset_dir = (std::filesystem::path(options.out_dir) / "dataset").string();
    std::filesystem::remove_all(dataset_dir);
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
    return RunDataset(dataset_dir, config, options, DatasetOptions{}, 1 << 30);
}

int ConfigCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, {"check"}, {"dump", "reference"});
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
