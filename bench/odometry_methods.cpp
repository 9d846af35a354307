#include "odometry_methods.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/rgbd/depth.hpp>

#include "dynobs/core/feature_tracker.hpp"
#include "dynobs/core/point_cloud.hpp"
#include "dynobs/core/stereo_odometry.hpp"

namespace dynobs::bench {

void MakeRgbdImages(OdometryInput& in) {
    const DisparityImage& d = *in.disparity;
    cv::Mat grey = in.frame->left;
    if (grey.channels() != 1)
        cv::cvtColor(grey, grey, grey.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    // As SgbmDisparity shrinks: cropped to a multiple of the factor, pixel-area averaging.
    const int f = std::max(1, grey.cols / std::max(1, d.width));
    cv::resize(grey(cv::Rect(0, 0, d.width * f, d.height * f)), in.grey_d,
               cv::Size(d.width, d.height), 0.0, 0.0, cv::INTER_AREA);
    // NaN, not 0, for no depth: RgbdOdometry's depth pyramid (pyrDown) would average a 0 with
    // its valid neighbours into a false depth inside the range; NaN stays invalid at every level
    // (OpenCV masks NaN, and FastICP patches it to its own invalid value, 0).
    in.depth_d.create(d.height, d.width, CV_32F);
    const float fb = static_cast<float>(in.camera_d.fx * in.camera_d.baseline_m);
    for (int v = 0; v < d.height; ++v) {
        float* row = in.depth_d.ptr<float>(v);
        for (int u = 0; u < d.width; ++u) {
            const float disparity = d.at(u, v);
            const float z = disparity > 0.f ? fb / disparity : 0.f;
            // FastICP has no depth range of its own: the range is applied here for all.
            row[u] =
                z >= kMinDepth_m && z <= kMaxDepth_m ? z : std::numeric_limits<float>::quiet_NaN();
        }
    }
}

namespace {

/// The pipeline's odometry: corners on the stereo worker (GenerateCloud), the pose on the core
/// (ProcessCloud), with nothing left out.
class DynobsOdometry final : public OdometryMethod {
public:
    DynobsOdometry()
        : tracker_(PipelineConfig{}.odometry.features),
          odometry_(PipelineConfig{}.odometry, PipelineConfig{}.input_health) {}
    std::string name() const override { return "dynobs (FeatureTracker + StereoOdometry)"; }
    bool uses_rgbd_images() const override { return false; }

    OdometryStep Step(const OdometryInput& in) override {
        const StereoFrame& frame = *in.frame;
        const int downsample =
            std::max(1, static_cast<int>(std::lround(frame.camera.fx / in.camera_d.fx)));
        const FeatureFrame features = tracker_.Track(frame.left, *in.disparity, downsample);
        // The camera cloud is the pipeline's anyway; the odometry reads it only for the
        // ground fit, so it is made only until the fit succeeds (the first frame).
        const Cloud cloud =
            odometry_.ground().ok ? Cloud{} : DisparityToCloud(*in.disparity, in.camera_d);
        OdometryStatus status;
        const Eigen::Isometry3d T_world_camera = odometry_.Estimate(
            frame.time_s, features, FeatureExclusion{}, cloud, frame.camera, &status);
        OdometryStep step;
        step.failed = status.flagged || status.initialising;
        if (!status.initialising) step.T_odom_camera = T_world_camera;
        return step;
    }

private:
    FeatureTracker tracker_;
    StereoOdometry odometry_;
};

cv::Mat CameraMatrix(const PinholeCamera& c) {
    return (cv::Mat_<double>(3, 3) << c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0);
}

/// Documented defaults everywhere but the camera matrix and, where the method has one, the
/// depth range (the default 0-4 m is a Kinect's; FastICP has none and gets it in depth_d).
cv::Ptr<cv::rgbd::Odometry> CreateOdometry(RgbdKind kind, const PinholeCamera& camera_d) {
    const cv::Mat K = CameraMatrix(camera_d);
    switch (kind) {
        case RgbdKind::kRgbd:
            return cv::rgbd::RgbdOdometry::create(K, kMinDepth_m, kMaxDepth_m);
        case RgbdKind::kFastIcp:
            return cv::rgbd::FastICPOdometry::create(K);
        case RgbdKind::kRgbdIcp:
            return cv::rgbd::RgbdICPOdometry::create(K, kMinDepth_m, kMaxDepth_m);
    }
    return {};
}

/// Frame to frame: Rt of compute(previous, current) maps previous-camera points into the current
/// camera (dst_p = Rt src_p), so T_previous_current = Rt^-1. A failed frame keeps the last
/// motion (constant velocity, as StereoOdometry predicts a flagged frame).
class OpenCvOdometry final : public OdometryMethod {
public:
    OpenCvOdometry(RgbdKind kind, const PinholeCamera& camera_d)
        : kind_(kind), odometry_(CreateOdometry(kind, camera_d)) {}
    std::string name() const override {
        switch (kind_) {
            case RgbdKind::kRgbd:
                return "cv::rgbd::RgbdOdometry";
            case RgbdKind::kFastIcp:
                return "cv::rgbd::FastICPOdometry";
            case RgbdKind::kRgbdIcp:
                return "cv::rgbd::RgbdICPOdometry";
        }
        return "?";
    }

    OdometryStep Step(const OdometryInput& in) override {
        // Depth and image are copied: the frame caches (pyramids, normals) refer to them.
        cv::Ptr<cv::rgbd::OdometryFrame> current =
            cv::rgbd::OdometryFrame::create(in.grey_d.clone(), in.depth_d.clone());
        OdometryStep step;
        if (previous_) {
            cv::Mat Rt;
            bool ok = false;
            try {
                ok = odometry_->compute(previous_, current, Rt);
            } catch (const cv::Exception&) {
                ok = false;
            }
            if (ok) {
                Eigen::Matrix4d m;
                cv::cv2eigen(Rt, m);
                motion_ = Eigen::Isometry3d(m).inverse();
            }
            step.failed = !ok;
            T_odom_camera_ = T_odom_camera_ * motion_;
        }
        previous_ = current;
        step.T_odom_camera = T_odom_camera_;
        return step;
    }

private:
    RgbdKind kind_;
    cv::Ptr<cv::rgbd::Odometry> odometry_;
    cv::Ptr<cv::rgbd::OdometryFrame> previous_;
    Eigen::Isometry3d T_odom_camera_{Eigen::Isometry3d::Identity()};
    Eigen::Isometry3d motion_{Eigen::Isometry3d::Identity()};  ///< T_previous_current
};

}  // namespace

std::unique_ptr<OdometryMethod> MakeDynobsOdometry() { return std::make_unique<DynobsOdometry>(); }

std::unique_ptr<OdometryMethod> MakeOpenCvOdometry(RgbdKind kind, const PinholeCamera& camera_d) {
    return std::make_unique<OpenCvOdometry>(kind, camera_d);
}

}  // namespace dynobs::bench
