#pragma once
/// A simulated people detector for rendered frames: real detectors do not fire on the rendered
/// bodies, so the boxes come from the ground-truth instance mask, with a detector's errors
/// (misses, false positives, noisy edges) drawn from a seeded generator.
#include <cstdint>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"
#include "dynobs/sim/renderer.hpp"

namespace dynobs::sim {

/// Error model of the simulated detector.
struct SimulatedDetectorConfig {
    double miss_rate{0.1};             ///< probability a visible person gets no box [0..1]
    double false_positive_rate{0.05};  ///< expected false boxes per frame (Poisson) [1/frame]
    double box_noise_px{3.0};          ///< std of each box edge [px]
    int min_height_px{40};             ///< people whose mask is lower give no box [px]
    double min_visible_fraction{0.3};  ///< less visible people give no box
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const SimulatedDetectorConfig& config);

/// Person boxes of a rendered frame from its instance mask (the mask's bounding box of each
/// person agent), with misses, false positives and edge noise; deterministic for (seed, frame
/// index). People score U[0.6, 1], false boxes U[0.4, 0.8] (both pass the default confidence
/// threshold 0.4); every box lies inside the image, at least 1 px wide and tall. Objects never
/// give a box. `config` must be valid.
std::vector<Box2D> SimulateDetections(const RenderedFrame& frame,
                                      const SimulatedDetectorConfig& config, std::uint64_t seed,
                                      int frame_index);

}  // namespace dynobs::sim
