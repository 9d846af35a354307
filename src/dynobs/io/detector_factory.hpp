#pragma once
/// Builds the people detector of a DetectorConfig, loading its model files (Darknet .cfg +
/// .weights, Caffe .prototxt + .caffemodel, ONNX .onnx, or the detections CSV of the file
/// backend). This is the I/O edge of the detector: the core classes take loaded networks.
#include <memory>

#include "dynobs/core/people_detector.hpp"
#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs {

/// The detector of `config`. Throws InputError for an invalid config ("detector: ..."), a model
/// file the backend needs but the config does not name, and a file that is missing, unreadable
/// or not a model of that kind (the message names the file).
std::unique_ptr<PeopleDetector> MakePeopleDetector(const DetectorConfig& config);

/// The pipeline of `config` with `disparity` (null: the default SGBM + WLS) and, when
/// detect_people, the configured people detector. Throws ConfigError for a bad config, InputError
/// as above. Sets no process-wide state (OpenCV's thread pool is the front end's).
std::unique_ptr<Pipeline> MakePipeline(const PipelineConfig& config,
                                       std::unique_ptr<DisparitySource> disparity = nullptr);

}  // namespace dynobs
