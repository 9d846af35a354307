#pragma once
/// The dynobs core against the same core built on PCL (pcl_core.hpp), timed side by side on a
/// run's frames for `dynobs bench --timing` (docs/PERFORMANCE.md).
#include <vector>

#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs/report/suite_timing.hpp"

namespace dynobs::baseline {

/// Every how many frames the dynobs and PCL cores are compared (each PCL core takes ~40 ms).
inline constexpr int kCoreComparisonStride = 2;

/// Runs both cores on every kCoreComparisonStride-th frame of `frames` that has a voting frame
/// (the point cloud of the default disparity source; the voting frame as the pipeline picks it,
/// VotingHistory, as the dynobs core saw it) and appends to `out` (other_ms: PCL).
void CompareCores(const PipelineConfig& config, const std::vector<StereoFrame>& frames,
                  CoreComparison& out);

}  // namespace dynobs::baseline
