#pragma once
/// Renders a simulated sequence into a dataset folder (docs/dataset-format.md) with its ground
/// truth in DIR/gt/: objects.csv (agent states per frame) and poses_gt.txt (true camera poses).
#include <functional>
#include <string>

#include "dynobs/sim/renderer.hpp"

namespace dynobs {

/// Called after each rendered frame with (frames done, total).
using ProgressCallback = std::function<void(int, int)>;

/// Writes every frame of `sim` to `dir`; returns the rendering rate [stereo frames / s].
double WriteSimulation(const sim::Simulator& sim, const std::string& dir,
                       const ProgressCallback& progress = {});

}  // namespace dynobs
