#include "dynobs/core/tracker.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dynobs {
namespace {

struct Pair {
    float distance_m;
    int current;
    int previous;
};

/// Every (current, previous) pair within the gate, closest first; ties by current index, then
/// previous index, so the result does not depend on the sort implementation.
std::vector<Pair> GatedPairsByDistance(const std::vector<Eigen::Vector3f>& current,
                                       const std::vector<Eigen::Vector3f>& previous,
                                       double gate_m) {
    std::vector<Pair> pairs;
    for (size_t i = 0; i < current.size(); ++i)
        for (size_t j = 0; j < previous.size(); ++j) {
            const float d = (current[i] - previous[j]).norm();
            if (static_cast<double>(d) <= gate_m)
                pairs.push_back({d, static_cast<int>(i), static_cast<int>(j)});
        }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
        if (a.distance_m != b.distance_m) return a.distance_m < b.distance_m;
        if (a.current != b.current) return a.current < b.current;
        return a.previous < b.previous;
    });
    return pairs;
}

}  // namespace

std::string Validate(const TrackerConfig& config) {
    if (!(std::isfinite(config.max_association_distance_m) &&
          config.max_association_distance_m > 0.0))
        return "max_association_distance_m must be a finite distance > 0 [m]";
    return {};
}

TrackAssignment ClusterTracker::Update(const std::vector<Eigen::Vector3f>& centroids) {
    TrackAssignment out;
    out.track_ids.assign(centroids.size(), -1);
    out.is_new.assign(centroids.size(), false);
    std::vector<bool> previous_used(previous_centroids_.size(), false);
    // Section III-C2: greedy closest-centroid association, each previous centroid once.
    for (const Pair& p :
         GatedPairsByDistance(centroids, previous_centroids_, config_.max_association_distance_m)) {
        const auto i = static_cast<size_t>(p.current);
        const auto j = static_cast<size_t>(p.previous);
        if (out.track_ids[i] >= 0 || previous_used[j]) continue;
        out.track_ids[i] = previous_ids_[j];
        previous_used[j] = true;
    }
    for (size_t i = 0; i < centroids.size(); ++i) {
        if (out.track_ids[i] >= 0) continue;
        out.track_ids[i] = next_id_++;  // a newly appeared object
        out.is_new[i] = true;
    }
    for (size_t j = 0; j < previous_ids_.size(); ++j)
        if (!previous_used[j]) out.lost_track_ids.push_back(previous_ids_[j]);
    previous_centroids_ = centroids;
    previous_ids_ = out.track_ids;
    return out;
}

void ClusterTracker::SetPrediction(int track_id, const Eigen::Vector2f& predicted_xy) {
    const auto it = std::find(previous_ids_.begin(), previous_ids_.end(), track_id);
    if (it != previous_ids_.end())
        previous_centroids_[static_cast<size_t>(it - previous_ids_.begin())].head<2>() =
            predicted_xy;
}

void ClusterTracker::Relabel(int from_id, int to_id) {
    if (from_id == to_id) return;
    assert(to_id >= 0);
    assert(std::find(previous_ids_.begin(), previous_ids_.end(), to_id) == previous_ids_.end());
    std::replace(previous_ids_.begin(), previous_ids_.end(), from_id, to_id);
    // An id never handed out must not be handed out again later.
    next_id_ = std::max(next_id_, to_id + 1);
}

}  // namespace dynobs
