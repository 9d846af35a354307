#pragma once
/// The stereo camera of two camera_info messages (ROS 1 sensor_msgs/CameraInfo or ROS 2
/// sensor_msgs/msg/CameraInfo), from their plain arrays: image_proc's convention, free of ROS.
#include <array>
#include <cstdint>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"
#include "dynobs/io/calibration.hpp"

namespace dynobs {

/// The fields of one camera_info that the camera is made of (ROS 2 names them d, k, r, p).
struct CameraInfoArrays {
    std::uint32_t width{0}, height{0};  ///< [px]
    std::string distortion_model;       ///< "plumb_bob", "rational_polynomial", "" with no D
    std::vector<double> D;              ///< distortion coefficients
    std::array<double, 9> K{};          ///< intrinsics, row-major
    std::array<double, 9> R{};          ///< rectification rotation, row-major
    std::array<double, 12> P{};         ///< projection, 3x4 row-major
};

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
StereoCameraModel CameraFromArrays(const CameraInfoArrays& left, const CameraInfoArrays& right,
                                   bool rectify, const std::string& where);

/// T_world_rectified of the rectified left camera from tf's T_world_camera of the camera_info's
/// (raw) optical frame: the rectified camera is the raw one rotated by R_rect_raw.
inline Eigen::Isometry3d RectifiedPose(const Eigen::Isometry3d& T_world_camera,
                                       const StereoCameraModel& model) {
    Eigen::Isometry3d T = T_world_camera;
    T.linear() = T_world_camera.linear() * model.R_rect_raw.transpose();
    return T;
}

}  // namespace dynobs
