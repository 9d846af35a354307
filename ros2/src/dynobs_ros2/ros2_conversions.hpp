#pragma once
/// The pipeline's and the simulator's types as ROS 2 messages (ros2_messages*.hpp): stamps,
/// images, camera_info, transforms. The content comes from dynobs/messages/, shared with ROS 1.
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "dynobs/core/types.hpp"
#include "dynobs_ros2/ros2_messages.hpp"

namespace dynobs::ros2 {

/// Nanoseconds since the epoch of `s` seconds, rounded to the nearest nanosecond of the decimal
/// text of s (so that 1.05 is 1050000000 ns, not 1049999999); InputError "what: ..." when s is
/// negative, not finite or past ROS 2's int32 seconds.
std::uint64_t ToNanoseconds(double s, const std::string& what);
/// builtin_interfaces/Time of `ns` nanoseconds since the epoch.
Time ToTime(std::uint64_t ns);
/// A std_msgs/Header at `ns` in `frame_id`.
Header MakeHeader(std::uint64_t ns, const std::string& frame_id);

/// A sensor_msgs/Image of a CV_8UC1 (mono8) or CV_8UC3 (bgr8) image, rows without padding;
/// InputError naming `where` for another type.
Image ToImage(const cv::Mat& image, const Header& header, const std::string& where);
/// The image as PNG sensor_msgs/CompressedImage (image_transport's format string).
CompressedImage ToPngImage(const cv::Mat& image, const Header& header, const std::string& where);

/// camera_info of a rectified pinhole camera (RectifiedCameraInfo): plumb_bob, d zero, r the
/// identity; the right one's p(0,3) = -fx * baseline.
CameraInfo MakeCameraInfo(const PinholeCamera& camera, bool right, const Header& header);

/// The pose T_parent_child on tf: header's frame the parent.
TransformStamped MakeTransform(const Header& header, const std::string& child,
                               const Eigen::Isometry3d& T_parent_child);

}  // namespace dynobs::ros2
