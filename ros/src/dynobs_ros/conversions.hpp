#pragma once
/// ROS 1 input messages to the pipeline's types: images (raw or compressed, any encoding the CLI
/// accepts), the stereo camera from two camera_info messages, transforms, stamps. Shared by the
/// node and the bag reader; every bad message throws InputError naming the topic and field.
#include <dynobs_msgs/ImageBoxArray.h>
#include <geometry_msgs/Transform.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"
#include "dynobs/io/calibration.hpp"

namespace dynobs::ros1 {

/// The image as the pipeline takes it: mono8 for one-channel encodings, bgr8 for colour (16-bit
/// and float mono images are scaled to 8 bits as cv_bridge does). InputError "topic: ..." for an
/// unknown encoding, a size that does not match the data, or an empty image.
cv::Mat ImageToMat(const sensor_msgs::Image& msg, const std::string& topic);
/// A sensor_msgs/CompressedImage (JPEG, PNG) decoded as ImageToMat does.
cv::Mat ImageToMat(const sensor_msgs::CompressedImage& msg, const std::string& topic);

/// The rectified stereo camera of a pair of camera_info messages.
struct StereoCameraModel {
    PinholeCamera camera;  ///< rectified left camera at full resolution, baseline from P
    /// Set when the images are raw (rectify): the maps from raw to rectified pixels.
    std::optional<RectifyMaps> maps;
    /// The left camera_info's R: X_rect = R_rect_raw * X_raw (identity for rectified images).
    Eigen::Matrix3d R_rect_raw{Eigen::Matrix3d::Identity()};
};

/// The camera of image_proc's convention: fx, fy, cx, cy from the left P, baseline -P'(0,3)/fx'
/// from the right one. With `rectify` the images are raw and get rectified with (K, D, R, P) per
/// camera, as image_proc does; else they must already be rectified. InputError "where: field"
/// for a zero size, non-finite or non-positive focal lengths, a non-positive baseline, left and
/// right sizes or focal lengths that differ, or an unknown distortion model.
StereoCameraModel CameraFromInfo(const sensor_msgs::CameraInfo& left,
                                 const sensor_msgs::CameraInfo& right, bool rectify,
                                 const std::string& where);

/// camera_info of a rectified pinhole camera (plumb_bob, D zero, R identity); the right one has
/// P(0,3) = -fx * baseline.
sensor_msgs::CameraInfo MakeCameraInfo(const PinholeCamera& camera, bool right);

/// T_world_rectified of the rectified left camera from tf's T_world_camera of the camera_info's
/// (raw) optical frame: the rectified camera is the raw one rotated by R_rect_raw.
inline Eigen::Isometry3d RectifiedPose(const Eigen::Isometry3d& T_world_camera,
                                       const StereoCameraModel& model) {
    Eigen::Isometry3d T = T_world_camera;
    T.linear() = T_world_camera.linear() * model.R_rect_raw.transpose();
    return T;
}

/// Boxes of a dynobs_msgs/ImageBoxArray as the pipeline takes them (untracked). InputError
/// "topic: box K: ..." for a non-finite value, a non-positive size or a score outside [0, 1].
std::vector<Box2D> ToBoxes(const dynobs_msgs::ImageBoxArray& msg, const std::string& topic);

Eigen::Isometry3d ToEigen(const geometry_msgs::Transform& t);
geometry_msgs::Transform ToTransformMsg(const Eigen::Isometry3d& T);

/// Seconds since the epoch of a ROS time, and back [s]. ToSeconds is the double nearest to the
/// stamp's decimal value sec.nnnnnnnnn (one rounding; ros::Time::toSec() rounds twice), so that a
/// time written as text (times.txt) and as a stamp read back as the same double.
double ToSeconds(const ros::Time& t);
/// A ROS time of `s` seconds; InputError "what: ..." when s is negative, not finite or beyond
/// ROS 1's 32-bit seconds.
ros::Time ToRosTime(double s, const std::string& what);

}  // namespace dynobs::ros1
