#pragma once
/// `dynobs bench SUITE_DIR --out DIR`: renders, runs and scores a folder of scenarios and writes
/// the suite report (docs/evaluation.md); with --timing, the per-module timing of the pipeline
/// alone (docs/PERFORMANCE.md).
namespace dynobs::cli {

int BenchCommand(int argc, char** argv);

}  // namespace dynobs::cli
