#include "dynobs/core/people_detector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

namespace dynobs {

cv::Size DetectorConfig::InputSize() const {
    if (input_width > 0 && input_height > 0) return {input_width, input_height};
    if (backend == "caffe") return {300, 300};
    if (backend == "onnx") return {416, 416};
    return {320, 320};
}

int DetectorConfig::PersonClass() const {
    if (person_class >= 0) return person_class;
    return backend == "caffe" ? 15 : 0;
}

std::string Validate(const DetectorConfig& c) {
    const std::vector<std::string> backends{"darknet", "caffe", "onnx", "hog", "file"};
    if (std::find(backends.begin(), backends.end(), c.backend) == backends.end())
        return "backend must be one of darknet, caffe, onnx, hog, file, got '" + c.backend + "'";
    if (!(c.confidence_threshold >= 0.0 && c.confidence_threshold <= 1.0))
        return "confidence_threshold must be in [0, 1]";
    if (!(c.nms_iou > 0.0 && c.nms_iou <= 1.0)) return "nms_iou must be in (0, 1]";
    if ((c.input_width == 0) != (c.input_height == 0))
        return "input_width and input_height must both be 0 (native size) or both be set";
    for (const int size : {c.input_width, c.input_height}) {
        if (size != 0 && (size < 32 || size > 4096))
            return "input_width and input_height must be 0 or in [32, 4096] px";
        if (size % 32 != 0 && (c.backend == "darknet" || c.backend == "onnx"))
            return "input_width and input_height must be multiples of 32 for " + c.backend;
    }
    if (!(c.image_scale > 0.0 && c.image_scale <= 4.0)) return "image_scale must be in (0, 4]";
    if (c.person_class < -1) return "person_class must be -1 (the backend's) or a class index";
    return "";
}

std::vector<Box2D> SuppressNonMaxima(const std::vector<Box2D>& boxes, double score_threshold,
                                     double nms_iou) {
    std::vector<cv::Rect2d> rects;
    std::vector<float> scores;
    for (const Box2D& b : boxes) {
        rects.emplace_back(b.x, b.y, b.w, b.h);
        scores.push_back(b.score);
    }
    std::vector<int> keep;
    cv::dnn::NMSBoxes(rects, scores, static_cast<float>(score_threshold),
                      static_cast<float>(nms_iou), keep);
    std::vector<Box2D> kept;
    for (const int i : keep) kept.push_back(boxes[static_cast<size_t>(i)]);
    std::stable_sort(kept.begin(), kept.end(),
                     [](const Box2D& a, const Box2D& b) { return a.score > b.score; });
    return kept;
}

std::vector<Box2D> MapToImage(const std::vector<Box2D>& boxes, double scale, cv::Size size) {
    std::vector<Box2D> mapped;
    const auto w = static_cast<float>(size.width), h = static_cast<float>(size.height);
    const auto inv = static_cast<float>(1.0 / scale);
    for (Box2D b : boxes) {
        const float x0 = std::clamp(b.x * inv, 0.f, w), y0 = std::clamp(b.y * inv, 0.f, h);
        const float x1 = std::clamp((b.x + b.w) * inv, 0.f, w);
        const float y1 = std::clamp((b.y + b.h) * inv, 0.f, h);
        if (x1 <= x0 || y1 <= y0) continue;
        b.x = x0, b.y = y0, b.w = x1 - x0, b.h = y1 - y0;
        mapped.push_back(b);
    }
    return mapped;
}

std::vector<Box2D> ImagePeopleDetector::Detect(const cv::Mat& image) {
    if (image.empty()) return {};
    cv::Mat bgr;
    if (image.channels() == 1) {
        cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
    } else if (image.channels() == 4) {
        cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
    } else {
        bgr = image;
    }
    if (bgr.depth() != CV_8U) bgr.convertTo(bgr, CV_8U);
    if (config_.image_scale != 1.0)
        cv::resize(bgr, bgr, cv::Size(), config_.image_scale, config_.image_scale,
                   config_.image_scale < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
    const std::vector<Box2D> kept =
        SuppressNonMaxima(Candidates(bgr), config_.confidence_threshold, config_.nms_iou);
    return MapToImage(kept, config_.image_scale, image.size());
}

HogPeopleDetector::HogPeopleDetector(DetectorConfig config)
    : ImagePeopleDetector(std::move(config)) {
    hog_.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
}

std::vector<Box2D> HogPeopleDetector::Candidates(const cv::Mat& bgr) {
    std::vector<cv::Rect> rects;
    std::vector<double> margins;
    if (bgr.cols < hog_.winSize.width || bgr.rows < hog_.winSize.height) return {};
    // No grouping here (finalThreshold 0): the common NMS of all backends does that.
    hog_.detectMultiScale(bgr, rects, margins, 0.0, cv::Size(8, 8), cv::Size(), 1.05, 0.0);
    std::vector<Box2D> boxes;
    for (size_t i = 0; i < rects.size(); ++i) {
        // The window has a margin around the person: shrink it as OpenCV's peopledetect sample.
        const cv::Rect2f r(rects[i]);
        Box2D b;
        b.x = r.x + 0.1f * r.width, b.y = r.y + 0.07f * r.height;
        b.w = 0.8f * r.width, b.h = 0.8f * r.height;
        b.score = static_cast<float>(1.0 / (1.0 + std::exp(-margins[i])));
        boxes.push_back(b);
    }
    return boxes;
}

}  // namespace dynobs
