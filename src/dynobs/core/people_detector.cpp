#include "dynobs/core/people_detector.hpp"

#include <algorithm>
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
    if (c.every_n_frames < 1 || c.every_n_frames > 30) return "every_n_frames must be in [1, 30]";
    return "";
}

std::vector<Box2D> SuppressNonMaxima(const std::vector<Box2D>& boxes, double score_threshold,
                                     double nms_iou) {
    // cv::dnn::NMSBoxes of OpenCV 4.6 (dnn/src/nms.inl.hpp, NMSFast_ with eta 1, no top_k) without
    // the dnn module: scores and IoU in float as there, a candidate kept unless its IoU with an
    // already kept box exceeds nms_iou (test_people_detector compares the two).
    const auto threshold = static_cast<float>(score_threshold);
    const auto max_iou = static_cast<float>(nms_iou);
    std::vector<size_t> order;
    for (size_t i = 0; i < boxes.size(); ++i)
        if (boxes[i].score > threshold) order.push_back(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return boxes[a].score > boxes[b].score; });
    std::vector<Box2D> kept;
    std::vector<cv::Rect2d> kept_rects;
    for (const size_t i : order) {
        const cv::Rect2d rect(boxes[i].x, boxes[i].y, boxes[i].w, boxes[i].h);
        const auto overlaps = [&](const cv::Rect2d& k) {
            const float iou = 1.f - static_cast<float>(cv::jaccardDistance(rect, k));
            return !(iou <= max_iou);
        };
        if (std::any_of(kept_rects.begin(), kept_rects.end(), overlaps)) continue;
        kept.push_back(boxes[i]);
        kept_rects.push_back(rect);
    }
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

}  // namespace dynobs
