#pragma once
/// The people-detector subcommand of the dynobs program; returns the process exit code.
namespace dynobs::cli {

/// dynobs detect IMAGE_DIR [--backend darknet|caffe|onnx|hog|file] [--model PATH]
/// [--weights PATH] --out DETS.csv: the detector on every image of the folder (sorted by file
/// name), person boxes in pixels of the original images written as a detections CSV
/// (io/detections_csv.hpp). Throws UsageError on bad usage, InputError on bad files.
int DetectCommand(int argc, char** argv);

}  // namespace dynobs::cli
