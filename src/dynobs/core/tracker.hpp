#pragma once
/// Closest-centroid 3-D tracking (paper Section III-C2): cluster tracks T_{t,k} with ids.
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

struct TrackerConfig {
    /// A current centroid is associated with a previous one only within this distance [m]
    /// (a jogger at 3 m/s moves 0.15 m between 20 Hz frames; 1 m also bridges dropped frames).
    double max_association_distance_m{1.0};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const TrackerConfig& config);

struct TrackAssignment {
    std::vector<int> track_ids;       ///< one per current cluster
    std::vector<bool> is_new;         ///< true where the cluster started a new track
    std::vector<int> lost_track_ids;  ///< previous tracks with no current cluster
};

/// Associates each current centroid with its closest previous centroid. Pairs are taken in
/// order of increasing distance, each previous centroid at most once, so when a cluster splits
/// the closest part keeps the id and the others start new tracks.
class ClusterTracker {
public:
    explicit ClusterTracker(const TrackerConfig& config) : config_(config) {}
    TrackAssignment Update(const std::vector<Eigen::Vector3f>& centroids);
    /// Gives the current cluster of track `from_id` the id `to_id` (re-association of a new
    /// track with a lost one by the motion model); later frames continue `to_id`.
    void Relabel(int from_id, int to_id);
    /// Moves the x-y of the stored previous centroid of track `track_id` (if present) to where its
    /// motion model expects it now, so a moving track is associated by its predicted position.
    void SetPrediction(int track_id, const Eigen::Vector2f& predicted_xy);
    /// The ids of the last Update (after Relabel).
    const std::vector<int>& current_ids() const { return previous_ids_; }

private:
    TrackerConfig config_;
    std::vector<Eigen::Vector3f> previous_centroids_;
    std::vector<int> previous_ids_;
    int next_id_{0};
};

}  // namespace dynobs
