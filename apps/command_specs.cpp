#include "command_specs.hpp"

#include <cstdio>
#include <string>

#include "dynobs/core/people_detector.hpp"
#include "dynobs/eval/clear_mot.hpp"
#include "dynobs/eval/run_metrics.hpp"
#include "dynobs/eval/trajectory_metrics.hpp"
#include "dynobs/faults/dataset_faults.hpp"
#include "dynobs/io/number_text.hpp"
#include "dynobs/report/run_recorder.hpp"
#include "dynobs/sim/renderer.hpp"

#include "dynobs/io/stereo_recording.hpp"

namespace dynobs::cli {
namespace {

/// "(default 0.4)": a default as help text.
std::string Default(double value) {
    char text[48];
    std::snprintf(text, sizeof(text), "(default %g)", value);
    return text;
}
std::string Default(const std::string& value) { return "(default " + value + ")"; }

const OptionSpec kConfig{"config", "FILE",
                         "YAML overrides of the pipeline config (default: none; every key in "
                         "`dynobs config --dump`)"};
const OptionSpec kJson{"json", "", "print the result as one JSON object"};
const OptionSpec kMaxFrames{"max-frames", "N", "stop after N frames (default: all)"};
const OptionSpec kForce{"force", "",
                        "move a non-empty output folder that dynobs did not write aside to "
                        "DIR.old-<time> instead of refusing it (nothing is deleted)"};

/// The result writers' options of run and demo, defaults from RecorderOptions.
std::vector<OptionSpec> RecorderOptionSpecs(const std::string& default_out) {
    const RecorderOptions d;
    return {{"out", "DIR", "write the results here " + Default(default_out)},
            {"video", "", "also write video.mp4: overlay and bird's-eye view side by side"},
            {"grid-every", "N",
             "write the cost-grid layers every N frames and at the last, 0 = last only " +
                 Default(d.grid_every)},
            {"pictures-every", "N",
             "write the overlay and bird's-eye PNGs every N frames, 0 = never " +
                 Default(d.pictures_every)},
            {"ply-every", "N",
             "write a classified PLY cloud every N frames, 0 = never " + Default(d.ply_every)}};
}

/// The options of a bag or ROS 2 recording input (bag_io.hpp's BagInputOptions), defaults from
/// RecordingOptions; listed in every build, so that a build without ROS or MCAP refuses them by
/// saying why.
std::vector<OptionSpec> BagOptionSpecs() {
    const RecordingOptions d;
    const std::string bag = "bag, ROS 2 recording: ", left = " " + Default(d.left_topic),
                      right = " " + Default(d.right_topic), world = " " + Default(d.world_frame),
                      dt = " " + Default(d.max_stereo_dt_s);
    return {
        {"left-topic", "T", bag + "left images, sensor_msgs/Image or CompressedImage" + left},
        {"right-topic", "T", bag + "right images" + right},
        {"left-info-topic", "T",
         bag + "left sensor_msgs/CameraInfo (default: the image topic's namespace + "
               "/camera_info)"},
        {"right-info-topic", "T", bag + "right sensor_msgs/CameraInfo (default: likewise)"},
        {"people-topic", "T",
         bag + "dynobs_msgs/ImageBoxArray people boxes, matched to the left images by stamp "
               "(default: none)"},
        {"world-frame", "F",
         bag + "tf frame of the poses (F -> the left image's frame at its stamp); where tf has "
               "no such transform, the stereo odometry makes the poses" + world},
        {"rectify", "", bag + "the images are raw: rectify them with camera_info's K, D, R, P"},
        {"max-stereo-dt", "S",
         bag + "pair left and right at the nearest stamps within S [s], 0 = equal stamps only" +
             dt}};
}

}  // namespace

const CommandSpec& RunSpec() {
    static const CommandSpec spec = [] {
        CommandSpec s{"run",
                      "DATASET | RECORDING.bag | RECORDING.mcap | ROSBAG2_FOLDER",
                      "Run the pipeline on a dataset folder (docs/dataset-format.md), a ROS 1 bag "
                      "(docs/ros.md) or a ROS 2 recording (docs/ros2.md).",
                      {kConfig}};
        for (const OptionSpec& o : RecorderOptionSpecs(kRunDefaultOut))
            s.options.push_back(o);
        s.options.push_back({"out-bag", "FILE",
                             "also write the results as a ROS 1 bag: tracks, markers, cost "
                             "layers, cloud, overlay and the camera's tf (docs/ros.md)"});
        s.options.push_back({"out-mcap", "FILE",
                             "also write the results as a ROS 2 recording (MCAP), the topics "
                             "of --out-bag (docs/ros2.md)"});
        s.options.push_back({"out-foxglove", "FILE",
                             "also write the results in Foxglove's schemas (MCAP, JSON): "
                             "foxglove.SceneUpdate markers, foxglove.Grid cost layers"});
        s.options.push_back({"foxglove", "[PORT]",
                             "serve the live view in Foxglove (WebSocket, foxglove.websocket.v1) "
                             "while it runs: the topics of --out-mcap (default port 8765; 0: any "
                             "free port; docs/ros2.md)"});
        s.options.push_back({"foxglove-address", "ADDR",
                             "the address --foxglove listens on (default 127.0.0.1; another "
                             "lets any machine that reaches it watch, with no authentication)"});
        s.options.push_back({"realtime", "",
                             "play the recording at its own rate (its frame times), as the "
                             "camera gave it; default: as fast as the pipeline runs"});
        for (const OptionSpec& o : BagOptionSpecs()) s.options.push_back(o);
        s.options.push_back({"odom-topic", "T",
                             "ROS 2 recording: nav_msgs/msg/Odometry poses where tf has no "
                             "world frame -> camera (docs/ros2.md; default: none)"});
        s.options.push_back(kMaxFrames);
        s.options.push_back({"loop", "N",
                             "play the dataset N times, each pass shifted in time by the "
                             "dataset's duration (a long run from a short recording; default 1)"});
        s.options.push_back({"skip-missing-poses", "",
                             "skip frames without a pose in poses.txt or tf (default: an "
                             "error)"});
        s.options.push_back({kForce.name, "",
                             kForce.help + "; with --out-bag, --out-mcap, --out-foxglove: "
                                           "replace a file that dynobs wrote"});
        return s;
    }();
    return spec;
}

const CommandSpec& DemoSpec() {
    static const CommandSpec spec = [] {
        CommandSpec s{"demo",
                      "",
                      "Render the built-in synthetic scene into DIR/dataset and run the pipeline "
                      "on it.",
                      {kConfig}};
        for (const OptionSpec& o : RecorderOptionSpecs(kDemoDefaultOut)) s.options.push_back(o);
        s.options.push_back({"seed", "N", "simulator seed (default: the scenario's)"});
        s.options.push_back(kForce);
        return s;
    }();
    return spec;
}

const CommandSpec& ConfigSpec() {
    static const CommandSpec spec{
        "config",
        "",
        "Print every config key with its default and unit, the Markdown reference, or check a "
        "file.",
        {{"dump", "", "every key with its default and unit, as YAML"},
         {"reference", "", "the Markdown table of config/README.md"},
         {"check", "FILE", "load FILE and report the first problem, or that it is valid"}}};
    return spec;
}

const CommandSpec& EvalMotSpec() {
    static const CommandSpec spec{
        "eval-mot",
        "",
        "CLEAR MOT metrics of tracks against ground truth (docs/evaluation.md).",
        {{"gt", "GT.csv", "ground truth (required; an empty one is an error)"},
         {"hyp", "HYP.csv", "the tracks to score (required)"},
         {"threshold", "T",
          "max distance [m] " + Default(ClearMotConfig{}.max_distance_m) +
              ", or min IoU with --boxes " + Default(ClearMotConfig{}.min_iou)},
         {"boxes", "", "MOTChallenge 2-D boxes instead of ground-plane points"},
         kJson}};
    return spec;
}

const CommandSpec& EvalRunSpec() {
    static const CommandSpec spec{
        "eval",
        "DATASET RUN_DIR",
        "Score a run against a simulated dataset's ground truth: CLEAR MOT of the moving tracks\n"
        "against all agents and against the moving agents, velocity RMSE, static precision and\n"
        "cloud accuracy/completeness (docs/evaluation.md).",
        {{"max-depth", "M",
          "count ground truth up to this depth [m] " + Default(GtSelectionConfig{}.max_depth_m)},
         {"min-visible", "F",
          "count ground truth at least this visible, 0..1 " +
              Default(GtSelectionConfig{}.min_visible_fraction)},
         {"min-speed", "V",
          "moving agents: count an agent while faster than this [m/s] " +
              Default(GtSelectionConfig{}.min_speed_mps)},
         {"config", "FILE",
          "the run's YAML config, whose classification.tau_s [s] holds a moving agent after it "
          "stops (default: none, tau_s " +
              ShortestText(PipelineConfig{}.classification.tau_s) + ")"},
         kJson}};
    return spec;
}

const CommandSpec& EvalDisparitySpec() {
    static const CommandSpec spec{
        "eval-disparity",
        "DIR | LEFT RIGHT GT.pfm",
        "Bad-pixel rates, mean absolute error and density of the disparity against ground truth\n"
        "(DIR: a Middlebury folder with im0.png, im1.png, disp0.pfm and calib.txt).",
        {{"calib", "FILE",
          "Middlebury calib.txt to check the size against (default DIR/calib.txt)"},
         {"config", "FILE", "YAML whose stereo section is used (default: the built-in defaults)"},
         kJson}};
    return spec;
}

const CommandSpec& EvalOdometrySpec() {
    static const CommandSpec spec = [] {
        const TrajectoryEvalConfig d;
        return CommandSpec{
            "eval-odometry",
            "GT_POSES EST_POSES",
            "ATE after a rigid alignment and RPE over --delta seconds of an estimated trajectory\n"
            "against ground truth, both TUM pose files (docs/evaluation.md).",
            {{"delta", "S", "the RPE's time interval [s] " + Default(d.rpe_delta_s)},
             {"max-dt", "S",
              "ground truth is interpolated at each estimated time, else taken from a pose at "
              "most S away [s] " +
                  Default(d.max_dt_s)},
             kJson}};
    }();
    return spec;
}

const CommandSpec& DetectSpec() {
    static const CommandSpec spec{
        "detect",
        "IMAGE_DIR",
        "Run a people detector on every image of a folder (sorted by name) and write\n"
        "image,x,y,w,h,score boxes in image pixels (docs/people-detector.md).",
        {{"out", "DETS.csv", "the boxes file to write (required)"},
         {"config", "FILE", "YAML whose people_detector section is used (default: none)"},
         {"backend", "NAME",
          "darknet, caffe, onnx, hog or file; overrides people_detector.backend " +
              Default(DetectorConfig{}.backend)},
         {"model", "PATH", "overrides people_detector.model"},
         {"weights", "PATH", "overrides people_detector.weights"},
         {"force", "",
          "move an existing DETS.csv aside to DETS.csv.old-<time> instead of refusing it "
          "(nothing is overwritten)"}}};
    return spec;
}

const CommandSpec& SimSpec() {
    static const CommandSpec spec{
        "sim",
        "SCENARIO.yaml",
        "Render a scenario (docs/scenario-format.md) into a dataset folder, ground truth in "
        "DIR/gt/.",
        {{"out", "DIR", "the dataset folder to write (required unless --preview)"},
         {"seed", "N", "simulator seed (default: the scenario's)"},
         {"threads", "N",
          "render threads (default: the scenario's render.num_threads, else " +
              std::to_string(sim::RenderConfig{}.num_threads) + ")"},
         {"no-gt-images", "", "do not write the ground-truth depth and instance images"},
         {"preview", "PNG", "write a picture of one frame with the ground truth drawn in"},
         {"preview-frame", "I", "the frame of --preview (default: the middle one)"},
         {"bag", "FILE",
          "also write the frames as a ROS 1 bag (docs/ros.md): images, camera_info, /tf and "
          "the simulated people boxes; with --out, where the ground truth stays"},
         {"mcap", "FILE",
          "also write the frames as a ROS 2 recording, MCAP (docs/ros2.md): the topics of "
          "--bag"},
         {"compressed", "",
          "with --bag, --mcap: PNG sensor_msgs/CompressedImage on IMAGE/compressed"},
         {kForce.name, "", kForce.help + "; with --bag, --mcap: replace a file that dynobs wrote"}}};
    return spec;
}

const CommandSpec& BenchSpec() {
    static const CommandSpec spec{
        "bench",
        "SUITE_DIR",
        "Render what is missing of a folder of scenarios, run and score each with the simulated\n"
        "detector on and off, and write DIR/RESULTS.md, DIR/results.json and DIR/plots/;\n"
        "--timing times the pipeline alone instead (DIR/timing.json; docs/PERFORMANCE.md).",
        {{"out", "DIR", "the report folder (required)"},
         {"data", "DIR", "where the rendered datasets are kept (default OUT/data)"},
         kConfig,
         {"detector", "MODE",
          "on, off, both or config (the --config's own detector settings) (default both; off "
          "with --timing)"},
         {"odometry", "SOURCE",
          "external (the datasets' poses) or stereo: each variant also on the stereo odometry, "
          "side by side, with its trajectory errors; with --timing, time that source (default "
          "external)"},
         kMaxFrames,
         {"share-stereo", "",
          "compute each scenario's disparity maps once and give them to every variant (the same "
          "results; the later variants' Hz and timings then leave the stereo out)"},
         {"timing", "", "time the pipeline per module instead, PCL side by side"},
         kJson,
         kForce}};
    return spec;
}

const CommandSpec& FaultSpec() {
    static const CommandSpec spec = [] {
        const FaultConfig d;
        std::string kinds;
        for (const std::string& k : FaultKindNames()) kinds += (kinds.empty() ? "" : ", ") + k;
        return CommandSpec{
            "fault",
            "DATASET KIND",
            "Write DATASET with one fault into a new dataset folder, ground truth carried over\n"
            "(docs/RELIABILITY.md). KIND: " + kinds + ".",
            {{"out", "DIR", "the faulted dataset folder to write (required)"},
             {"seed", "N", "seed of drop, drop-bursts, duplicate and jitter (default 1)"},
             {"fraction", "F",
              "drop, drop-bursts: of the frames dropped " + Default(d.drop_fraction) +
                  "; duplicate: of the frames repeated " + Default(d.duplicate_fraction)},
             {"burst", "N", "drop-bursts: frames per burst (default 5)"},
             {"jitter", "S", "jitter: the largest timestamp error [s] " + Default(d.jitter_s)},
             {"at", "S",
              "pose-jump, desync, black-right, exposure: when the fault starts [s] (default: "
              "the middle of the sequence)"},
             {"jump", "M", "pose-jump: shift along world y [m] " + Default(d.jump_m)},
             {"scale", "F", "baseline: factor on the baseline " + Default(d.baseline_scale)},
             {"duration", "S", "black-right: how long [s] " + Default(d.duration_s)},
             {"gain", "F", "exposure: factor on the grey levels " + Default(d.gain)},
             {"sides", "WHICH", "exposure: left, right or both " + Default(d.sides)},
             kForce}};
    }();
    return spec;
}

}  // namespace dynobs::cli
