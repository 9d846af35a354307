#pragma once
/// Checks of each input frame against the previous one (issue 12): what a camera driver, a
/// stereo pairing or a localisation can get wrong and the pipeline can see. The pipeline skips a
/// frame it cannot use and keeps the comparisons of Section III-D from spanning a discontinuity.
#include <deque>
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace dynobs {

struct InputHealthConfig {
    /// A frame interval above gap_factor times the nominal one (the median of the recent
    /// intervals) is a time gap: frames were lost. 2.5: one lost frame is not a gap, two are.
    double gap_factor{2.5};
    /// Fastest a ground robot moves: a larger translation between consecutive poses (beyond
    /// pose_tolerance_m) is a jump of the localisation [m/s].
    double max_speed_mps{3.0};
    /// Fastest a ground robot turns: a larger rotation between consecutive poses (beyond
    /// pose_tolerance_deg) is a jump [deg/s].
    double max_turn_rate_dps{180.0};
    /// Pose noise allowed between two consecutive poses on top of max_speed_mps [m].
    double pose_tolerance_m{0.1};
    /// Pose noise allowed between two consecutive poses on top of max_turn_rate_dps [deg].
    double pose_tolerance_deg{5.0};
    /// An image whose grey-level standard deviation is below this is blank (black, saturated or
    /// uniform): nothing in it can be matched [grey levels].
    double min_image_stddev{3.0};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const InputHealthConfig& config);

/// What the checks found in one frame.
struct InputCheck {
    bool time_not_increasing{false};  ///< its time is not after the previous frame's
    bool frozen{false};               ///< the left image equals the previous one (a repeat)
    bool desync{false};  ///< the right image equals the previous one, the left does not
    bool blank{false};   ///< the left or the right image is blank
    bool time_gap{false};
    bool pose_jump{false};
    /// The frame cannot be used: no new, consistent stereo pair at a new time.
    bool skip() const { return time_not_increasing || frozen || desync || blank; }
    /// Nothing before this frame may be compared with it (Section III-D).
    bool discontinuity() const { return time_gap || pose_jump; }
};

/// Frames with each finding, over a run.
struct InputFaultCounts {
    int skipped_frames{0};
    int time_not_increasing{0};
    int frozen_images{0};
    int desyncs{0};
    int blank_images{0};
    int time_gaps{0};
    int pose_jumps{0};
    void Add(const InputCheck& check);
};

/// True when every channel's standard deviation is below min_stddev [grey levels].
bool IsBlank(const cv::Mat& image, double min_stddev);

/// True when `a` and `b` have the same size and type and every pixel is equal: a sensor with
/// noise never takes the same picture twice, so this is a repeated buffer.
bool IsSameImage(const cv::Mat& a, const cv::Mat& b);

/// True when the motion from `previous` to `current` in dt_s is beyond what the robot can do.
bool IsPoseJump(const Eigen::Isometry3d& previous, const Eigen::Isometry3d& current, double dt_s,
                const InputHealthConfig& config);

/// The checks, with what they remember of the previous frame.
class InputHealth {
public:
    /// The config must be valid.
    explicit InputHealth(const InputHealthConfig& config) : config_(config) {}
    /// Checks a frame against the previous one and remembers it, unless its time is not after
    /// the previous frame's (then the next frame is compared with the previous one again).
    /// Without a pose (the pipeline estimates it) there is no pose-jump check.
    InputCheck Check(double time_s, const std::optional<Eigen::Isometry3d>& T_world_camera,
                     const cv::Mat& left, const cv::Mat& right);

private:
    InputHealthConfig config_;
    bool has_previous_{false};
    double previous_time_s_{0.0};
    std::optional<Eigen::Isometry3d> previous_pose_;
    cv::Mat previous_left_, previous_right_;
    std::deque<double> intervals_s_;  ///< the last intervals that were not gaps [s]
};

}  // namespace dynobs
