#pragma once
/// The image side of the stereo odometry (issue 13): corners of the left image tracked from
/// frame to frame by pyramidal Lucas-Kanade with a forward-backward check, topped up with new
/// FAST corners where the image has none, each with the disparity the pipeline already computed
/// (no second matching). It sees only images, so it runs on the stereo worker beside the core.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dynobs/core/stereo.hpp"

namespace dynobs {

struct FeatureTrackerConfig {
    /// Corners are found and tracked on the left image shrunk by this factor (the matcher's
    /// is 2): Lucas-Kanade's subpixel accuracy stays well below a pixel of the full image.
    int downsample_factor{2};
    /// Corners kept per frame: tracked ones first, new ones where the grid has room.
    int max_features{240};
    /// Image cells across: new corners go to cells with fewer than their share, so that the
    /// features cover the whole view (a PnP on one corner is ill-conditioned).
    int grid_cols{8};
    int grid_rows{5};  ///< image cells down (see grid_cols)
    /// FAST corner threshold; where it finds fewer corners than the grid has room for (low
    /// texture), the search is repeated at half the threshold, down to min_fast_threshold
    /// [grey levels].
    int fast_threshold{12};
    int min_fast_threshold{3};  ///< the lowest FAST threshold of that search [grey levels]
    /// No new corner within this distance of a tracked one, in pixels of the tracked image [px].
    double min_distance_px{6.0};
    /// Lucas-Kanade window side in pixels of the tracked image [px].
    int window_px{11};
    int pyramid_levels{2};  ///< Lucas-Kanade pyramid levels above the tracked image
    /// Forward-backward check: a track whose backward track lands further than this from its
    /// start is dropped, in pixels of the tracked image [px].
    double max_forward_backward_px{0.5};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const FeatureTrackerConfig& config);

/// One corner in one frame.
struct Feature {
    int id{0};             ///< the same for the whole life of its track
    float u{0.f}, v{0.f};  ///< full-resolution left image [px]
    /// Disparity at (u, v) in full-resolution pixels; <= 0 when the matcher gave none.
    float disparity{0.f};
};

/// The features of one frame.
struct FeatureFrame {
    std::vector<Feature> features;
    int tracked{0};  ///< of them, tracked from the previous frame (the rest are new)
};

class FeatureTracker {
public:
    /// Throws ConfigError naming the field for an invalid config.
    explicit FeatureTracker(const FeatureTrackerConfig& config);
    /// Tracks the previous frame's corners into `left` (CV_8UC1 or CV_8UC3, full resolution),
    /// adds new ones and reads their disparity in `disparity` (computed at 1/downsample of
    /// the image size). Frames must come in order; a frame of another size restarts the tracks.
    FeatureFrame Track(const cv::Mat& left, const DisparityImage& disparity, int downsample);

private:
    FeatureTrackerConfig config_;
    std::vector<cv::Mat> previous_pyramid_;
    std::vector<cv::Point2f> previous_points_;
    std::vector<int> previous_ids_;
    int next_id_{0};
};

/// The disparity at full-resolution pixel (u, v) of a disparity image computed at 1/downsample
/// of the image size, in full-resolution pixels (nearest pixel; <= 0 when invalid or outside).
float DisparityAt(const DisparityImage& disparity, int downsample, float u, float v);

}  // namespace dynobs
