#pragma once
/// The detections file of `dynobs detect` and of the "file" detector backend: the header
/// `image,x,y,w,h,score`, then one row per person box (image = file name without folder; x, y =
/// top-left corner, w, h > 0, pixels of the original image; score in [0, 1]).
#include <istream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "dynobs/core/people_detector.hpp"

namespace dynobs {

/// One row: a box on the named image.
struct ImageBox {
    std::string image;
    Box2D box;
};

/// Rows of a detections stream. Blank lines are skipped; the header must be the first line.
/// A missing header, a wrong field count, an empty image name, a non-numeric or non-finite
/// value, w or h <= 0, or a score outside [0, 1] throws InputError "name:line: ...".
std::vector<ImageBox> ReadDetections(std::istream& in, const std::string& name);

/// ReadDetections of a file; InputError naming it when it cannot be opened.
std::vector<ImageBox> LoadDetections(const std::string& path);

/// Writes the header and the rows (round-trip precision). Throws InputError for an image name
/// that the format cannot hold (empty, or with a comma or a line break).
void WriteDetections(std::ostream& out, const std::vector<ImageBox>& rows);

/// The "file" backend: the boxes of an image are the rows of its file name (the folder of the
/// name given to DetectNamed is ignored) scoring at least the confidence threshold; no NMS.
class FileDetector final : public PeopleDetector {
public:
    FileDetector(const std::vector<ImageBox>& rows, double confidence_threshold);
    /// Throws std::logic_error: the file backend needs the image name (DetectNamed).
    std::vector<Box2D> Detect(const cv::Mat& image) override;
    std::vector<Box2D> DetectNamed(const cv::Mat& image, const std::string& name) override;

private:
    std::map<std::string, std::vector<Box2D>> boxes_;
};

}  // namespace dynobs
