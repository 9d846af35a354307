#pragma once
/// Tracking by detection of 2-D people boxes with IoU (paper Section III-E): box tracks B_{t,k}.
#include <optional>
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
/// When it runs only on every n-th frame (people_detector.every_n_frames), Carry() gives the
/// frames between the boxes of the last detection moved on at their image velocity.
class BoxTracker {
public:
    explicit BoxTracker(const BoxTrackerConfig& config) : config_(config) {}
    /// Assigns track ids to the boxes of one frame (greedy by decreasing IoU against the last box
    /// of each live track, each track at most once; unmatched boxes start new tracks); returns the
    /// boxes with track_id set, in input order. Ids start at 0 and are never reused. Tracks
    /// last seen more than max_age_s before time_s are dropped first. time_s must not decrease.
    /// A track continued by a box also takes the box's image velocity since the track's last
    /// box (x, y, w and h each [px/s]); a new track stands still.
    std::vector<Box2D> Update(double time_s, std::vector<Box2D> boxes);

    /// The boxes of the tracks that the last Update saw, each moved from its box by its image
    /// velocity times (time_s - that Update's time), with track_id set; none before the first
    /// Update or once time_s is more than max_age_s after it. Changes nothing: a frame without
    /// a detection carries the last detection's boxes and leaves the tracks to the next one.
    std::vector<Box2D> Carry(double time_s) const;

private:
    struct Track {
        int id;
        Box2D last_box;
        double last_seen_s;
        Eigen::Vector4f velocity{Eigen::Vector4f::Zero()};  ///< of x, y, w, h [px/s]
    };
    BoxTrackerConfig config_;
    std::vector<Track> tracks_;  ///< live tracks, oldest id first
    int next_id_{0};
    std::optional<double> last_update_s_;
};

}  // namespace dynobs
