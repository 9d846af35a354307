#include "dynobs/io/image_file.hpp"

#include <opencv2/imgcodecs.hpp>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/input_limits.hpp"

namespace dynobs {

cv::Mat ReadImageFile(const std::string& path, int flags) {
    cv::Mat image;
    try {
        image = cv::imread(path, flags);
    } catch (const cv::Exception& e) {
        throw InputError(path + ": cannot read the image (" + Excerpt(e.err) + ")");
    }
    if (image.empty())
        throw InputError(path + ": cannot read the image (missing, not an image or truncated)");
    return image;
}

}  // namespace dynobs
