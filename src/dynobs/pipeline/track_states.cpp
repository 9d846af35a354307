#include "dynobs/pipeline/track_states.hpp"

#include <algorithm>

namespace dynobs {
namespace {

/// The x-y measurement of a cluster for the motion model (Section III-G; ground_position.hpp).
Eigen::Vector2d GroundPosition(const Cluster& c) { return c.GroundXy().cast<double>(); }

}  // namespace

TrackStates::TrackStates(const TrackerConfig& tracking, const ClassifierConfig& classification,
                         const MotionConfig& motion, const FusionConfig& fusion)
    : tracker_(tracking),
      class_history_(classification),
      fusion_(fusion),
      motion_(motion),
      stopped_mover_travel_m_(classification.stopped_mover_travel_m),
      max_mover_extent_m_(classification.max_displaced_extent_m) {}

void TrackStates::RecordMover(int track_id, const Cluster& cluster) {
    const Eigen::Vector2f at = cluster.GroundXy();
    const auto [it, is_new] = movers_.try_emplace(track_id, Mover{0, 0.0, at});
    Mover& m = it->second;
    if (!is_new) m.path_m += static_cast<double>((at - m.last).norm());
    m.last = at;
    m.points = cluster.indices.size();
}

bool TrackStates::IsStoppedMover(int track_id, const Cluster& cluster) const {
    const auto it = movers_.find(track_id);
    if (!(stopped_mover_travel_m_ > 0.0) || it == movers_.end()) return false;
    const Eigen::Vector3f extent = cluster.max - cluster.min;
    return it->second.path_m >= stopped_mover_travel_m_ &&
           static_cast<double>(extent.head<2>().maxCoeff()) <= max_mover_extent_m_ &&
           2 * cluster.indices.size() >= it->second.points;
}

bool TrackStates::WasMoving(int track_id) const {
    const auto it = last_class_.find(track_id);
    return it != last_class_.end() && IsMoving(it->second);
}

TrackAssignment TrackStates::Associate(double time_s, const std::vector<Cluster>& clusters) {
    for (const auto& [id, object_class] : last_class_) {
        if (!IsMoving(object_class)) continue;
        const auto m = motion_.Find(id);
        if (m && !m->lost) tracker_.SetPrediction(id, motion_.Predicted(id, time_s)->cast<float>());
    }
    std::vector<Eigen::Vector3f> centroids;
    centroids.reserve(clusters.size());
    for (const Cluster& cluster : clusters)
        centroids.emplace_back(cluster.GroundXy().x(), cluster.GroundXy().y(),
                               cluster.centroid.z());
    return tracker_.Update(centroids);
}

void TrackStates::UpdateMotion(double time_s, const std::vector<Cluster>& clusters,
                               const std::vector<bool>& is_new, std::vector<int>& track_ids) {
    std::vector<Measurement> measurements;
    measurements.reserve(clusters.size());
    for (size_t k = 0; k < clusters.size(); ++k)
        measurements.push_back(
            {track_ids[k], GroundPosition(clusters[k]), is_new[k], WasMoving(track_ids[k])});
    // The one place where a track changes its id: every store follows.
    for (const auto& [new_id, old_id] : motion_.Update(time_s, std::move(measurements))) {
        tracker_.Relabel(new_id, old_id);
        class_history_.Relabel(new_id, old_id);
        fusion_.Relabel(new_id, old_id);
        std::replace(track_ids.begin(), track_ids.end(), new_id, old_id);
    }
}

void TrackStates::UpdateFusion(double time_s,
                               const std::vector<std::pair<int, int>>& associations) {
    fusion_.Update(time_s, associations);
}

std::vector<ObjectClass> TrackStates::Classify(double time_s, const std::vector<int>& track_ids,
                                               const std::vector<ObjectClass>& frame_classes,
                                               const std::vector<Cluster>& clusters) {
    std::vector<ObjectClass> classes;
    classes.reserve(track_ids.size());
    for (size_t k = 0; k < track_ids.size(); ++k) {
        const int id = track_ids[k];
        ObjectClass c = class_history_.Update(id, time_s, frame_classes[k]);
        // Section III-F: a person is dynamic, whatever its motion votes say.
        if (fusion_.IsPerson(id)) c = ObjectClass::kPerson;
        // A mover's path and size come from frames whose class and own evidence (its votes or
        // a people box) both say moving, not from tau's memory of them.
        if (c == ObjectClass::kPerson ||
            (c == ObjectClass::kDynamic && frame_classes[k] == ObjectClass::kDynamic))
            RecordMover(id, clusters[k]);
        else if (!IsMoving(c) && IsStoppedMover(id, clusters[k]))
            c = ObjectClass::kDynamic;
        last_class_[id] = c;
        classes.push_back(c);
    }
    return classes;
}

std::optional<MovingObject> TrackStates::MovingState(int track_id) const {
    if (!WasMoving(track_id)) return std::nullopt;
    return motion_.Find(track_id);
}

std::vector<MovingObject> TrackStates::LostMoving() const {
    std::vector<MovingObject> lost;
    for (const MovingObject& m : motion_.Objects())
        if (m.lost && WasMoving(m.track_id)) lost.push_back(m);
    return lost;
}

void TrackStates::EndFrame(double time_s, const std::vector<int>& track_ids) {
    class_history_.Prune(time_s);
    std::map<int, ObjectClass> kept;
    for (const int id : track_ids) kept.emplace(id, last_class_.at(id));
    for (const MovingObject& m : motion_.Objects()) {
        const auto it = last_class_.find(m.track_id);
        if (it != last_class_.end()) kept.emplace(m.track_id, it->second);
    }
    last_class_ = std::move(kept);
    for (auto it = movers_.begin(); it != movers_.end();)
        it = last_class_.count(it->first) > 0 ? std::next(it) : movers_.erase(it);
}

}  // namespace dynobs
