#include "dynobs_ros/conversions.hpp"

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/image_decode.hpp"
#include "dynobs/io/stereo_recording.hpp"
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

}  // namespace

cv::Mat ImageToMat(const sensor_msgs::Image& msg, const std::string& topic) {
    if (IsDecodableEncoding(msg.encoding))
        return DecodeRawImage({msg.encoding, msg.width, msg.height, msg.step,
                               msg.is_bigendian != 0, msg.data.data(), msg.data.size()},
                              topic);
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
    return DecodeCompressedImage(msg.data.data(), msg.data.size(), msg.format, topic);
}

namespace {

CameraInfoArrays ArraysOf(const sensor_msgs::CameraInfo& info) {
    CameraInfoArrays a;
    a.width = info.width;
    a.height = info.height;
    a.distortion_model = info.distortion_model;
    a.D = info.D;
    std::copy(info.K.begin(), info.K.end(), a.K.begin());
    std::copy(info.R.begin(), info.R.end(), a.R.begin());
    std::copy(info.P.begin(), info.P.end(), a.P.begin());
    return a;
}

}  // namespace

StereoCameraModel CameraFromInfo(const sensor_msgs::CameraInfo& left,
                                 const sensor_msgs::CameraInfo& right, bool rectify,
                                 const std::string& where) {
    return CameraFromArrays(ArraysOf(left), ArraysOf(right), rectify, where);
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
    return ReadPeopleBoxes(msg, topic);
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

double ToSeconds(const ros::Time& t) { return StampSeconds(t.sec, t.nsec); }

ros::Time ToRosTime(double s, const std::string& what) {
    if (!std::isfinite(s) || s < 0.0 ||
        s >= static_cast<double>(std::numeric_limits<uint32_t>::max()))
        throw InputError(what + ": time " + std::to_string(s) +
                         " s is not a ROS 1 time (0 .. 2^32 s)");
    return ros::Time(s);
}

}  // namespace dynobs::ros1
