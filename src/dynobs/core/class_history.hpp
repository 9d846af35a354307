#pragma once
/// The class of a track over the horizon tau (paper Section III-D): one frame's votes are
/// evidence, a class is what the track's decisions within tau agree on.
#include <deque>
#include <map>
#include <utility>

#include "dynobs/core/motion_classifier.hpp"

namespace dynobs {

/// Per-track class over the horizon tau: the frame class when all decisions of the track within
/// the last tau seconds agree and there are at least min_consistent_decisions of them,
/// kUncertain when they disagree or are too few.
class ClassHistory {
public:
    /// Reads tau_s and min_consistent_decisions; the config must be valid.
    explicit ClassHistory(const ClassifierConfig& config)
        : tau_s_(config.tau_s), min_decisions_(config.min_consistent_decisions) {}
    /// Adds the frame decision (kUncertain adds none) and returns the track's class.
    ObjectClass Update(int track_id, double time_s, ObjectClass frame_class);
    /// Moves the history of `from_id` to `to_id` (track re-association), merged by time.
    void Relabel(int from_id, int to_id);
    /// Forgets decisions older than time_s - tau_s, and tracks left with none.
    void Prune(double time_s);

private:
    double tau_s_;
    int min_decisions_;
    std::map<int, std::deque<std::pair<double, ObjectClass>>> history_;
};

}  // namespace dynobs
