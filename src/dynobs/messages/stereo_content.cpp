#include "dynobs/messages/stereo_content.hpp"

#include <opencv2/imgcodecs.hpp>

#include "dynobs/io/errors.hpp"

namespace dynobs {

std::string DescribeRecording(const StereoRecordingNames& names, bool compressed, bool people) {
    const std::string suffix = compressed ? "/compressed (PNG)" : "";
    return names.left_image + suffix + ", " + names.right_image + suffix +
           ", their camera_info, /tf " + names.world_frame + " -> " + names.left_frame +
           (people ? ", people boxes on " + names.people : "");
}

CameraInfoMatrices RectifiedCameraInfo(const PinholeCamera& camera, bool right) {
    CameraInfoMatrices m;
    m.d.assign(5, 0.0);
    m.k = {camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0};
    m.r = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    m.p = {camera.fx, 0.0,       camera.cx, right ? -camera.fx * camera.baseline_m : 0.0,
           0.0,       camera.fy, camera.cy, 0.0,
           0.0,       0.0,       1.0,       0.0};
    return m;
}

std::string RawImageEncoding(const cv::Mat& image) {
    if (image.type() == CV_8UC1) return "mono8";
    if (image.type() == CV_8UC3) return "bgr8";
    return "";
}

PngImage EncodePng(const cv::Mat& image, const std::string& where) {
    PngImage png;
    png.format = image.channels() == 1 ? "mono8; png compressed "
                                       : "bgr8; png compressed bgr8";  // as image_transport
    if (!cv::imencode(".png", image, png.data))
        throw InputError(where + ": cannot encode the image as PNG");
    return png;
}

}  // namespace dynobs
