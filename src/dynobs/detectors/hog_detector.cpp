#include "dynobs/detectors/hog_detector.hpp"

#include <cmath>
#include <utility>

namespace dynobs {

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
