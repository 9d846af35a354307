#include "dynobs/core/class_history.hpp"

#include <algorithm>
#include <iterator>

namespace dynobs {
namespace {

/// Orders class decisions (time [s], class) by time.
constexpr auto kByTime = [](const auto& a, const auto& b) { return a.first < b.first; };

}  // namespace

ObjectClass ClassHistory::Update(int track_id, double time_s, ObjectClass frame_class) {
    auto it = history_.find(track_id);
    if (frame_class != ObjectClass::kUncertain) {  // ordered by time even if out of order
        it = history_.try_emplace(track_id).first;
        const std::pair<double, ObjectClass> entry(time_s, frame_class);
        it->second.insert(std::upper_bound(it->second.begin(), it->second.end(), entry, kByTime),
                          entry);
    }
    if (it == history_.end()) return ObjectClass::kUncertain;
    auto& entries = it->second;
    const double oldest_s = time_s - tau_s_;
    while (!entries.empty() && entries.front().first < oldest_s) entries.pop_front();
    if (entries.empty()) {
        history_.erase(it);
        return ObjectClass::kUncertain;
    }
    const ObjectClass first = entries.front().second;
    for (const auto& e : entries)
        if (e.second != first) return ObjectClass::kUncertain;
    return static_cast<int>(entries.size()) >= min_decisions_ ? first : ObjectClass::kUncertain;
}

void ClassHistory::Relabel(int from_id, int to_id) {
    if (from_id == to_id) return;
    auto from = history_.extract(from_id);
    if (from.empty()) return;
    auto& target = history_[to_id];
    target.insert(target.end(), from.mapped().begin(), from.mapped().end());
    std::stable_sort(target.begin(), target.end(), kByTime);
}

void ClassHistory::Prune(double time_s) {
    const double oldest_s = time_s - tau_s_;
    for (auto it = history_.begin(); it != history_.end();) {
        auto& entries = it->second;
        while (!entries.empty() && entries.front().first < oldest_s) entries.pop_front();
        it = entries.empty() ? history_.erase(it) : std::next(it);
    }
}

}  // namespace dynobs
