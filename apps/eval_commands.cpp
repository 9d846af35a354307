#include "eval_commands.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "args.hpp"
#include "command_specs.hpp"
#include "dynobs/eval/clear_mot.hpp"
#include "dynobs/eval/trajectory_metrics.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/mot_csv.hpp"
#include "dynobs/io/poses.hpp"
#include "dynobs/report/eval_report.hpp"

namespace dynobs::cli {

int EvalMotCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, EvalMotSpec());
    args.RequirePositional(0, "no positional arguments");
    if (!args.options.count("gt") || !args.options.count("hyp"))
        throw UsageError("expects --gt GT.csv and --hyp HYP.csv");
    const bool boxes = args.Has("boxes");
    ClearMotConfig config;
    double& threshold = boxes ? config.min_iou : config.max_distance_m;
    threshold = args.GetDouble("threshold", threshold);
    if (const std::string error = Validate(config); !error.empty())
        throw UsageError("--threshold: " + error);
    const std::string& gt = args.options.at("gt");
    const std::string& hyp = args.options.at("hyp");
    ClearMotResult result;
    if (boxes) {
        const std::vector<MotBox> gt_boxes =
            LoadMotGroundTruthBoxes(gt);  // the ground truth is read first
        result = EvaluateBoxes(gt_boxes, LoadMotBoxes(hyp), config);
    } else {
        const std::vector<MotPoint> gt_points = LoadMotGroundTruthPoints(gt);
        result = EvaluateGroundPlane(gt_points, LoadMotPoints(hyp), config);
    }
    if (args.Has("json")) {
        std::fputs(MotResultJson(result).c_str(), stdout);
    } else {
        if (boxes) {
            std::printf("CLEAR MOT, 2-D boxes, match when IoU >= %g\n", threshold);
        } else {
            std::printf("CLEAR MOT, ground plane, match when distance <= %g m\n", threshold);
        }
        std::fputs(MotResultTable(result, boxes ? "(1 - IoU)" : "m").c_str(), stdout);
    }
    return 0;
}

int EvalOdometryCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, EvalOdometrySpec());
    args.RequirePositional(2, "GT_POSES EST_POSES");
    TrajectoryEvalConfig config;
    OverrideFromFlag(args, "delta", config, config.rpe_delta_s);
    OverrideFromFlag(args, "max-dt", config, config.max_dt_s);
    const std::string& gt_path = args.positional[0];
    const std::string& est_path = args.positional[1];
    const PoseTrack gt = LoadPoses(gt_path);  // the ground truth is read first
    const PoseTrack estimate = LoadPoses(est_path);
    TrajectoryEvaluation e;
    try {
        e = EvaluateTrajectory(gt, estimate, config);
    } catch (const std::invalid_argument& error) {  // too few poses, no RPE pair
        throw InputError(est_path + " against " + gt_path + ": " + error.what());
    }
    if (args.Has("json")) {
        std::fputs(TrajectoryJson(e).c_str(), stdout);
    } else {
        std::printf("%s against %s\n", est_path.c_str(), gt_path.c_str());
        std::fputs(TrajectoryTable(e).c_str(), stdout);
    }
    return 0;
}

}  // namespace dynobs::cli
