#pragma once
/// `dynobs eval` and `dynobs eval-disparity` (docs/evaluation.md); each returns the exit code,
/// throws UsageError on bad usage and InputError on bad files.
namespace dynobs::cli {

/// dynobs eval DATASET RUN_DIR [--max-depth M] [--min-visible F] [--json]
int EvalRunCommand(int argc, char** argv);

/// dynobs eval-disparity LEFT RIGHT GT.pfm [--calib calib.txt] [--config FILE] [--json], or
/// dynobs eval-disparity DIR (DIR/im0.png, im1.png, disp0.pfm and optional calib.txt).
int EvalDisparityCommand(int argc, char** argv);

}  // namespace dynobs::cli
