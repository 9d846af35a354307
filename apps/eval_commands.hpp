#pragma once
/// The evaluation subcommands of the dynobs program; each returns the process exit code.
namespace dynobs::cli {

/// dynobs eval-mot --gt GT.csv --hyp HYP.csv [--threshold T] [--boxes] [--json]
/// (CLEAR MOT, docs/evaluation.md). Throws UsageError on bad usage, InputError on bad files.
int EvalMotCommand(int argc, char** argv);

}  // namespace dynobs::cli
