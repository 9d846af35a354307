#pragma once
/// People detectors on OpenCV dnn networks (paper Section III-E uses MobileNet-SSD): Darknet
/// YOLO (Yolo-Fastest), Caffe SSD and ONNX NanoDet. Each takes an already loaded cv::dnn::Net
/// (io/detector_factory.hpp loads the files). The Decode* functions turn raw network outputs into
/// person candidates; they are free functions so that tests can feed them synthetic tensors.
#include <opencv2/dnn.hpp>
#include <string>
#include <vector>

#include "dynobs/core/people_detector.hpp"

namespace dynobs {

/// Darknet [yolo] outputs, rows [cx, cy, w, h, objectness, class scores...] normalised to the
/// image: candidates of class `person_class` scoring >= threshold, in pixels of `image`.
std::vector<Box2D> DecodeYolo(const std::vector<cv::Mat>& outputs, cv::Size image, int person_class,
                              double threshold);

/// SSD DetectionOutput 1x1xNx7 [image, class, confidence, x1, y1, x2, y2] (corners normalised).
std::vector<Box2D> DecodeSsd(const cv::Mat& output, cv::Size image, int person_class,
                             double threshold);

/// NanoDet / GFL heads: per stride a class tensor [1 x cells x classes] (sigmoid scores) and a
/// box tensor [1 x cells x 4 (reg_max + 1)] (distance distributions of left, top, right,
/// bottom). The stride follows from the cell count; a box is the cell centre (col + 0.5) *
/// stride minus / plus the expected distances times stride, in pixels of the `input`.
std::vector<Box2D> DecodeGfl(const std::vector<cv::Mat>& outputs, cv::Size input, int person_class,
                             double threshold, int reg_max = 7);

/// Yolo-Fastest and other Darknet YOLO models: RGB input scaled by 1/255, plain resize.
class DarknetPeopleDetector final : public ImagePeopleDetector {
public:
    DarknetPeopleDetector(cv::dnn::Net net, DetectorConfig config);

protected:
    std::vector<Box2D> Candidates(const cv::Mat& bgr) override;

private:
    cv::dnn::Net net_;
    std::vector<std::string> outputs_;
};

/// MobileNet-SSD (Caffe, VOC classes): BGR input, (pixel - 127.5) / 127.5, plain resize.
class CaffeSsdPeopleDetector final : public ImagePeopleDetector {
public:
    CaffeSsdPeopleDetector(cv::dnn::Net net, DetectorConfig config);

protected:
    std::vector<Box2D> Candidates(const cv::Mat& bgr) override;

private:
    cv::dnn::Net net_;
};

/// NanoDet-m (ONNX, COCO): BGR input normalised by the ImageNet mean and std, letterboxed.
class NanoDetPeopleDetector final : public ImagePeopleDetector {
public:
    NanoDetPeopleDetector(cv::dnn::Net net, DetectorConfig config);

protected:
    std::vector<Box2D> Candidates(const cv::Mat& bgr) override;

private:
    cv::dnn::Net net_;
    std::vector<std::string> outputs_;
};

}  // namespace dynobs
