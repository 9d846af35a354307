#pragma once
/// OpenCV's HOG people detector as an image backend of the people detector (paper Section
/// III-E): no model files, so it also serves where the network models are missing.
#include <opencv2/objdetect.hpp>
#include <vector>

#include "dynobs/core/people_detector.hpp"

namespace dynobs {

/// OpenCV's HOG + linear SVM people detector (Dalal & Triggs; 64x128 window, so people must be
/// at least 128 px tall after image_scale). Score = logistic of the SVM margin.
class HogPeopleDetector final : public ImagePeopleDetector {
public:
    explicit HogPeopleDetector(DetectorConfig config);

protected:
    std::vector<Box2D> Candidates(const cv::Mat& bgr) override;

private:
    cv::HOGDescriptor hog_;
};

}  // namespace dynobs
