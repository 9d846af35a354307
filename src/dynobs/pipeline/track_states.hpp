#pragma once
/// Everything the pipeline remembers about a track across frames, in one owner: its 3-D
/// association (Section III-C2), its class decisions over tau (III-D), its association with
/// people boxes (III-F), its Kalman filter (III-G) and its last class. A re-association of a new
/// track with a lost one (III-G) relabels all of them in one place.
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "dynobs/core/class_history.hpp"
#include "dynobs/core/motion.hpp"
#include "dynobs/core/people_fusion.hpp"
#include "dynobs/core/tracker.hpp"

namespace dynobs {

class TrackStates {
public:
    /// The configs must be valid.
    TrackStates(const TrackerConfig& tracking, const ClassifierConfig& classification,
                const MotionConfig& motion, const FusionConfig& fusion);

    /// Section III-C2: moving tracks are associated by their constant-velocity prediction at
    /// time_s, the others by their last centroid. One track id per cluster.
    TrackAssignment Associate(double time_s, const std::vector<Cluster>& clusters);

    /// Section III-G: updates the Kalman filters with the clusters' x-y centroids. A new track
    /// that continues a lost moving one takes the old id everywhere, `track_ids` included.
    void UpdateMotion(double time_s, const std::vector<Cluster>& clusters,
                      const std::vector<bool>& is_new, std::vector<int>& track_ids);

    /// Section III-F: this frame's associations of people boxes with cluster tracks, as
    /// (box track id, cluster track id) with the ids after UpdateMotion.
    void UpdateFusion(double time_s, const std::vector<std::pair<int, int>>& associations);

    /// Section III-D over tau, and III-F's rule: the class of each track from this frame's
    /// decision (kUncertain: none) and its decisions within tau; a track associated with people
    /// boxes more often than gamma (after UpdateFusion) is a person, hence dynamic.
    /// A track that has travelled ClassifierConfig::stopped_mover_travel_m while moving stays
    /// dynamic when its class turns static or uncertain, if its cluster is small enough and has
    /// at least half the points it had when last moving (it is still that object, not a piece of
    /// the static world that kept its id).
    std::vector<ObjectClass> Classify(double time_s, const std::vector<int>& track_ids,
                                      const std::vector<ObjectClass>& frame_classes,
                                      const std::vector<Cluster>& clusters);

    /// The Kalman state of a track classified moving this frame, if it has a filter.
    std::optional<MovingObject> MovingState(int track_id) const;
    /// The tracks classified moving when last seen, now predicted through an occlusion.
    std::vector<MovingObject> LostMoving() const;

    /// Forgets what no later frame can use: decisions older than tau, and the classes of tracks
    /// that were neither seen at time_s nor are kept by a motion filter.
    void EndFrame(double time_s, const std::vector<int>& track_ids);

private:
    bool WasMoving(int track_id) const;
    /// Extends the track's Mover by this frame's cluster.
    void RecordMover(int track_id, const Cluster& cluster);
    /// ClassifierConfig::stopped_mover_travel_m's rule for a track that is not moving now.
    bool IsStoppedMover(int track_id, const Cluster& cluster) const;

    ClusterTracker tracker_;
    ClassHistory class_history_;
    PeopleFusion fusion_;
    MotionEstimator motion_;
    std::map<int, ObjectClass> last_class_;  ///< last class output per track id
    /// What a track did while it was moving by its class and its own evidence.
    struct Mover {
        size_t points;         ///< its cluster's size when last moving
        double path_m;         ///< the length of its ground path [m]
        Eigen::Vector2f last;  ///< where it was last
    };
    std::map<int, Mover> movers_;
    double stopped_mover_travel_m_;
    double max_mover_extent_m_;
};

}  // namespace dynobs
