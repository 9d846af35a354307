#pragma once
/// The people-detector subcommand of the dynobs program; returns the process exit code.
namespace dynobs::cli {

/// dynobs detect IMAGE_DIR [--config FILE] [--backend darknet|caffe|onnx|hog|file]
/// [--model PATH] [--weights PATH] --out DETS.csv: the detector on every image of the folder
/// (sorted by file name), person boxes in pixels of the original images written as a detections
/// CSV (io/detections_csv.hpp). The detector is the people_detector section of the config file
/// (LoadConfig, defaults without one) with the flags on top. Throws UsageError on bad usage,
/// InputError on bad files (the config file included).
int DetectCommand(int argc, char** argv);

}  // namespace dynobs::cli
