#include "dynobs/core/people_fusion.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iterator>
#include <utility>

namespace dynobs {
namespace {

/// Timestamps are sums of frame periods; an association exactly window_s old is outside the
/// window even when rounding makes it look a hair younger [s].
constexpr double kTimeTolerance_s{1e-6};
/// Shortest window accepted, well above the tolerance (no camera runs at 1 kHz) [s].
constexpr double kMinWindow_s{1e-3};

}  // namespace

std::string Validate(const FusionConfig& config) {
    if (!(std::isfinite(config.min_association_frequency_hz) &&
          config.min_association_frequency_hz >= 0.0))
        return "min_association_frequency_hz must be a finite frequency >= 0 [1/s]";
    if (!(std::isfinite(config.window_s) && config.window_s >= kMinWindow_s))
        return "window_s must be a finite time >= 0.001 [s]";
    return {};
}

void PeopleFusion::Update(double time_s, const std::vector<std::pair<int, int>>& associations) {
    assert(time_s >= last_time_s_ ||
           (association_times_s_.empty() && last_cluster_of_box_.empty()));
    last_time_s_ = time_s;
    Prune();
    for (const auto& [box_id, cluster_id] : associations) {
        if (box_id < 0 || cluster_id < 0) continue;
        auto it = last_cluster_of_box_.find(box_id);
        if (it != last_cluster_of_box_.end() && it->second.cluster_track_id != cluster_id) {
            // Section III-F: box track B^j was associated with another cluster track, reset.
            association_times_s_.erase(it->second.cluster_track_id);
            association_times_s_.erase(cluster_id);
        }
        last_cluster_of_box_[box_id] = {cluster_id, time_s};
        Record(cluster_id, time_s);
    }
}

void PeopleFusion::Record(int cluster_track_id, double time_s) {
    std::deque<double>& times = association_times_s_[cluster_track_id];
    if (times.empty() || times.back() < time_s) times.push_back(time_s);
}

void PeopleFusion::Prune() {
    const double oldest_s = last_time_s_ - config_.window_s + kTimeTolerance_s;
    for (auto it = association_times_s_.begin(); it != association_times_s_.end();) {
        std::deque<double>& times = it->second;
        while (!times.empty() && times.front() <= oldest_s) times.pop_front();
        it = times.empty() ? association_times_s_.erase(it) : std::next(it);
    }
    for (auto it = last_cluster_of_box_.begin(); it != last_cluster_of_box_.end();)
        it = it->second.last_time_s <= oldest_s ? last_cluster_of_box_.erase(it) : std::next(it);
}

double PeopleFusion::AssociationFrequency(int cluster_track_id) const {
    const auto it = association_times_s_.find(cluster_track_id);
    if (it == association_times_s_.end()) return 0.0;
    const double oldest_s = last_time_s_ - config_.window_s + kTimeTolerance_s;
    const auto count =
        std::count_if(it->second.begin(), it->second.end(), [&](double t) { return t > oldest_s; });
    return static_cast<double>(count) / config_.window_s;
}

bool PeopleFusion::IsPerson(int cluster_track_id) const {
    return AssociationFrequency(cluster_track_id) > config_.min_association_frequency_hz;
}

void PeopleFusion::Relabel(int from_id, int to_id) {
    if (from_id == to_id) return;
    for (auto& [box_id, memory] : last_cluster_of_box_)
        if (memory.cluster_track_id == from_id) memory.cluster_track_id = to_id;
    const auto from = association_times_s_.find(from_id);
    if (from == association_times_s_.end()) return;
    std::deque<double> merged;
    std::deque<double>& to = association_times_s_[to_id];
    std::merge(from->second.begin(), from->second.end(), to.begin(), to.end(),
               std::back_inserter(merged));
    merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
    to = std::move(merged);
    association_times_s_.erase(from);
}

}  // namespace dynobs
