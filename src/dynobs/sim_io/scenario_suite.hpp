#pragma once
/// A suite: a folder of scenario files (docs/scenario-format.md), each rendered into its own
/// dataset folder once, as `dynobs bench SUITE_DIR` uses it.
#include <string>
#include <vector>

namespace dynobs {

/// The scenario files (*.yaml) of `suite_dir` in name order; InputError when it is not a folder
/// or has none.
std::vector<std::string> ScenarioFiles(const std::string& suite_dir);

/// Renders `scenario_file` into `dataset_dir` unless a rendering of the same YAML text is there:
/// the YAML is kept as DATASET_DIR/scenario.yaml to tell. A rendering is reported on stderr.
/// A stale rendering is replaced only in an output folder of dynobs (OutputFolder); another
/// non-empty folder is an InputError, or with `force` moved aside. Without the per-frame
/// ground-truth depth and instance images (the bench scores tracks and poses only, from gt/'s
/// CSV files; `dynobs sim` writes the images), whatever the scenario's writer says.
void EnsureRendered(const std::string& scenario_file, const std::string& dataset_dir,
                    bool force);

}  // namespace dynobs
