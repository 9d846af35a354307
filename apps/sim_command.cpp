#include "sim_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "args.hpp"
#include "bag_io.hpp"
#include "command_specs.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/output_folder.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs/sim_io/scenario_yaml.hpp"
#include "dynobs/sim_io/sim_writer.hpp"
#include "mcap_output.hpp"

namespace dynobs::cli {

int SimCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, SimSpec());
    args.RequirePositional(1, "one SCENARIO.yaml file");
    if (!args.options.count("out") && !args.options.count("preview"))
        throw UsageError("needs --out DIR (or --preview PNG)");
    if (args.options.count("bag") && !args.options.count("out"))
        throw UsageError("--bag needs --out DIR too: the ground truth is written there");
    if (args.options.count("mcap") && !args.options.count("out"))
        throw UsageError("--mcap needs --out DIR too: the ground truth is written there");
    if (args.Has("compressed") && !args.options.count("bag") && !args.options.count("mcap"))
        throw UsageError("--compressed is an option of --bag FILE and --mcap FILE");
    Scenario scenario = LoadScenario(args.positional[0]);
    if (args.options.count("seed"))
        scenario.seed = static_cast<std::uint64_t>(args.GetInt("seed", 1, 0));
    scenario.render.num_threads = args.GetInt("threads", scenario.render.num_threads, 1);
    RequireValidFlag("threads", sim::Validate(scenario.render));
    if (args.Has("no-gt-images")) scenario.writer.write_gt_images = false;
    const sim::Simulator sim(scenario.scene, scenario.seed, scenario.render);
    if (args.options.count("preview")) {
        const int frame = args.GetInt("preview-frame", sim.num_frames() / 2, 0);
        if (frame >= sim.num_frames())
            throw UsageError("--preview-frame: " + std::to_string(frame) + " is past the last frame " +
                             std::to_string(sim.num_frames() - 1) + " of " + scenario.name);
        const std::string png = args.options.at("preview");
        if (const std::string moved = ClaimOutputFile(png, args.Has("force")); !moved.empty())
            std::fprintf(stderr, "dynobs sim: %s existed: moved aside to %s\n", png.c_str(),
                         moved.c_str());
        WritePng(png, ScenarioPreview(sim, frame), {cv::IMWRITE_PNG_COMPRESSION, 9});
        std::printf("%s: frame %d previewed in %s\n", scenario.name.c_str(), frame, png.c_str());
        if (!args.options.count("out")) return 0;
    }
    // An earlier dynobs dataset there is replaced (only its own entries); a folder that dynobs
    // did not write is refused or moved aside.
    const OutputFolder folder(args.options.at("out"),
                              {"dynobs sim", args.Has("force"), SimulationEntries()});
    ReportMovedAside(folder, "dynobs sim");
    const std::string& out = folder.path();
    std::unique_ptr<SimBagOutput> bag;
    if (args.options.count("bag"))
        bag = std::make_unique<SimBagOutput>(args.options.at("bag"), sim.camera(),
                                             args.Has("compressed"),
                                             scenario.writer.write_detections, args.Has("force"));
    std::unique_ptr<SimMcapOutput> mcap;
    if (args.options.count("mcap"))
        mcap = std::make_unique<SimMcapOutput>(args.options.at("mcap"), sim.camera(),
                                               args.Has("compressed"),
                                               scenario.writer.write_detections, args.Has("force"));
    const auto start = std::chrono::steady_clock::now();
    int last_decile = -1;
    const auto progress = [&](int done, int total) {
        if (10 * done / total == last_decile) return;
        last_decile = 10 * done / total;
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "sim %s: %d/%d frames, %.1f frames/s written\n", scenario.name.c_str(),
                     done, total, done / std::max(s, 1e-9));
    };
    const double render_hz = WriteSimulation(sim, out, scenario.writer, progress,
                                             Chain(bag ? bag->Observer() : FrameObserver{},
                                                   mcap ? mcap->Observer() : FrameObserver{}));
    std::printf("%s: %d stereo frames of %dx%d rendered at %.1f frames/s into %s\n",
                scenario.name.c_str(), sim.num_frames(), scenario.scene.rig.width,
                scenario.scene.rig.height, render_hz, out.c_str());
    if (bag) std::printf("%s: %s\n", args.options.at("bag").c_str(), bag->Close().c_str());
    if (mcap) std::printf("%s: %s\n", args.options.at("mcap").c_str(), mcap->Close().c_str());
    return 0;
}

}  // namespace dynobs::cli
