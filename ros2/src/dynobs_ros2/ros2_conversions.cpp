#include "dynobs_ros2/ros2_conversions.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "dynobs/io/errors.hpp"
#include "dynobs/messages/message_fill.hpp"
#include "dynobs/messages/stereo_content.hpp"

namespace dynobs::ros2 {
namespace {
constexpr std::uint64_t kNsPerS = 1'000'000'000;
}  // namespace

std::uint64_t ToNanoseconds(double s, const std::string& what) {
    if (!std::isfinite(s) || s < 0.0 ||
        s >= static_cast<double>(std::numeric_limits<std::int32_t>::max()))
        throw InputError(what + ": time " + std::to_string(s) +
                         " s is not a ROS 2 time (0 .. 2^31 s)");
    // The decimal text with 9 digits after the point is correctly rounded (printf), unlike
    // s * 1e9, whose product rounds once more.
    char text[32];
    std::snprintf(text, sizeof text, "%.9f", s);
    const char* point = std::strchr(text, '.');
    const std::uint64_t whole = std::strtoull(text, nullptr, 10);
    const std::uint64_t fraction = point ? std::strtoull(point + 1, nullptr, 10) : 0;
    return whole * kNsPerS + fraction;
}

Time ToTime(std::uint64_t ns) {
    Time t;
    t.sec = static_cast<std::int32_t>(ns / kNsPerS);
    t.nanosec = static_cast<std::uint32_t>(ns % kNsPerS);
    return t;
}

Header MakeHeader(std::uint64_t ns, const std::string& frame_id) {
    Header h;
    h.stamp = ToTime(ns);
    h.frame_id = frame_id;
    return h;
}

Image ToImage(const cv::Mat& image, const Header& header, const std::string& where) {
    Image msg;
    msg.encoding = RawImageEncoding(image);
    if (msg.encoding.empty()) throw InputError(where + ": images must be CV_8UC1 or CV_8UC3");
    msg.header = header;
    msg.height = static_cast<std::uint32_t>(image.rows);
    msg.width = static_cast<std::uint32_t>(image.cols);
    msg.step = static_cast<std::uint32_t>(image.cols * image.elemSize());
    msg.data.resize(size_t{msg.step} * msg.height);
    for (int row = 0; row < image.rows; ++row)
        std::memcpy(msg.data.data() + size_t{msg.step} * static_cast<size_t>(row), image.ptr(row),
                    msg.step);
    return msg;
}

CompressedImage ToPngImage(const cv::Mat& image, const Header& header, const std::string& where) {
    if (RawImageEncoding(image).empty())
        throw InputError(where + ": images must be CV_8UC1 or CV_8UC3");
    PngImage png = EncodePng(image, where);
    CompressedImage msg;
    msg.header = header;
    msg.format = png.format;
    msg.data = std::move(png.data);
    return msg;
}

CameraInfo MakeCameraInfo(const PinholeCamera& camera, bool right, const Header& header) {
    const CameraInfoMatrices m = RectifiedCameraInfo(camera, right);
    CameraInfo info;
    info.header = header;
    info.width = static_cast<std::uint32_t>(camera.width);
    info.height = static_cast<std::uint32_t>(camera.height);
    info.distortion_model = "plumb_bob";
    info.d = m.d;
    info.k = m.k;
    info.r = m.r;
    info.p = m.p;
    return info;
}

TransformStamped MakeTransform(const Header& header, const std::string& child,
                               const Eigen::Isometry3d& T_parent_child) {
    TransformStamped t;
    t.header = header;
    t.child_frame_id = child;
    t.transform = FillTransform<Transform>(T_parent_child);
    return t;
}

}  // namespace dynobs::ros2
