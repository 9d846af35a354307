#include "dynobs/core/types.hpp"

#include <algorithm>
#include <cmath>

namespace dynobs {

PinholeCamera PinholeCamera::Downsampled(int factor) const {
    PinholeCamera c = *this;
    const double s = 1.0 / factor;
    c.fx = fx * s;
    c.fy = fy * s;
    // Pixel centres: a pixel u of the full image covers [u, u+1); keep the same ray geometry.
    c.cx = (cx + 0.5) * s - 0.5;
    c.cy = (cy + 0.5) * s - 0.5;
    c.width = width / factor;
    c.height = height / factor;
    return c;
}

std::optional<Eigen::Vector2f> PinholeCamera::Project(const Eigen::Vector3f& p) const {
    if (!(p.z() > 1e-6f)) return std::nullopt;
    const float inv_z = 1.f / p.z();
    return Eigen::Vector2f(static_cast<float>(fx) * p.x() * inv_z + static_cast<float>(cx),
                           static_cast<float>(fy) * p.y() * inv_z + static_cast<float>(cy));
}

bool PinholeCamera::Contains(const Eigen::Vector2f& uv) const {
    return uv.x() >= -0.5f && uv.y() >= -0.5f && uv.x() < static_cast<float>(width) - 0.5f &&
           uv.y() < static_cast<float>(height) - 0.5f;
}

std::string Validate(const PinholeCamera& c) {
    if (!(std::isfinite(c.fx) && c.fx > 0.0)) return "fx must be a positive number of pixels";
    if (!(std::isfinite(c.fy) && c.fy > 0.0)) return "fy must be a positive number of pixels";
    if (!std::isfinite(c.cx)) return "cx must be finite";
    if (!std::isfinite(c.cy)) return "cy must be finite";
    if (c.width <= 0 || c.height <= 0) return "width and height must be positive";
    if (!(std::isfinite(c.baseline_m) && c.baseline_m >= 0.0))
        return "baseline_m must be a non-negative number of metres";
    return {};
}

Cluster MakeCluster(const Cloud& points, std::vector<int> indices) {
    Cluster c;
    c.indices = std::move(indices);
    if (c.indices.empty()) return c;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    c.min = c.max = points[static_cast<size_t>(c.indices.front())];
    for (const int i : c.indices) {
        const Eigen::Vector3f& p = points[static_cast<size_t>(i)];
        sum += p.cast<double>();
        c.min = c.min.cwiseMin(p);
        c.max = c.max.cwiseMax(p);
    }
    c.centroid = (sum / static_cast<double>(c.indices.size())).cast<float>();
    return c;
}

std::vector<Cluster> ClustersFromLabels(const Cloud& points, const std::vector<int>& labels) {
    int num = 0;
    for (const int l : labels) num = std::max(num, l + 1);
    std::vector<std::vector<int>> members(static_cast<size_t>(num));
    for (size_t i = 0; i < labels.size(); ++i)
        if (labels[i] >= 0) members[static_cast<size_t>(labels[i])].push_back(static_cast<int>(i));
    std::vector<Cluster> clusters;
    clusters.reserve(members.size());
    for (auto& m : members)
        if (!m.empty()) clusters.push_back(MakeCluster(points, std::move(m)));
    return clusters;
}

const char* ToString(ObjectClass c) {
    switch (c) {
        case ObjectClass::kStatic: return "static";
        case ObjectClass::kDynamic: return "dynamic";
        case ObjectClass::kUncertain: return "uncertain";
        case ObjectClass::kPerson: return "person";
    }
    return "unknown";
}

}  // namespace dynobs
