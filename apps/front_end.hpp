#pragma once
/// What every front end (the CLI commands, later the ROS node) does when it builds a pipeline.
#include <memory>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::cli {

/// Applies config.num_threads to OpenCV's process-wide thread pool (a global the library never
/// touches: it belongs to the program) and builds the pipeline with the configured people
/// detector (none unless detect_people). Throws ConfigError for a bad config.
std::unique_ptr<Pipeline> MakePipeline(const PipelineConfig& config);

}  // namespace dynobs::cli
