#pragma once
/// The classified clouds of a run, RUN_DIR/clouds/cloud_NNNNNN.ply (docs/evaluation.md): written
/// by `dynobs run --ply-every N` and read back by the evaluation.
#include <string>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs {

/// The filtered cloud of `result`, each point coloured by the class of its object (ClassColour),
/// points of no object with kNoObjectColour.
void WriteClassifiedPly(const std::string& path, const FrameResult& result);

/// The classified clouds of a run, accumulated (world frame).
struct RunClouds {
    int num_files{0};
    Cloud all;            ///< every point
    Cloud static_points;  ///< points coloured ClassColour(kStatic)
};

/// Reads every clouds/cloud_*.ply of `run_dir` in name order; no folder gives num_files = 0.
RunClouds LoadRunClouds(const std::string& run_dir);

}  // namespace dynobs
