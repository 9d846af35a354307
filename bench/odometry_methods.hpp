#pragma once
/// The odometries that bench/odometry_comparison.cpp runs side by side (issue 13): dynobs's
/// stereo odometry (FeatureTracker + StereoOdometry, as the pipeline runs them) and OpenCV
/// contrib's RGB-D odometries (cv::rgbd, OpenCV 4.6) fed with the depth of the same disparity.
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::bench {

/// Depth range of every method, as OdometryConfig's landmark range [m].
inline constexpr float kMinDepth_m = 0.3f;
inline constexpr float kMaxDepth_m = 20.0f;

/// One frame as every method sees it: the stereo frame and the shared SGBM + WLS disparity.
struct OdometryInput {
    const StereoFrame* frame{nullptr};  ///< full resolution
    const DisparityImage* disparity{nullptr};
    PinholeCamera camera_d;  ///< the camera at the disparity resolution
    cv::Mat grey_d;          ///< the left image, grey, at the disparity resolution (CV_8UC1)
    /// fx_d * baseline / d at the disparity resolution (CV_32F metres); NaN where d <= 0 or the
    /// depth lies outside [kMinDepth_m, kMaxDepth_m].
    cv::Mat depth_d;
};

/// Fills grey_d and depth_d of `in` from its frame, disparity and camera_d.
void MakeRgbdImages(OdometryInput& in);

/// What one method gives for one frame.
struct OdometryStep {
    /// T_odom_camera, in the method's own odometry frame; nullopt while it has no pose yet
    /// (dynobs before its ground fit).
    std::optional<Eigen::Isometry3d> T_odom_camera;
    bool failed{false};  ///< compute() returned false, threw, or dynobs flagged the frame
};

/// An odometry run frame by frame, in time order.
class OdometryMethod {
public:
    virtual ~OdometryMethod() = default;
    virtual std::string name() const = 0;
    /// True when it reads OdometryInput's grey_d and depth_d (their making counts in its time).
    virtual bool uses_rgbd_images() const { return true; }
    virtual OdometryStep Step(const OdometryInput& in) = 0;
};

/// FeatureTracker + StereoOdometry with the default PipelineConfig, no corners left out.
std::unique_ptr<OdometryMethod> MakeDynobsOdometry();

/// cv::rgbd::RgbdOdometry, FastICPOdometry and RgbdICPOdometry frame to frame, the relative
/// motions chained; `camera_d` is the camera of the depth images.
enum class RgbdKind { kRgbd, kFastIcp, kRgbdIcp };
std::unique_ptr<OdometryMethod> MakeOpenCvOdometry(RgbdKind kind, const PinholeCamera& camera_d);

}  // namespace dynobs::bench
