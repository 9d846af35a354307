#include "front_end.hpp"

#include <opencv2/core/utility.hpp>

namespace dynobs::cli {

void UseProcessThreads(const PipelineConfig& config) { cv::setNumThreads(config.num_threads); }

}  // namespace dynobs::cli
