#pragma once
/// calib.yaml of a dataset (see docs/dataset-format.md): either an already rectified pinhole pair,
/// or an unrectified rig that is rectified here with cv::stereoRectify (CALIB_ZERO_DISPARITY,
/// alpha 0) and cv::initUndistortRectifyMap. Camera frames follow OpenCV (x right, y down, z fwd).
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

/// An unrectified stereo rig in OpenCV's conventions.
struct StereoRig {
    Eigen::Matrix3d K1{Eigen::Matrix3d::Identity()};  ///< left intrinsics [px]
    Eigen::Matrix3d K2{Eigen::Matrix3d::Identity()};  ///< right intrinsics [px]
    std::vector<double> D1, D2;  ///< distortion k1 k2 p1 p2 [k3 [k4 k5 k6]] (4, 5 or 8 values)
    Eigen::Matrix3d R{Eigen::Matrix3d::Identity()};  ///< X_right = R * X_left + T
    Eigen::Vector3d T{Eigen::Vector3d::Zero()};      ///< [m], about (-baseline, 0, 0)
    int width{0}, height{0};                         ///< image size of both cameras [px]
};

/// The rectified geometry of a rig (cv::stereoRectify outputs).
struct Rectification {
    PinholeCamera camera;                             ///< rectified left camera, baseline = |T|
    Eigen::Matrix3d R1{Eigen::Matrix3d::Identity()};  ///< X_rect_left = R1 * X_raw_left
    Eigen::Matrix3d R2{Eigen::Matrix3d::Identity()};  ///< X_rect_right = R2 * X_raw_right
    Eigen::Matrix<double, 3, 4> P1{Eigen::Matrix<double, 3, 4>::Zero()};  ///< rectified left [px]
    Eigen::Matrix<double, 3, 4> P2{Eigen::Matrix<double, 3, 4>::Zero()};  ///< rectified right [px]
};

/// What calib.yaml says, ready for use.
struct Calibration {
    /// Rectified left camera at full resolution. width/height are 0 when a pinhole file omits
    /// them (the dataset takes them from the images then).
    PinholeCamera camera;
    /// Set for the rig form: the images must be remapped with MakeRectifyMaps(*rig).
    std::optional<StereoRig> rig;
    /// R1 of the rectification (identity for the pinhole form): the rectified left camera is the
    /// raw one rotated, so T_world_rectified = T_world_camera * R_rect_raw^T.
    Eigen::Matrix3d R_rect_raw{Eigen::Matrix3d::Identity()};
    /// Pose of the (raw) left camera in the body frame whose poses poses.txt holds, if given.
    std::optional<Eigen::Isometry3d> T_body_camera;
};

/// Parses and checks calib.yaml; InputError "path: field 'x': ..." for any bad input.
Calibration LoadCalibration(const std::string& path);

/// LoadCalibration of calib.yaml's text; `name` stands for the file in messages.
Calibration ParseCalibration(const std::string& yaml_text, const std::string& name);

/// InputError "path: field 'cx': principal point must be in [0, W] pixels ..." unless the
/// principal point of `camera` (with its size) lies in the image.
void CheckPrincipalPoint(const std::string& path, const PinholeCamera& camera);

/// cv::stereoRectify(CALIB_ZERO_DISPARITY, alpha 0) of a checked rig.
Rectification RectifyRig(const StereoRig& rig);

/// cv::remap maps (CV_16SC2 + CV_16UC1) taking raw images to rectified ones, same size.
struct RectifyMaps {
    cv::Mat left1, left2, right1, right2;
};
RectifyMaps MakeRectifyMaps(const StereoRig& rig);

/// Writes the pinhole form (fx fy cx cy baseline_m width height) with round-trip precision.
void WriteCalibration(const std::string& path, const PinholeCamera& camera);

}  // namespace dynobs
