#pragma once
/// dynobs sim SCENARIO.yaml --out DIR [--seed N] [--threads N] [--no-gt-images]
///            [--preview PNG [--preview-frame I]]: renders a scenario file into a dataset folder
/// with its ground truth (docs/scenario-format.md); --preview writes one documentation picture.
namespace dynobs::cli {

int SimCommand(int argc, char** argv);  ///< dynobs sim SCENARIO.yaml --out DIR [--seed N]

}  // namespace dynobs::cli
