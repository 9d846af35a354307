#pragma once
/// What the program, not the library, decides for the whole process.
#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::cli {

/// Applies config.num_threads to OpenCV's process-wide thread pool (the stereo matcher's): a
/// global that the library never touches. Every command that runs the pipeline calls it once,
/// after loading the config.
void UseProcessThreads(const PipelineConfig& config);

}  // namespace dynobs::cli
