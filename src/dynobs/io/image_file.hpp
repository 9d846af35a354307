#pragma once
/// The one image reader of dynobs: cv::imread with every failure an InputError naming the file.
#include <opencv2/core.hpp>
#include <string>

namespace dynobs {

/// cv::imread(path, flags); InputError "PATH: cannot read the image (what)" when the file is
/// missing, not an image, truncated, or declares more pixels than OpenCV decodes (its
/// CV_IO_MAX_IMAGE_PIXELS limit throws inside imread).
cv::Mat ReadImageFile(const std::string& path, int flags);

}  // namespace dynobs
