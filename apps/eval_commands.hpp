#pragma once
/// The evaluation subcommands of the dynobs program; each returns the process exit code.
namespace dynobs::cli {

/// dynobs eval-mot --gt GT.csv --hyp HYP.csv [--threshold T] [--boxes] [--json]
/// (CLEAR MOT, docs/evaluation.md). Throws UsageError on bad usage, InputError on bad files.
int EvalMotCommand(int argc, char** argv);

/// dynobs eval-odometry GT_POSES EST_POSES [--delta S] [--max-dt S] [--json] (ATE and RPE,
/// docs/evaluation.md). Throws UsageError on bad usage, InputError on bad files.
int EvalOdometryCommand(int argc, char** argv);

}  // namespace dynobs::cli
