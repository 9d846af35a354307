/// dynobs: dynamic obstacle detection and tracking from a stereo camera and its pose.
#include <cstdio>
#include <cstring>
#include <exception>

#include "args.hpp"
#include "bench_command.hpp"
#include "commands.hpp"
#include "detect_command.hpp"
#include "eval_commands.hpp"
#include "eval_run_commands.hpp"
#include "sim_command.hpp"
#include "dynobs/io/errors.hpp"

namespace {

constexpr const char* kUsage = R"(usage: dynobs <command> [options]

commands:
  run DATASET [--config FILE] [--out DIR] [--video] [--grid-every N] [--pictures-every N]
              [--ply-every N] [--max-frames N] [--skip-missing-poses] [--force]
      run the pipeline on a dataset folder (docs/dataset-format.md); SIGINT or SIGTERM
      finishes the frame, writes the summary and exits 130 (143)
  demo [--out DIR] [--config FILE] [--video] [--force]
      render the built-in synthetic scene and run the pipeline on it (default out/demo)
  sim SCENARIO.yaml --out DIR [--seed N] [--threads N] [--no-gt-images] [--force]
              [--preview PNG [--preview-frame I]]
      render a scenario (docs/scenario-format.md) into a dataset folder, ground truth in DIR/gt/
  config --dump | --reference | --check FILE
      print every key with its default and unit, the Markdown reference, or check a file
  eval-mot --gt GT.csv --hyp HYP.csv [--threshold T] [--boxes] [--json]
      CLEAR MOT metrics of tracks against ground truth; T = max distance [m] (default 0.4),
      or min IoU with --boxes (default 0.5) (docs/evaluation.md)
  eval DATASET RUN_DIR [--max-depth M] [--min-visible F] [--json]
      score a run against a simulated dataset's ground truth: CLEAR MOT of the moving tracks,
      velocity RMSE, static precision and cloud accuracy/completeness (docs/evaluation.md)
  eval-disparity DIR | LEFT RIGHT GT.pfm [--calib FILE] [--config FILE] [--json]
      bad-pixel rates, mean absolute error and density of the disparity against ground truth
  detect IMAGE_DIR --out DETS.csv [--config FILE] [--backend darknet|caffe|onnx|hog|file]
              [--model PATH] [--weights PATH]
      run a people detector on every image of a folder (sorted by name) and write
      image,x,y,w,h,score boxes in image pixels; the flags override the config's
      people_detector section (docs/people-detector.md)

  bench SUITE_DIR --out DIR [--data DIR] [--config FILE] [--detector on|off|both|config]
              [--max-frames N] [--timing] [--json] [--force]
      render what is missing of a folder of scenarios (into --data, default DIR/data), run and
      score each with the simulated detector on and off (config: the --config's own detector
      settings), and write DIR/RESULTS.md,
      DIR/results.json and DIR/plots/; --timing times the pipeline alone instead
      (DIR/timing.json; docs/PERFORMANCE.md)

output folders: dynobs writes only into a new or empty folder or one it wrote before (it holds
a .dynobs marker) and refuses any other; --force moves such a folder aside to DIR.old-<time>
(nothing is deleted). A folder in use by another dynobs run is refused too.

exit codes: 0 ok, 1 bad input (the message names the file or field), 2 bad usage,
            128 + N stopped by signal N (130: SIGINT)
)";

}  // namespace

int main(int argc, char** argv) {
    using namespace dynobs::cli;
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const char* command = argv[1];
    try {
        if (!std::strcmp(command, "run")) return RunCommand(argc, argv);
        if (!std::strcmp(command, "demo")) return DemoCommand(argc, argv);
        if (!std::strcmp(command, "config")) return ConfigCommand(argc, argv);
        if (!std::strcmp(command, "eval-mot")) return EvalMotCommand(argc, argv);
        if (!std::strcmp(command, "eval")) return EvalRunCommand(argc, argv);
        if (!std::strcmp(command, "eval-disparity")) return EvalDisparityCommand(argc, argv);
        if (!std::strcmp(command, "detect")) return DetectCommand(argc, argv);
        if (!std::strcmp(command, "sim")) return SimCommand(argc, argv);
        if (!std::strcmp(command, "bench")) return BenchCommand(argc, argv);
        std::fprintf(stderr, "dynobs: unknown command '%s'\n\n%s", command, kUsage);
        return 2;
    } catch (const UsageError& e) {
        std::fprintf(stderr, "dynobs %s: %s\n", command, e.what());
        return 2;
    } catch (const dynobs::InputError& e) {
        std::fprintf(stderr, "dynobs %s: error: %s\n", command, e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dynobs %s: unexpected error: %s\n", command, e.what());
        return 1;
    }
}
