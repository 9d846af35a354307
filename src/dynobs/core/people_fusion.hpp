#pragma once
/// Fusion of 2-D box tracks and 3-D cluster tracks (paper Section III-F): a cluster track that
/// people boxes are associated with often enough is a person, hence dynamic.
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace dynobs {

struct FusionConfig {
    /// gamma: f_a above this makes a cluster track a person [1/s] (paper Section IV-A: 1.5).
    double min_association_frequency_hz{1.5};
    /// f_a = associations within the last window_s / window_s [s].
    double window_s{1.0};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const FusionConfig& config);

/// Fusion of 2-D and 3-D tracks (paper III-F): the association frequency f_a of each cluster
/// track; f_a is reset when a box track is associated with clusters of different cluster tracks.
/// An association counts once per frame and cluster track, at times in (t - window_s, t].
/// Reset rule: each box track remembers the cluster track it was last associated with; when it
/// is associated with another one, the histories of both are cleared (the old track was not
/// that person, or the new one is a different object), and the history of the new one restarts
/// with this association. State older than window_s is pruned, so memory stays bounded.
class PeopleFusion {
public:
    explicit PeopleFusion(const FusionConfig& config) : config_(config) {}
    /// One frame: pairs (box_track_id, cluster_track_id) of this frame's 2-D/3-D associations,
    /// with cluster ids after this frame's re-association; pairs with a negative id (untracked)
    /// are ignored. time_s must not decrease.
    void Update(double time_s, const std::vector<std::pair<int, int>>& associations);
    /// f_a of a cluster track at the last Update time [1/s] (0 when unknown).
    double AssociationFrequency(int cluster_track_id) const;
    /// True when f_a > gamma.
    bool IsPerson(int cluster_track_id) const;
    /// Moves the history of cluster track from_id to to_id (re-association by the motion model),
    /// merged with any history of to_id; box tracks last associated with from_id follow it.
    void Relabel(int from_id, int to_id);

private:
    struct BoxMemory {
        int cluster_track_id;
        double last_time_s;
    };
    void Record(int cluster_track_id, double time_s);
    void Prune();
    FusionConfig config_;
    double last_time_s_{0.0};
    std::map<int, std::deque<double>> association_times_s_;  ///< per cluster track, ascending
    std::map<int, BoxMemory> last_cluster_of_box_;           ///< per box track
};

}  // namespace dynobs
