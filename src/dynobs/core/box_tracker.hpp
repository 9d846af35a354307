#pragma once
/// Tracking by detection of 2-D people boxes with IoU (paper Section III-E): box tracks B_{t,k}.
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

struct BoxTrackerConfig {
    double min_iou{0.3};    ///< a box continues a box track from this IoU on [0..1]
    double max_age_s{0.5};  ///< a box track not seen for longer is dropped [s]
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const BoxTrackerConfig& config);

/// Intersection over union of two boxes (0 when either is empty).
double Iou(const Box2D& a, const Box2D& b);

/// Tracking by detection with IoU (paper III-E): box tracks B_{t,k}. The detector runs at
/// frame rate on a CPU, so boxes of consecutive frames overlap and no visual tracker is needed.
class BoxTracker {
public:
    explicit BoxTracker(const BoxTrackerConfig& config) : config_(config) {}
    /// Assigns track ids to the boxes of one frame (greedy by decreasing IoU against the last box
    /// of each live track, each track at most once; unmatched boxes start new tracks); returns the
    /// boxes with track_id set, in input order. Ids start at 0 and are never reused. Tracks
    /// last seen more than max_age_s before time_s are dropped first. time_s must not decrease.
    std::vector<Box2D> Update(double time_s, std::vector<Box2D> boxes);

private:
    struct Track {
        int id;
        Box2D last_box;
        double last_seen_s;
    };
    BoxTrackerConfig config_;
    std::vector<Track> tracks_;  ///< live tracks, oldest id first
    int next_id_{0};
};

}  // namespace dynobs
