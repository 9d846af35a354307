#include "dynobs/core/motion.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <set>

namespace dynobs {
namespace {

struct Candidate {
    double likelihood;  ///< N(c_j | c_i, C_i) [1/m^2]
    size_t measurement;
    int old_id;
};

/// Most likely first; ties by measurement index, then old id (deterministic).
bool MoreLikely(const Candidate& a, const Candidate& b) {
    if (a.likelihood != b.likelihood) return a.likelihood > b.likelihood;
    if (a.measurement != b.measurement) return a.measurement < b.measurement;
    return a.old_id < b.old_id;
}

MovingObject ToObject(int id, const ConstantVelocityKalman& filter, bool lost, int updates) {
    MovingObject o;
    o.track_id = id;
    o.position = filter.position();
    o.velocity = filter.velocity();
    o.covariance = filter.covariance();
    o.lost = lost;
    o.num_updates = updates;
    return o;
}

}  // namespace

std::string Validate(const MotionConfig& config) {
    if (const std::string k = Validate(config.kalman); !k.empty()) return "kalman." + k;
    if (!(std::isfinite(config.max_lost_time_s) && config.max_lost_time_s >= 0.0))
        return "max_lost_time_s must be a finite time >= 0 [s]";
    if (!(std::isfinite(config.min_reassociation_likelihood) &&
          config.min_reassociation_likelihood > 0.0))
        return "min_reassociation_likelihood must be a finite density > 0 [1/m^2]";
    return {};
}

std::map<int, int> MotionEstimator::Update(double time_s, std::vector<Measurement> measurements) {
    const double dt_s = has_time_ ? time_s - time_s_ : 0.0;
    assert(dt_s >= 0.0 && "frames must come in time order");
    if (dt_s > 0.0)
        for (auto& [id, e] : filters_) e.filter.Predict(dt_s);
    time_s_ = time_s;
    has_time_ = true;

    const std::map<int, int> relabel = Reassociate(measurements);
    // New filters are made after the updates, from their parents' predictions.
    std::vector<std::pair<int, Entry>> born;
    for (const Measurement& m : measurements) {
        if (filters_.count(m.track_id) > 0) continue;
        const ConstantVelocityKalman* parent = Parent(m);
        born.emplace_back(m.track_id,
                          Entry{parent ? ConstantVelocityKalman(config_.kalman, m.position, *parent)
                                       : ConstantVelocityKalman(config_.kalman, m.position),
                                time_s, 1, false, m.is_moving});
    }
    std::set<int> measured;
    for (const Measurement& m : measurements) {
        measured.insert(m.track_id);
        const auto it = filters_.find(m.track_id);
        if (it == filters_.end()) continue;
        Entry& e = it->second;
        e.filter.Update(m.position);
        e.last_update_s = time_s;
        ++e.num_updates;
        e.lost = false;
        e.moving = m.is_moving;
    }
    filters_.insert(std::make_move_iterator(born.begin()), std::make_move_iterator(born.end()));
    for (auto it = filters_.begin(); it != filters_.end();) {
        Entry& e = it->second;
        e.lost = measured.count(it->first) == 0;
        if (e.lost && time_s - e.last_update_s > config_.max_lost_time_s)
            it = filters_.erase(it);
        else
            ++it;
    }
    return relabel;
}

std::map<int, int> MotionEstimator::Reassociate(std::vector<Measurement>& measurements) const {
    // p(j = i) = N(c_j | c_i, C_i) for every new track j and lost moving filter i (III-G).
    std::vector<Candidate> candidates;
    for (size_t k = 0; k < measurements.size(); ++k) {
        const Measurement& m = measurements[k];
        if (!m.is_new_track || filters_.count(m.track_id) > 0) continue;
        for (const auto& [id, e] : filters_) {
            if (!e.lost || !e.moving) continue;
            const double p = e.filter.Likelihood(m.position);
            if (p > config_.min_reassociation_likelihood) candidates.push_back({p, k, id});
        }
    }
    // Greedy, most likely pair first: each new track and each lost filter joins at most once.
    std::sort(candidates.begin(), candidates.end(), MoreLikely);
    std::map<int, int> relabel;
    std::set<size_t> joined_measurements;
    std::set<int> joined_filters;
    for (const Candidate& c : candidates) {
        if (joined_measurements.count(c.measurement) || joined_filters.count(c.old_id)) continue;
        joined_measurements.insert(c.measurement);
        joined_filters.insert(c.old_id);
        Measurement& m = measurements[c.measurement];
        relabel[m.track_id] = c.old_id;
        m.track_id = c.old_id;
        m.is_moving = true;  // it continues a moving track
    }
    return relabel;
}

const ConstantVelocityKalman* MotionEstimator::Parent(const Measurement& m) const {
    if (!config_.inherit_velocity) return nullptr;
    const ConstantVelocityKalman* parent = nullptr;
    double best = config_.min_reassociation_likelihood;
    for (const auto& [id, e] : filters_) {
        if (!e.moving) continue;
        const double p = e.filter.Likelihood(m.position);
        if (p > best) {
            best = p;
            parent = &e.filter;
        }
    }
    return parent;
}

std::vector<MovingObject> MotionEstimator::Objects() const {
    std::vector<MovingObject> objects;
    objects.reserve(filters_.size());
    for (const auto& [id, e] : filters_)
        objects.push_back(ToObject(id, e.filter, e.lost, e.num_updates));
    return objects;
}

std::optional<MovingObject> MotionEstimator::Find(int track_id) const {
    const auto it = filters_.find(track_id);
    if (it == filters_.end()) return std::nullopt;
    return ToObject(it->first, it->second.filter, it->second.lost, it->second.num_updates);
}

std::optional<Eigen::Vector2d> MotionEstimator::Predicted(int track_id, double time_s) const {
    const auto m = Find(track_id);
    if (!m) return std::nullopt;
    assert(!has_time_ || time_s >= time_s_);
    return m->position + (time_s - time_s_) * m->velocity;
}

}  // namespace dynobs
