#pragma once
/// What a stereo recording holds, free of ROS: its topic and frame names and the content of its
/// camera_info and image messages, as a rectified stereo camera driver with image_proc records
/// them. `dynobs sim --bag` (ROS 1, ros/) and `dynobs sim --mcap` (ROS 2, ros2/) both write so,
/// and tools/ros2-reference/write-reference.mjs uses the same names.
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

/// The names of a stereo recording.
struct StereoRecordingNames {
    /// sensor_msgs/Image topics (with /compressed appended for PNG CompressedImage).
    std::string left_image{"/stereo/left/image_rect"};
    std::string right_image{"/stereo/right/image_rect"};
    /// sensor_msgs/CameraInfo topics: the image topic's namespace + camera_info.
    std::string left_info{"/stereo/left/camera_info"};
    std::string right_info{"/stereo/right/camera_info"};
    /// dynobs_msgs/ImageBoxArray of the people boxes, stamped as the left image.
    std::string people{"/stereo/left/people"};
    std::string world_frame{"world"};                 ///< parent of left_frame on /tf
    std::string left_frame{"stereo_left_optical"};    ///< the rectified left camera
    std::string right_frame{"stereo_right_optical"};  ///< on /tf_static, baseline along left x
};

/// What a recording of these names holds, for the CLI's report: "L, R, their camera_info, /tf
/// world -> left" with "/compressed (PNG)" after L and R when `compressed`, and the people topic
/// when `people`.
std::string DescribeRecording(const StereoRecordingNames& names, bool compressed, bool people);

/// The matrices of a rectified pinhole camera's camera_info (plumb_bob, D zero, R identity); the
/// right one has P(0,3) = -fx * baseline.
struct CameraInfoMatrices {
    std::vector<double> d;       ///< 5 zeros
    std::array<double, 9> k{};   ///< intrinsics, row-major
    std::array<double, 9> r{};   ///< rectification rotation: the identity
    std::array<double, 12> p{};  ///< projection, 3x4 row-major
};
CameraInfoMatrices RectifiedCameraInfo(const PinholeCamera& camera, bool right);

/// The encoding of a raw image message of `image`: "mono8" for CV_8UC1, "bgr8" for CV_8UC3;
/// empty for any other type.
std::string RawImageEncoding(const cv::Mat& image);

/// An image as a PNG sensor_msgs/CompressedImage has it.
struct PngImage {
    std::string format;  ///< image_transport's: "mono8; png compressed " or "bgr8; png ..."
    std::vector<std::uint8_t> data;
};
/// `image` (CV_8UC1 or CV_8UC3) as PNG; InputError naming `where` when it cannot be encoded.
PngImage EncodePng(const cv::Mat& image, const std::string& where);

}  // namespace dynobs
