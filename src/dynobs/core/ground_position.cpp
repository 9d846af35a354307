#include "dynobs/core/ground_position.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dynobs {
namespace {

/// The mean x-y of the points `by_bearing[first, last)` of `points`: one silhouette point.
/// (Of such a band only the half farther from the camera would lie nearer the grazing point on a
/// box's side, but it holds the stereo outliers behind an edge: it lost 1.5 points of MOTA on
/// the suite.)
Eigen::Vector2f SilhouettePoint(const Cloud& points,
                                const std::vector<std::pair<float, int>>& by_bearing, size_t first,
                                size_t last) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (size_t k = first; k < last; ++k)
        sum += points[static_cast<size_t>(by_bearing[k].second)].head<2>().cast<double>();
    return (sum / static_cast<double>(last - first)).cast<float>();
}

/// True when a point of `by_bearing[first, last)` projects within `margin_px` of the image's
/// left or right edge.
bool AtImageBorder(const Cloud& points, const std::vector<std::pair<float, int>>& by_bearing,
                   size_t first, size_t last, const PinholeCamera& camera,
                   const Eigen::Isometry3f& T_camera_world, double margin_px) {
    const auto lo = static_cast<float>(margin_px);
    const auto hi = static_cast<float>(camera.width - margin_px);
    for (size_t k = first; k < last; ++k) {
        const auto uv =
            camera.Project(T_camera_world * points[static_cast<size_t>(by_bearing[k].second)]);
        if (!uv || uv->x() < lo || uv->x() > hi) return true;
    }
    return false;
}

}  // namespace

std::string Validate(const GroundPositionConfig& c) {
    if (c.method != "silhouette" && c.method != "centroid")
        return "method must be silhouette or centroid";
    if (!(c.silhouette_fraction > 0.0 && c.silhouette_fraction <= 0.5))
        return "silhouette_fraction must be in (0, 0.5]";
    if (!(c.border_margin_px >= 0.0 && c.border_margin_px <= 1000.0))
        return "border_margin_px must be in [0, 1000]";
    return {};
}

Eigen::Vector2f GroundPosition(const Cloud& points, const Cluster& c, const PinholeCamera& camera,
                               const Eigen::Isometry3f& T_world_camera,
                               const GroundPositionConfig& config) {
    const Eigen::Vector2f centroid = c.centroid.head<2>();
    if (config.method == "centroid" || c.indices.empty()) return centroid;
    const Eigen::Vector2f eye = T_world_camera.translation().head<2>();
    const Eigen::Vector2f ahead = centroid - eye;
    if (!(ahead.norm() > 1e-3f)) return centroid;
    // Bearing of each point from the camera, relative to the centroid's: its tangent, so that
    // a point beside or behind the camera (no bearing within +-90 degrees) is seen.
    std::vector<std::pair<float, int>> by_bearing;
    by_bearing.reserve(c.indices.size());
    for (const int i : c.indices) {
        const Eigen::Vector2f r = points[static_cast<size_t>(i)].head<2>() - eye;
        const float along = ahead.dot(r);
        if (!(along > 0.f)) return centroid;
        by_bearing.emplace_back((ahead.x() * r.y() - ahead.y() * r.x()) / along, i);
    }
    const size_t n = by_bearing.size();
    if (n < 2) return centroid;
    const size_t k = std::max<size_t>(
        1, static_cast<size_t>(std::lround(config.silhouette_fraction * static_cast<double>(n))));
    // The k points of smallest bearing first, the k of largest last.
    std::nth_element(by_bearing.begin(), by_bearing.begin() + static_cast<long>(k - 1),
                     by_bearing.end());
    std::nth_element(by_bearing.begin() + static_cast<long>(k),
                     by_bearing.end() - static_cast<long>(k), by_bearing.end());
    const Eigen::Isometry3f T_camera_world = T_world_camera.inverse();
    if (AtImageBorder(points, by_bearing, 0, k, camera, T_camera_world, config.border_margin_px) ||
        AtImageBorder(points, by_bearing, n - k, n, camera, T_camera_world,
                      config.border_margin_px))
        return centroid;
    return 0.5f * (SilhouettePoint(points, by_bearing, 0, k) +
                   SilhouettePoint(points, by_bearing, n - k, n));
}

}  // namespace dynobs
