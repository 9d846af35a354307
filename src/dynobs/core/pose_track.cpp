#include "dynobs/core/pose_track.hpp"

#include <algorithm>
#include <cmath>

namespace dynobs {
namespace {

/// Linear in translation, slerp in rotation; alpha in [0, 1] from a to b.
Eigen::Isometry3d Interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                              double alpha) {
    const Eigen::Quaterniond qa(a.rotation()), qb(b.rotation());
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = qa.slerp(alpha, qb).toRotationMatrix();  // slerp takes the shorter arc
    out.translation() = (1.0 - alpha) * a.translation() + alpha * b.translation();
    return out;
}

}  // namespace

std::optional<Eigen::Isometry3d> PoseAt(const PoseTrack& track, double t, double tolerance_s,
                                        double max_gap_s) {
    const std::vector<StampedPose>& p = track.poses;
    if (p.empty() || !std::isfinite(t)) return std::nullopt;
    if (t <= p.front().time_s)
        return p.front().time_s - t <= tolerance_s ? std::optional(p.front().pose) : std::nullopt;
    if (t >= p.back().time_s)
        return t - p.back().time_s <= tolerance_s ? std::optional(p.back().pose) : std::nullopt;
    // First pose strictly after t; its predecessor is at or before t.
    const auto after = std::upper_bound(
        p.begin(), p.end(), t, [](double time, const StampedPose& s) { return time < s.time_s; });
    const StampedPose& a = *(after - 1);
    const StampedPose& b = *after;
    if (t == a.time_s) return a.pose;  // exact match: no round trip through quaternions
    if (b.time_s - a.time_s > max_gap_s) {
        const StampedPose& nearest = (t - a.time_s <= b.time_s - t) ? a : b;
        if (std::abs(t - nearest.time_s) <= tolerance_s) return nearest.pose;
        return std::nullopt;
    }
    return Interpolate(a.pose, b.pose, (t - a.time_s) / (b.time_s - a.time_s));
}

PoseTrack ComposeTrack(const PoseTrack& T_world_body, const Eigen::Isometry3d& T_body_camera) {
    PoseTrack out = T_world_body;
    for (StampedPose& p : out.poses) p.pose = p.pose * T_body_camera;
    return out;
}

}  // namespace dynobs
