#pragma once
/// The classified clouds of a run, RUN_DIR/clouds/cloud_NNNNNN.ply (docs/evaluation.md): written
/// by `dynobs run --ply-every N` and read back by the evaluation. Each vertex has float x, y, z
/// (world frame [m]), uchar red, green, blue (ClassColour, for viewers) and uchar class (the
/// object class, below). Evaluation reads only the class, never the colour.
#include <cstdint>
#include <string>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs {

/// The `class` property of a point of no object; a point of an object has the ObjectClass code
/// (0 static, 1 dynamic, 2 uncertain, 3 person).
inline constexpr std::uint8_t kNoObjectCode = 255;

/// The `class` property of a point of an object of class c.
constexpr std::uint8_t ClassCode(ObjectClass c) { return static_cast<std::uint8_t>(c); }

/// The filtered cloud of `result`, each point with the class of its object and its colour
/// (ClassColour), points of no object with kNoObjectCode and kNoObjectColour.
void WriteClassifiedPly(const std::string& path, const FrameResult& result);

/// The classified clouds of a run, accumulated (world frame).
struct RunClouds {
    int num_files{0};
    Cloud all;            ///< every point
    Cloud static_points;  ///< points of class static
};

/// Reads every clouds/cloud_*.ply of `run_dir` in name order; no folder gives num_files = 0.
/// InputError naming the file for a cloud without the `class` property.
RunClouds LoadRunClouds(const std::string& run_dir);

}  // namespace dynobs
