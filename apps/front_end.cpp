#include "front_end.hpp"

#include <opencv2/core/utility.hpp>

#include "dynobs/io/detector_factory.hpp"

namespace dynobs::cli {

std::unique_ptr<Pipeline> MakePipeline(const PipelineConfig& config) {
    cv::setNumThreads(config.num_threads);
    return std::make_unique<Pipeline>(
        config, nullptr,
        config.detect_people ? MakePeopleDetector(config.people_detector) : nullptr);
}

}  // namespace dynobs::cli
