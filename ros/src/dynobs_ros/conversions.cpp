#include "dynobs_ros/conversions.hpp"

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dynobs/io/errors.hpp"
#include "dynobs/messages/message_fill.hpp"
#include "dynobs/messages/stereo_content.hpp"

namespace dynobs::ros1 {
namespace {

namespace enc = sensor_msgs::image_encodings;

/// mono8 for one channel (Bayer counts as colour: cv_bridge debayers it), bgr8 otherwise.
std::string TargetEncoding(const std::string& encoding) {
    if (enc::isBayer(encoding)) return enc::BGR8;
    return enc::numChannels(encoding) == 1 ? enc::MONO8 : enc::BGR8;
}

cv::Mat Converted(const cv_bridge::CvImageConstPtr& image, const std::string& topic) {
    if (!image || image->image.empty()) throw InputError(topic + ": empty image");
    return image->image;
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

cv::Mat ImageToMat(const sensor_msgs::Image& msg, const std::string& topic) {
    if (msg.width == 0 || msg.height == 0)
        throw InputError(topic + ": image of size " + std::to_string(msg.width) + "x" +
                         std::to_string(msg.height));
    int channels = 0, depth = 0;
    try {
        channels = enc::numChannels(msg.encoding);
        depth = enc::bitDepth(msg.encoding);
    } catch (const std::exception&) {
        throw InputError(topic + ": field 'encoding': unknown image encoding '" + msg.encoding +
                         "'");
    }
    const size_t row_bytes = static_cast<size_t>(msg.width) * channels * (depth / 8);
    if (msg.step < row_bytes || msg.data.size() < static_cast<size_t>(msg.step) * msg.height)
        throw InputError(topic + ": field 'data': " + std::to_string(msg.data.size()) +
                         " bytes for " + std::to_string(msg.width) + "x" +
                         std::to_string(msg.height) + " " + msg.encoding + " with step " +
                         std::to_string(msg.step));
    try {
        if (depth == 8 || enc::isBayer(msg.encoding))
            return Converted(cv_bridge::toCvCopy(msg, TargetEncoding(msg.encoding)), topic);
        // 16-bit and float images: cv_bridge converts by value, not by range. Scale the range
        // to 8 bits as cv_bridge's visualisation does (min..max to 0..255).
        cv::Mat grey = cv_bridge::toCvCopy(msg, msg.encoding)->image;
        if (grey.channels() > 1) cv::cvtColor(grey, grey, channels == 4 ? cv::COLOR_BGRA2GRAY
                                                                        : cv::COLOR_BGR2GRAY);
        cv::Mat out;
        cv::normalize(grey, out, 0, 255, cv::NORM_MINMAX, CV_8U);
        return out;
    } catch (const cv_bridge::Exception& e) {
        throw InputError(topic + ": cannot convert the " + msg.encoding + " image (" + e.what() +
                         ")");
    } catch (const cv::Exception& e) {
        throw InputError(topic + ": cannot convert the " + msg.encoding + " image (" + e.what() +
                         ")");
    }
}

cv::Mat ImageToMat(const sensor_msgs::CompressedImage& msg, const std::string& topic) {
    if (msg.data.empty()) throw InputError(topic + ": empty compressed image");
    cv::Mat decoded;
    try {
        decoded = cv::imdecode(msg.data, cv::IMREAD_ANYCOLOR);
    } catch (const cv::Exception& e) {
        throw InputError(topic + ": cannot decode the compressed image (" + e.what() + ")");
    }
    if (decoded.empty())
        throw InputError(topic + ": cannot decode the compressed image (format '" + msg.format +
                         "')");
    if (decoded.channels() == 4) cv::cvtColor(decoded, decoded, cv::COLOR_BGRA2BGR);
    if (decoded.depth() != CV_8U) {
        cv::Mat scaled;
        cv::normalize(decoded, scaled, 0, 255, cv::NORM_MINMAX, CV_8U);
        decoded = scaled;
    }
    return decoded;
}

StereoCameraModel CameraFromInfo(const sensor_msgs::CameraInfo& left,
                                 const sensor_msgs::CameraInfo& right, bool rectify,
                                 const std::string& where) {
    const auto fail = [&](const std::string& field, const std::string& what) {
        throw InputError(where + ": field '" + field + "': " + what);
    };
    if (left.width == 0 || left.height == 0) fail("width", "the left camera_info has no size");
    if (right.width != left.width || right.height != left.height)
        fail("width", "left " + std::to_string(left.width) + "x" + std::to_string(left.height) +
                          " and right " + std::to_string(right.width) + "x" +
                          std::to_string(right.height) + " differ");
    for (const double v : left.P) if (!Finite(v)) fail("P", "the left P has a non-finite value");
    for (const double v : right.P) if (!Finite(v)) fail("P", "the right P has a non-finite value");
    const double fx = left.P[0], fy = left.P[5];
    if (!(fx > 0.0) || !(fy > 0.0))
        fail("P", "the left P's focal lengths must be positive (P is all zero for an "
                  "uncalibrated camera)");
    if (std::abs(right.P[0] - fx) > 1e-6 * fx || std::abs(right.P[5] - fy) > 1e-6 * fy)
        fail("P", "left and right P have different focal lengths: not a rectified pair");
    const double baseline = -right.P[3] / right.P[0];
    if (!(baseline > 0.0))
        fail("P", "the right P(0,3) must be -fx * baseline < 0 (got " +
                      std::to_string(right.P[3]) + "): is the right camera_info the left one's?");
    StereoCameraModel model;
    model.camera.fx = fx;
    model.camera.fy = fy;
    model.camera.cx = left.P[2];
    model.camera.cy = left.P[6];
    model.camera.width = static_cast<int>(left.width);
    model.camera.height = static_cast<int>(left.height);
    model.camera.baseline_m = baseline;
    if (!rectify) return model;

    const cv::Size size(static_cast<int>(left.width), static_cast<int>(left.height));
    RectifyMaps maps;
    const auto map = [&](const sensor_msgs::CameraInfo& info, const char* side, cv::Mat& m1,
                         cv::Mat& m2) {
        if (info.distortion_model != "plumb_bob" && info.distortion_model != "rational_polynomial" &&
            !(info.distortion_model.empty() && info.D.empty()))
            fail("distortion_model", std::string("the ") + side + " camera's model '" +
                                         info.distortion_model +
                                         "' is not plumb_bob or rational_polynomial");
        for (const double v : info.K) if (!Finite(v)) fail("K", "non-finite value");
        for (const double v : info.R) if (!Finite(v)) fail("R", "non-finite value");
        for (const double v : info.D) if (!Finite(v)) fail("D", "non-finite value");
        if (!(info.K[0] > 0.0) || !(info.K[4] > 0.0))
            fail("K", std::string("the ") + side + " camera's focal lengths must be positive");
        const cv::Matx33d K(info.K.data()), R(info.R.data());
        const cv::Matx34d P(info.P.data());
        cv::initUndistortRectifyMap(K, cv::Mat(info.D, true), R, P.get_minor<3, 3>(0, 0), size,
                                    CV_16SC2, m1, m2);
    };
    map(left, "left", maps.left1, maps.left2);
    map(right, "right", maps.right1, maps.right2);
    model.maps = std::move(maps);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) model.R_rect_raw(r, c) = left.R[static_cast<size_t>(3 * r + c)];
    if (!model.R_rect_raw.isUnitary(1e-3)) fail("R", "the left R is not a rotation");
    return model;
}

sensor_msgs::CameraInfo MakeCameraInfo(const PinholeCamera& camera, bool right) {
    const CameraInfoMatrices m = RectifiedCameraInfo(camera, right);
    sensor_msgs::CameraInfo info;
    info.width = static_cast<uint32_t>(camera.width);
    info.height = static_cast<uint32_t>(camera.height);
    info.distortion_model = "plumb_bob";
    info.D = m.d;
    std::copy(m.k.begin(), m.k.end(), info.K.begin());
    std::copy(m.r.begin(), m.r.end(), info.R.begin());
    std::copy(m.p.begin(), m.p.end(), info.P.begin());
    return info;
}

std::vector<Box2D> ToBoxes(const dynobs_msgs::ImageBoxArray& msg, const std::string& topic) {
    std::vector<Box2D> boxes;
    boxes.reserve(msg.boxes.size());
    for (const dynobs_msgs::ImageBox& b : msg.boxes) {
        const std::string where = topic + ": box " + std::to_string(boxes.size()) + ": ";
        for (const float v : {b.x, b.y, b.width, b.height, b.score})
            if (!std::isfinite(v)) throw InputError(where + "non-finite value");
        if (!(b.width > 0.f) || !(b.height > 0.f))
            throw InputError(where + "width and height must be positive");
        if (b.score < 0.f || b.score > 1.f) throw InputError(where + "score must be in [0, 1]");
        Box2D box;
        box.x = b.x;
        box.y = b.y;
        box.w = b.width;
        box.h = b.height;
        box.score = b.score;
        boxes.push_back(box);
    }
    return boxes;
}

Eigen::Isometry3d ToEigen(const geometry_msgs::Transform& t) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
    T.linear() =
        Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
            .normalized()
            .toRotationMatrix();
    return T;
}

geometry_msgs::Transform ToTransformMsg(const Eigen::Isometry3d& T) {
    return FillTransform<geometry_msgs::Transform>(T);
}

double ToSeconds(const ros::Time& t) {
    char text[32];
    const int n = std::snprintf(text, sizeof text, "%u.%09u", t.sec, t.nsec);
    double seconds = 0.0;
    std::from_chars(text, text + n, seconds);  // correctly rounded, whatever the locale
    return seconds;
}

ros::Time ToRosTime(double s, const std::string& what) {
    if (!std::isfinite(s) || s < 0.0 ||
        s >= static_cast<double>(std::numeric_limits<uint32_t>::max()))
        throw InputError(what + ": time " + std::to_string(s) +
                         " s is not a ROS 1 time (0 .. 2^32 s)");
    return ros::Time(s);
}

}  // namespace dynobs::ros1
