#include "dynobs/io/stereo_camera_model.hpp"

#include <cmath>
#include <functional>
#include <opencv2/calib3d.hpp>

#include "dynobs/io/errors.hpp"

namespace dynobs {
namespace {

bool Finite(double v) { return std::isfinite(v); }

/// The rectify maps of one camera (cv::initUndistortRectifyMap with its K, D, R and P).
void RectifyMapsOf(const CameraInfoArrays& info, const char* side, const cv::Size& size,
                   cv::Mat& m1, cv::Mat& m2,
                   const std::function<void(const std::string&, const std::string&)>& fail) {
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
}

}  // namespace

StereoCameraModel CameraFromArrays(const CameraInfoArrays& left, const CameraInfoArrays& right,
                                   bool rectify, const std::string& where) {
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
    RectifyMapsOf(left, "left", size, maps.left1, maps.left2, fail);
    RectifyMapsOf(right, "right", size, maps.right1, maps.right2, fail);
    model.maps = std::move(maps);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) model.R_rect_raw(r, c) = left.R[static_cast<size_t>(3 * r + c)];
    if (!model.R_rect_raw.isUnitary(1e-3)) fail("R", "the left R is not a rotation");
    return model;
}

}  // namespace dynobs
