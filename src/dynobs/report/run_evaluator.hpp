#pragma once
/// `dynobs eval DATASET RUN_DIR` as a function (docs/evaluation.md): reads a simulated dataset's
/// ground truth and a run's outputs, scores them, and writes the nearest-neighbour histograms
/// (CSV and PNG, the paper's Fig. 9) to RUN_DIR/eval/. `dynobs bench` calls it per scenario.
#include <string>

#include "dynobs/report/eval_report.hpp"

namespace dynobs {

/// Scores RUN_DIR against DATASET/gt/: CLEAR MOT (0.4 m) of the run's dynamic and person
/// tracks against the ground-truth positions `selection` counts, once of all agents and once of
/// the moving ones (held for `standing_hold_s`, the tau of the pipeline config the run used),
/// the velocity error over CLEAR MOT's matches, and, when DATASET/gt/static_map.ply and
/// RUN_DIR/clouds/ exist, static precision and accuracy/completeness. Throws InputError for
/// missing or bad files (named) and for an invalid `selection` or hold.
RunEvaluation EvaluateRunFolder(const std::string& dataset_dir, const std::string& run_dir,
                                const GtSelectionConfig& selection, double standing_hold_s);

}  // namespace dynobs
