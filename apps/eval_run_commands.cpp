#include "eval_run_commands.hpp"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "args.hpp"
#include "command_specs.hpp"
#include "dynobs/config/config_yaml.hpp"
#include "dynobs/io/dataset.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/image_file.hpp"
#include "dynobs/report/eval_io.hpp"
#include "dynobs/report/eval_report.hpp"
#include "dynobs/report/run_evaluator.hpp"

namespace dynobs::cli {

namespace fs = std::filesystem;

int EvalRunCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, EvalRunSpec());
    args.RequirePositional(2, "DATASET RUN_DIR");
    GtSelectionConfig selection;
    OverrideFromFlag(args, "max-depth", selection, selection.max_depth_m);
    OverrideFromFlag(args, "min-visible", selection, selection.min_visible_fraction);
    OverrideFromFlag(args, "min-speed", selection, selection.min_speed_mps);
    // The moving agents are held for the classification's tau of the config the run used.
    const PipelineConfig config =
        args.options.count("config") ? LoadConfig(args.options.at("config")) : PipelineConfig{};
    const RunEvaluation e = EvaluateRunFolder(args.positional[0], args.positional[1], selection,
                                              config.classification.tau_s);
    std::fputs((args.Has("json") ? RunEvaluationJson(e) : RunEvaluationTable(e)).c_str(), stdout);
    return 0;
}

int EvalDisparityCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, EvalDisparitySpec());
    const auto& p = args.positional;
    if (p.size() != 1 && p.size() != 3) throw UsageError("expects LEFT RIGHT GT.pfm, or DIR");
    const fs::path dir = p.size() == 1 ? fs::path(p[0]) : fs::path();
    const std::string left_path = p.size() == 1 ? (dir / "im0.png").string() : p[0];
    const std::string right_path = p.size() == 1 ? (dir / "im1.png").string() : p[1];
    const std::string gt_path = p.size() == 1 ? (dir / "disp0.pfm").string() : p[2];
    std::string calib_path = args.Get("calib", "");
    if (calib_path.empty() && p.size() == 1 && fs::is_regular_file(dir / "calib.txt"))
        calib_path = (dir / "calib.txt").string();
    const StereoConfig config = args.options.count("config")
                                    ? LoadConfig(args.options.at("config")).stereo
                                    : StereoConfig{};
    if (const std::string error = Validate(config); !error.empty()) throw UsageError(error);
    const cv::Mat left = ReadImageFile(left_path, cv::IMREAD_COLOR);
    const cv::Mat right = ReadImageFile(right_path, cv::IMREAD_COLOR);
    if (left.size() != right.size())
        throw InputError(right_path + ": not the size of " + left_path);
    RequireStereoFitsImages(config, left.cols, left.rows, left_path);
    const DisparityImage gt = LoadPfmDisparity(gt_path);
    if (gt.width != left.cols || gt.height != left.rows)
        throw InputError(gt_path + ": not the size of " + left_path);
    if (!calib_path.empty()) {
        const MiddleburyCalib calib = LoadMiddleburyCalib(calib_path);
        if ((calib.width && calib.width != left.cols) ||
            (calib.height && calib.height != left.rows))
            throw InputError(calib_path + ": width/height do not match " + left_path);
    }
    SgbmDisparity sgbm(config);
    // Compared at the ground truth's (full) resolution: ours upsampled, thresholds in full px.
    const DisparityMetrics m = EvaluateDisparity(
        UpsampleDisparity(sgbm.Compute(left, right), config.downsample_factor, gt.width, gt.height),
        gt);
    if (args.Has("json")) {
        std::fputs(DisparityJson(m).c_str(), stdout);
    } else {
        const std::string matcher =
            config.matcher == "sgm" ? "SGM (" + config.sgm.cost + " cost)" : "SGBM";
        std::printf("%s%s, downsample_factor %d, num_disparities %d, vs %s\n", matcher.c_str(),
                    config.wls_filter ? " + WLS" : "", config.downsample_factor,
                    config.num_disparities, gt_path.c_str());
        std::fputs(DisparityTable(m).c_str(), stdout);
    }
    return 0;
}

}  // namespace dynobs::cli
