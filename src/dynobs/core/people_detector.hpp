#pragma once
/// Visual people detection on the left image (paper Section III-E): the configuration, the
/// detector interface, and what every image backend shares (colour conversion, image scale,
/// non-maximum suppression, mapping boxes back). The backends are in detectors/; loading model
/// files is I/O and lives in io/detector_factory.hpp.
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

struct DetectorConfig {
    /// "darknet" (Yolo-Fastest), "caffe" (MobileNet-SSD), "onnx" (NanoDet), "hog" (OpenCV's
    /// built-in people detector, no files) or "file" (boxes read from a detections CSV).
    std::string backend{"darknet"};
    /// Darknet .cfg, Caffe .prototxt, ONNX .onnx, or the CSV of the file backend; hog: unused
    /// [path].
    std::string model;
    /// Darknet .weights or Caffe .caffemodel; unused by the other backends [path].
    std::string weights;
    double confidence_threshold{0.4};  ///< boxes scoring below this are dropped [0..1]
    /// A box overlapping a better one by more than this IoU is suppressed, in (0, 1] [0..1].
    double nms_iou{0.45};
    int input_width{0};   ///< network input width; 0 = the backend's (InputSize()) [px]
    int input_height{0};  ///< network input height; 0 = the backend's (InputSize()) [px]
    /// The image is resized by this factor, in (0, 4], before detection; boxes are mapped back.
    double image_scale{1.0};
    /// Class index of "person"; -1 = the backend's (PersonClass()).
    int person_class{-1};
    /// The pipeline runs the detector on every n-th frame, in [1, 30]; the box tracker carries
    /// the last detection's boxes through the frames between (BoxTracker::Carry). 1 = every
    /// frame (the paper) [frames].
    int every_n_frames{1};

    /// Darknet 320x320, Caffe SSD 300x300, ONNX NanoDet-m 416x416 unless input_* are set.
    cv::Size InputSize() const;
    /// 0 for Darknet (COCO and the one-class body model) and ONNX (COCO), 15 for Caffe (VOC).
    int PersonClass() const;
};

/// Empty string if valid, else a message naming the bad field. Checks values only, not files.
std::string Validate(const DetectorConfig& config);

/// A people detector: person boxes in pixels of the given image, after threshold and NMS.
class PeopleDetector {
public:
    virtual ~PeopleDetector() = default;
    /// Boxes of the people in `image` (8-bit grey or BGR).
    virtual std::vector<Box2D> Detect(const cv::Mat& image) = 0;
    /// The same for a named image (its file name); only the file backend uses the name.
    virtual std::vector<Box2D> DetectNamed(const cv::Mat& image, const std::string& /*name*/) {
        return Detect(image);
    }
};

/// The boxes kept by cv::dnn::NMSBoxes: score > score_threshold, and no box overlapping a
/// higher-scoring kept box by IoU > nms_iou. Ordered by decreasing score.
std::vector<Box2D> SuppressNonMaxima(const std::vector<Box2D>& boxes, double score_threshold,
                                     double nms_iou);

/// Boxes found on an image resized by `scale`, in pixels of the original image of `size`:
/// divided by scale and clipped to the image; boxes left without area are dropped.
std::vector<Box2D> MapToImage(const std::vector<Box2D>& boxes, double scale, cv::Size size);

/// The frame of every image backend: grey -> BGR, resize by image_scale, Candidates(), NMS,
/// MapToImage.
class ImagePeopleDetector : public PeopleDetector {
public:
    explicit ImagePeopleDetector(DetectorConfig config) : config_(std::move(config)) {}
    std::vector<Box2D> Detect(const cv::Mat& image) final;

protected:
    /// Person candidates in pixels of `bgr` (8-bit, 3 channels), before NMS.
    virtual std::vector<Box2D> Candidates(const cv::Mat& bgr) = 0;
    const DetectorConfig config_;
};

}  // namespace dynobs
