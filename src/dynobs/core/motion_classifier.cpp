#include "dynobs/core/motion_classifier.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <optional>

#include "dynobs/core/occlusion.hpp"
#include "dynobs/core/point_grid.hpp"

namespace dynobs {
namespace {

bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

enum class PointVote { kStatic, kDynamic, kOutsideFov, kOccluded };

/// Everything one point's vote needs of the previous frame.
class Voter {
public:
    Voter(const ClassifierFrame& previous, const PointGrid& dense_grid, float radius_m,
          const ClassifierConfig& config)
        : previous_(previous),
          dense_grid_(dense_grid),
          T_camera_world_(previous.T_world_camera.inverse()),
          radius_m_(radius_m),
          noise_m_per_m2_(
              previous.camera.baseline_m > 0.0 && previous.camera.fx > 0.0
                  ? static_cast<float>(config.disparity_noise_px /
                                       (previous.camera.fx * previous.camera.baseline_m))
                  : 0.0f) {
        if (config.occlusion_samples > 0) occlusion_.emplace(previous, T_camera_world_, config);
    }

    /// Vote of the world point p of a cluster of track track_id.
    PointVote Vote(const Eigen::Vector3f& p, int track_id) {
        const Eigen::Vector3f p_camera = T_camera_world_ * p;
        const float radius = std::max(radius_m_, noise_m_per_m2_ * p_camera.z() * p_camera.z());
        if (OutsidePreviousView(previous_, p_camera, radius)) return PointVote::kOutsideFov;
        const auto uv = previous_.camera.Project(p_camera);
        if (occlusion_ && occlusion_->Occluded(*uv, p_camera.z(), track_id))
            return PointVote::kOccluded;
        // Static iff some point of h^d_{t-delta} is strictly closer than the radius: d/dt < l_NN.
        const bool has_near = dense_grid_.AnyCloserThan(p, radius);
        return has_near ? PointVote::kStatic : PointVote::kDynamic;
    }

private:
    const ClassifierFrame& previous_;
    const PointGrid& dense_grid_;
    Eigen::Isometry3f T_camera_world_;
    float radius_m_;
    float noise_m_per_m2_;  ///< depth noise per squared metre of depth [1/m]
    std::optional<OcclusionTest> occlusion_;
};

/// l_NN * dt [m], or nullopt when the frames cannot be compared (dt <= 0 or nothing observed).
std::optional<float> VotingRadius(double time_s, const ClassifierFrame& previous,
                                  const ClassifierConfig& config) {
    const double dt = time_s - previous.time_s;
    if (!(dt > 0.0) || previous.dense.empty()) return std::nullopt;
    return static_cast<float>(config.velocity_threshold_mps * dt);
}

/// Point count and centroid of each track's points in a frame's h^s.
struct TrackPoints {
    int count{0};
    Eigen::Vector3f sum{Eigen::Vector3f::Zero()};
};

std::map<int, TrackPoints> PointsByTrack(const ClassifierFrame& frame) {
    std::map<int, TrackPoints> tracks;
    for (size_t i = 0; i < frame.filtered.size(); ++i) {
        const int id = frame.point_track_ids[i];
        if (id < 0) continue;
        TrackPoints& t = tracks[id];
        ++t.count;
        t.sum += frame.filtered[i];
    }
    return tracks;
}

/// Whether each cluster moved as a whole since `previous` (ClusterVotes::displaced).
void MarkDisplaced(const Cloud& points, const std::vector<Cluster>& clusters,
                   const std::vector<int>& track_ids, const ClassifierFrame& previous,
                   float radius_m, const ClassifierConfig& config,
                   std::vector<ClusterVotes>& votes) {
    if (!(config.max_unseen_fraction > 0.0)) return;
    const std::map<int, TrackPoints> before = PointsByTrack(previous);
    const auto limit = static_cast<float>(config.max_unseen_fraction);
    for (size_t c = 0; c < clusters.size(); ++c) {
        const auto it = before.find(track_ids[c]);
        const auto n = static_cast<float>(clusters[c].indices.size());
        if (it == before.end() || n <= 0.f) continue;
        const ClusterVotes& v = votes[c];
        const auto unseen = static_cast<float>(v.num_outside_fov + v.num_occluded);
        const auto n_before = static_cast<float>(it->second.count);
        if (unseen > limit * n || std::abs(n - n_before) > limit * std::max(n, n_before)) continue;
        Eigen::Vector2f lo = Eigen::Vector2f::Constant(1e9f), hi = -lo;
        for (const int i : clusters[c].indices) {
            lo = lo.cwiseMin(points[static_cast<size_t>(i)].head<2>());
            hi = hi.cwiseMax(points[static_cast<size_t>(i)].head<2>());
        }
        if ((hi - lo).maxCoeff() > static_cast<float>(config.max_displaced_extent_m)) continue;
        const Eigen::Vector2f shift =
            clusters[c].centroid.head<2>() - (it->second.sum / n_before).head<2>();
        votes[c].displaced = shift.norm() >= radius_m;
    }
}

/// The larger of the x and y extents between the 10th and 90th percentiles of `xy` (reordered).
float Spread(std::vector<Eigen::Vector2f>& xy) {
    if (xy.size() < 2) return 0.f;
    float spread = 0.f;
    const auto lo = static_cast<long>(xy.size() / 10);
    const auto hi = static_cast<long>(xy.size() - 1) - lo;
    for (int axis = 0; axis < 2; ++axis) {
        const auto less = [axis](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
            return a[axis] < b[axis];
        };
        std::nth_element(xy.begin(), xy.begin() + lo, xy.end(), less);
        const float low = xy[static_cast<size_t>(lo)][axis];
        std::nth_element(xy.begin(), xy.begin() + hi, xy.end(), less);
        spread = std::max(spread, xy[static_cast<size_t>(hi)][axis] - low);
    }
    return spread;
}

}  // namespace

double VotingDepth(double max_depth_m, const PinholeCamera& camera_d,
                   const ClassifierConfig& config) {
    const double fb = camera_d.fx * camera_d.baseline_m;
    if (!(fb > 0.0) || !(config.depth_limit_margin_px > 0.0)) return max_depth_m;
    return fb / (fb / max_depth_m + config.depth_limit_margin_px);
}

bool OutsidePreviousView(const ClassifierFrame& previous, const Eigen::Vector3f& p_camera,
                         float radius_m) {
    const auto uv = previous.camera.Project(p_camera);
    // The search ball must lie within the depth to which the previous h^d is complete: a static
    // point just inside l_d had its earlier measurement, as likely just beyond it, cropped.
    return !uv || !previous.camera.Contains(*uv) ||
           static_cast<double>(p_camera.z() + radius_m) > previous.max_depth_m;
}

std::string Validate(const ClassifierConfig& c) {
    if (!PositiveFinite(c.delta_s)) return "delta_s must be a positive number of seconds";
    if (!PositiveFinite(c.velocity_threshold_mps))
        return "velocity_threshold_mps must be a positive speed [m/s]";
    if (c.min_dynamic_votes < 1) return "min_dynamic_votes must be >= 1";
    if (!(c.min_dynamic_fraction > 0.0 && c.min_dynamic_fraction <= 1.0))
        return "min_dynamic_fraction must be in (0, 1]";
    if (!(std::isfinite(c.tau_s) && c.tau_s >= 0.0))
        return "tau_s must be a non-negative number of seconds";
    if (c.min_votes < 1) return "min_votes must be >= 1";
    if (c.min_consistent_decisions < 1) return "min_consistent_decisions must be >= 1";
    if (c.occlusion_samples < 0) return "occlusion_samples must be >= 0 (0 disables occlusion)";
    if (!PositiveFinite(c.occlusion_radius_px))
        return "occlusion_radius_px must be a positive number of pixels";
    if (!(std::isfinite(c.occlusion_depth_margin_m) && c.occlusion_depth_margin_m >= 0.0))
        return "occlusion_depth_margin_m must be a non-negative number of metres";
    if (!(std::isfinite(c.disparity_noise_px) && c.disparity_noise_px >= 0.0))
        return "disparity_noise_px must be a non-negative number of pixels";
    if (!(std::isfinite(c.depth_limit_margin_px) && c.depth_limit_margin_px >= 0.0))
        return "depth_limit_margin_px must be a non-negative number of pixels";
    if (!(c.max_unseen_fraction >= 0.0 && c.max_unseen_fraction <= 1.0))
        return "max_unseen_fraction must be in [0, 1]";
    if (!PositiveFinite(c.max_displaced_extent_m))
        return "max_displaced_extent_m must be a positive length [m]";
    if (!(c.max_dynamic_spread_m >= 0.0 && c.max_dynamic_spread_m <= 1e3))
        return "max_dynamic_spread_m must be in [0, 1000] [m]";
    if (!(c.stopped_mover_travel_m >= 0.0 && c.stopped_mover_travel_m <= 1e3))
        return "stopped_mover_travel_m must be in [0, 1000] [m]";
    return {};
}

ObjectClass DecideClass(const ClusterVotes& votes, const ClassifierConfig& config) {
    if (votes.displaced) return ObjectClass::kDynamic;
    const int num_votes = votes.num_static + votes.num_dynamic;
    if (num_votes < config.min_votes || num_votes <= 0) return ObjectClass::kUncertain;
    const double fraction = static_cast<double>(votes.num_dynamic) / num_votes;
    const bool compact = !(config.max_dynamic_spread_m > 0.0) ||
                         static_cast<double>(votes.dynamic_spread_m) <= config.max_dynamic_spread_m;
    if ((votes.num_dynamic >= config.min_dynamic_votes && compact) ||
        fraction >= config.min_dynamic_fraction)
        return ObjectClass::kDynamic;
    return ObjectClass::kStatic;
}

std::vector<ClusterVotes> VoteClusters(const Cloud& points, double time_s,
                                       const std::vector<Cluster>& clusters,
                                       const std::vector<int>& cluster_track_ids,
                                       const ClassifierFrame& previous,
                                       const ClassifierConfig& config) {
    assert(cluster_track_ids.size() == clusters.size());
    assert(previous.point_track_ids.size() == previous.filtered.size());
    std::vector<ClusterVotes> out(clusters.size());
    const std::optional<float> radius = VotingRadius(time_s, previous, config);
    if (!radius || clusters.empty()) return out;
    // A cell of the radius keeps each query to 3^3 cells.
    const PointGrid dense_grid(previous.dense, *radius);
    Voter voter(previous, dense_grid, *radius, config);
    std::vector<Eigen::Vector2f> dynamic_xy;
    for (size_t c = 0; c < clusters.size(); ++c) {
        ClusterVotes& v = out[c];
        dynamic_xy.clear();
        for (const int i : clusters[c].indices) {
            const Eigen::Vector3f& p = points[static_cast<size_t>(i)];
            switch (voter.Vote(p, cluster_track_ids[c])) {
                case PointVote::kStatic:
                    ++v.num_static;
                    break;
                case PointVote::kDynamic:
                    ++v.num_dynamic;
                    dynamic_xy.push_back(p.head<2>());
                    break;
                case PointVote::kOutsideFov:
                    ++v.num_outside_fov;
                    break;
                case PointVote::kOccluded:
                    ++v.num_occluded;
                    break;
            }
        }
        v.dynamic_spread_m = Spread(dynamic_xy);
    }
    MarkDisplaced(points, clusters, cluster_track_ids, previous, *radius, config, out);
    for (ClusterVotes& v : out) v.frame_class = DecideClass(v, config);
    return out;
}

}  // namespace dynobs
