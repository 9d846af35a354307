#include "eval_commands.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "args.hpp"
#include "command_specs.hpp"
#include "dynobs/eval/clear_mot.hpp"
#include "dynobs/io/mot_csv.hpp"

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

}  // namespace dynobs::cli
