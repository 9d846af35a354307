#include "dynobs/core/box_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace dynobs {
namespace {

struct Pair {
    double iou;
    int box;
    int track;
};

bool IsEmpty(const Box2D& b) { return !(b.w > 0.f && b.h > 0.f); }

Eigen::Vector4f Corners(const Box2D& b) { return {b.x, b.y, b.w, b.h}; }

/// Every (box, track) pair with IoU >= min_iou, highest IoU first; ties by box index, then track
/// index, so the result does not depend on the sort implementation.
std::vector<Pair> GatedPairsByIou(const std::vector<Box2D>& boxes,
                                  const std::vector<Box2D>& last_boxes, double min_iou) {
    std::vector<Pair> pairs;
    for (size_t i = 0; i < boxes.size(); ++i)
        for (size_t j = 0; j < last_boxes.size(); ++j) {
            const double iou = Iou(boxes[i], last_boxes[j]);
            if (iou >= min_iou) pairs.push_back({iou, static_cast<int>(i), static_cast<int>(j)});
        }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
        if (a.iou != b.iou) return a.iou > b.iou;
        if (a.box != b.box) return a.box < b.box;
        return a.track < b.track;
    });
    return pairs;
}

}  // namespace

std::string Validate(const BoxTrackerConfig& config) {
    if (!(config.min_iou > 0.0 && config.min_iou <= 1.0))
        return "min_iou must lie in (0, 1] (0 would chain boxes that do not overlap)";
    if (!(std::isfinite(config.max_age_s) && config.max_age_s > 0.0))
        return "max_age_s must be a finite time > 0 [s]";
    return {};
}

double Iou(const Box2D& a, const Box2D& b) {
    if (IsEmpty(a) || IsEmpty(b)) return 0.0;
    const double iw = std::min(double{a.x} + a.w, double{b.x} + b.w) - std::max(a.x, b.x);
    const double ih = std::min(double{a.y} + a.h, double{b.y} + b.h) - std::max(a.y, b.y);
    const double inter = std::max(iw, 0.0) * std::max(ih, 0.0);
    const double uni = double{a.w} * a.h + double{b.w} * b.h - inter;
    return uni > 0.0 ? inter / uni : 0.0;
}

std::vector<Box2D> BoxTracker::Update(double time_s, std::vector<Box2D> boxes) {
    tracks_.erase(
        std::remove_if(tracks_.begin(), tracks_.end(),
                       [&](const Track& t) { return time_s - t.last_seen_s > config_.max_age_s; }),
        tracks_.end());
    std::vector<Box2D> last_boxes;
    last_boxes.reserve(tracks_.size());
    for (const Track& t : tracks_) last_boxes.push_back(t.last_box);

    // Section III-E: greedy IoU association, each live track continued by at most one box.
    for (Box2D& b : boxes) b.track_id = -1;
    std::vector<bool> track_used(tracks_.size(), false);
    for (const Pair& p : GatedPairsByIou(boxes, last_boxes, config_.min_iou)) {
        Box2D& box = boxes[static_cast<size_t>(p.box)];
        if (box.track_id >= 0 || track_used[static_cast<size_t>(p.track)]) continue;
        Track& track = tracks_[static_cast<size_t>(p.track)];
        track_used[static_cast<size_t>(p.track)] = true;
        box.track_id = track.id;
        const double dt = time_s - track.last_seen_s;
        track.velocity = dt > 0.0 ? Eigen::Vector4f((Corners(box) - Corners(track.last_box)) /
                                                    static_cast<float>(dt))
                                  : track.velocity;
        track.last_box = box;
        track.last_seen_s = time_s;
    }
    for (Box2D& b : boxes) {
        if (b.track_id >= 0) continue;
        b.track_id = next_id_++;
        tracks_.push_back({b.track_id, b, time_s});
    }
    last_update_s_ = time_s;
    return boxes;
}

std::vector<Box2D> BoxTracker::Carry(double time_s) const {
    std::vector<Box2D> carried;
    if (!last_update_s_ || time_s - *last_update_s_ > config_.max_age_s) return carried;
    const float dt = static_cast<float>(time_s - *last_update_s_);
    for (const Track& t : tracks_) {
        if (t.last_seen_s != *last_update_s_) continue;  // not seen by the last detection
        Box2D b = t.last_box;
        const Eigen::Vector4f moved = Corners(b) + t.velocity * dt;
        b.x = moved[0];
        b.y = moved[1];
        b.w = std::max(moved[2], 0.f);
        b.h = std::max(moved[3], 0.f);
        if (IsEmpty(b)) continue;
        carried.push_back(b);
    }
    return carried;
}

}  // namespace dynobs
