#pragma once
/// The dynobs core against the same core built on PCL (src/dynobs/baseline/), timed side by
/// side on a run's frames for `dynobs bench --timing` (docs/PERFORMANCE.md). Without PCL at
/// build time the comparison is absent (Available() false).
#include <vector>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::cli {

struct CoreComparison {
    int num_frames{0};      ///< frames compared (those with a frame about delta earlier)
    int num_identical{0};   ///< frames whose clouds, labels and votes were identical
    std::vector<double> dynobs_ms, pcl_ms;  ///< per frame: filter -> DBSCAN -> vote
};

/// True when this program was built with the PCL baseline.
bool PclBaselineAvailable();

/// Runs both cores on every `stride`-th frame of `frames` (the point cloud from
/// pipeline.GenerateCloud, the previous frame the one about classification.delta_s earlier, as
/// the dynobs core saw it) and appends to `out`. Does nothing without PCL.
void CompareCores(Pipeline& pipeline, const PipelineConfig& config,
                  const std::vector<StereoFrame>& frames, int stride, CoreComparison& out);

}  // namespace dynobs::cli
