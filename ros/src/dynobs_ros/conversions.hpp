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
#include "dynobs/io/stereo_camera_model.hpp"

namespace dynobs::ros1 {

/// The image as the pipeline takes it: mono8 for one-channel encodings, bgr8 for colour (16-bit
/// and float mono images are scaled to 8 bits as cv_bridge does): DecodeRawImage
/// (io/image_decode.hpp) for the encodings it knows, cv_bridge for the others (Bayer, YUV...). InputError "topic: ..." for an
/// unknown encoding, a size that does not match the data, or an empty image.
cv::Mat ImageToMat(const sensor_msgs::Image& msg, const std::string& topic);
/// A sensor_msgs/CompressedImage (JPEG, PNG) decoded as ImageToMat does (DecodeCompressedImage).
cv::Mat ImageToMat(const sensor_msgs::CompressedImage& msg, const std::string& topic);

/// CameraFromArrays (io/stereo_camera_model.hpp) of the two messages' K, D, R, P.
StereoCameraModel CameraFromInfo(const sensor_msgs::CameraInfo& left,
                                 const sensor_msgs::CameraInfo& right, bool rectify,
                                 const std::string& where);

/// camera_info of a rectified pinhole camera (plumb_bob, D zero, R identity); the right one has
/// P(0,3) = -fx * baseline.
sensor_msgs::CameraInfo MakeCameraInfo(const PinholeCamera& camera, bool right);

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
