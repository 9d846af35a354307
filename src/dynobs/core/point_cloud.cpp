#include "dynobs/core/point_cloud.hpp"

#include <cassert>
#include <cmath>

namespace dynobs {

Cloud DisparityToCloud(const DisparityImage& disparity, const PinholeCamera& camera_at_disparity,
                       int stride, float min_disparity_px) {
    Cloud points;
    DisparityToCloud(disparity, camera_at_disparity, points, stride, min_disparity_px);
    return points;
}

void DisparityToCloud(const DisparityImage& disparity, const PinholeCamera& camera_at_disparity,
                      Cloud& points, int stride, float min_disparity_px) {
    points.clear();
    // Contract: the camera has the disparity's resolution (SgbmDisparity::CameraAt), stride >= 1.
    const PinholeCamera& cam = camera_at_disparity;
    const bool ok = stride >= 1 && cam.width == disparity.width && cam.height == disparity.height &&
                    disparity.values.size() == static_cast<size_t>(disparity.width) *
                                                   static_cast<size_t>(disparity.height);
    assert(ok && "DisparityToCloud: camera size must equal disparity size, stride >= 1");
    if (!ok) return;
    // z = fx b / d; x = (u - cx) z / fx = (u - cx) b / d; y = (v - cy) z / fy. With
    // q = b / d, one division per pixel gives all three coordinates.
    const auto b = static_cast<float>(cam.baseline_m);
    const auto fx = static_cast<float>(cam.fx);
    const auto fx_over_fy = static_cast<float>(cam.fx / cam.fy);
    const auto cx = static_cast<float>(cam.cx);
    const auto cy = static_cast<float>(cam.cy);
    const int w = disparity.width, h = disparity.height;
    points.reserve(static_cast<size_t>((w + stride - 1) / stride) *
                   static_cast<size_t>((h + stride - 1) / stride));
    for (int v = 0; v < h; v += stride) {
        const float* row =
            disparity.values.data() + static_cast<size_t>(v) * static_cast<size_t>(w);
        const float y_scale = (static_cast<float>(v) - cy) * fx_over_fy;
        for (int u = 0; u < w; u += stride) {
            const float d = row[u];
            // The negated comparison also drops NaN; an infinite disparity would give z = 0.
            if (!(d > min_disparity_px) || std::isinf(d)) continue;
            const float q = b / d;
            points.emplace_back((static_cast<float>(u) - cx) * q, y_scale * q, fx * q);
        }
    }
}

Cloud TransformCloud(const Cloud& points, const Eigen::Isometry3f& T_world_camera) {
    const Eigen::Matrix3f R = T_world_camera.linear();
    const Eigen::Vector3f t = T_world_camera.translation();
    Cloud out(points.size());
    for (size_t i = 0; i < points.size(); ++i) out[i] = R * points[i] + t;
    return out;
}

}  // namespace dynobs
