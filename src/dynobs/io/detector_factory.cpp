#include "dynobs/io/detector_factory.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <opencv2/dnn.hpp>

#include "dynobs/detectors/dnn_detectors.hpp"
#include "dynobs/detectors/hog_detector.hpp"
#include "dynobs/io/detections_csv.hpp"
#include "dynobs/io/errors.hpp"

namespace dynobs {
namespace {

/// The config section of DetectorConfig, as a user writes it in a --config file.
constexpr const char* kSection = "people_detector.";

/// Throws InputError unless `path` is set and names a readable regular file.
void RequireFile(const std::string& path, const std::string& field, const std::string& what) {
    if (path.empty())
        throw InputError(kSection + field + ": the " + what + " is needed and not given");
    if (!std::filesystem::is_regular_file(path))
        throw InputError(path + ": " + what + " not found (" + kSection + field + ")");
    if (!std::ifstream(path, std::ios::binary))
        throw InputError(path + ": " + what + " cannot be read (" + kSection + field + ")");
}

/// Runs an OpenCV loader, turning its exception into an InputError naming the files.
template <typename Load>
cv::dnn::Net LoadNet(Load load, const std::string& files, const char* kind) {
    cv::dnn::Net net;
    try {
        net = load();
    } catch (const cv::Exception& e) {
        std::string why = e.what();
        while (!why.empty() && std::isspace(static_cast<unsigned char>(why.back()))) why.pop_back();
        throw InputError(files + ": cannot be loaded as " + kind + " model: " + why);
    }
    if (net.empty()) throw InputError(files + ": cannot be loaded as " + kind + " model");
    return net;
}

}  // namespace

std::unique_ptr<PeopleDetector> MakePeopleDetector(const DetectorConfig& c) {
    if (const std::string error = Validate(c); !error.empty()) throw InputError(kSection + error);
    if (c.backend == "hog") return std::make_unique<HogPeopleDetector>(c);
    if (c.backend == "file") {
        RequireFile(c.model, "model", "detections file");
        return std::make_unique<FileDetector>(LoadDetections(c.model), c.confidence_threshold);
    }
    if (c.backend == "onnx") {
        RequireFile(c.model, "model", "ONNX model (.onnx)");
        return std::make_unique<NanoDetPeopleDetector>(
            LoadNet([&] { return cv::dnn::readNetFromONNX(c.model); }, c.model, "an ONNX"), c);
    }
    const bool darknet = c.backend == "darknet";
    RequireFile(c.model, "model", darknet ? "Darknet .cfg file" : "Caffe .prototxt file");
    RequireFile(c.weights, "weights", darknet ? "Darknet .weights file" : "Caffe .caffemodel file");
    const std::string files = c.model + " + " + c.weights;
    if (darknet)
        return std::make_unique<DarknetPeopleDetector>(
            LoadNet([&] { return cv::dnn::readNetFromDarknet(c.model, c.weights); }, files,
                    "a Darknet"),
            c);
    return std::make_unique<CaffeSsdPeopleDetector>(
        LoadNet([&] { return cv::dnn::readNetFromCaffe(c.model, c.weights); }, files, "a Caffe"),
        c);
}

std::unique_ptr<Pipeline> MakePipeline(const PipelineConfig& config,
                                       std::unique_ptr<DisparitySource> disparity) {
    return std::make_unique<Pipeline>(
        config, std::move(disparity),
        config.detect_people ? MakePeopleDetector(config.people_detector) : nullptr);
}

}  // namespace dynobs
