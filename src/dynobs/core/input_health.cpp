#include "dynobs/core/input_health.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dynobs {

namespace {

/// Intervals kept for the nominal frame interval, and the fewest that give one: a median over
/// a second or so at typical rates, robust to the lost frames it is meant to reveal.
constexpr size_t kIntervalWindow = 15;
constexpr size_t kMinIntervals = 3;

constexpr double kPi = 3.14159265358979323846;

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }
bool NonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

double Median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

}  // namespace

std::string Validate(const InputHealthConfig& c) {
    if (!(std::isfinite(c.gap_factor) && c.gap_factor > 1.0))
        return "gap_factor must be a finite factor > 1";
    if (!Positive(c.max_speed_mps)) return "max_speed_mps must be a finite speed > 0 [m/s]";
    if (!Positive(c.max_turn_rate_dps))
        return "max_turn_rate_dps must be a finite rate > 0 [deg/s]";
    if (!NonNegative(c.pose_tolerance_m)) return "pose_tolerance_m must be finite and >= 0 [m]";
    if (!NonNegative(c.pose_tolerance_deg))
        return "pose_tolerance_deg must be finite and >= 0 [deg]";
    if (!(NonNegative(c.min_image_stddev) && c.min_image_stddev <= 128.0))
        return "min_image_stddev must be in [0, 128] [grey levels]";
    return {};
}

void InputFaultCounts::Add(const InputCheck& c) {
    skipped_frames += c.skip();
    time_not_increasing += c.time_not_increasing;
    frozen_images += c.frozen;
    desyncs += c.desync;
    blank_images += c.blank;
    time_gaps += c.time_gap;
    pose_jumps += c.pose_jump;
}

bool IsBlank(const cv::Mat& image, double min_stddev) {
    cv::Scalar mean, stddev;
    cv::meanStdDev(image, mean, stddev);
    for (int ch = 0; ch < image.channels(); ++ch)
        if (stddev[ch] >= min_stddev) return false;
    return true;
}

bool IsSameImage(const cv::Mat& a, const cv::Mat& b) {
    if (a.size() != b.size() || a.type() != b.type() || a.empty()) return false;
    return cv::norm(a, b, cv::NORM_INF) == 0.0;
}

bool IsPoseJump(const Eigen::Isometry3d& previous, const Eigen::Isometry3d& current, double dt_s,
                const InputHealthConfig& c) {
    const Eigen::Isometry3d motion = previous.inverse() * current;
    const double angle_deg = Eigen::AngleAxisd(motion.rotation()).angle() * 180.0 / kPi;
    return motion.translation().norm() > c.max_speed_mps * dt_s + c.pose_tolerance_m ||
           angle_deg > c.max_turn_rate_dps * dt_s + c.pose_tolerance_deg;
}

InputCheck InputHealth::Check(double time_s,
                              const std::optional<Eigen::Isometry3d>& T_world_camera,
                              const cv::Mat& left, const cv::Mat& right) {
    InputCheck c;
    c.blank = IsBlank(left, config_.min_image_stddev) || IsBlank(right, config_.min_image_stddev);
    if (has_previous_) {
        const double dt_s = time_s - previous_time_s_;
        // Not after the last frame: a repeated or reordered message. Judged against the last
        // frame in time order, which stays the reference.
        if (!(dt_s > 0.0)) {
            c.time_not_increasing = true;
            return c;
        }
        // Two blank images are equal without anything being repeated: blank says it all.
        c.frozen = !c.blank && IsSameImage(left, previous_left_);
        c.desync = !c.blank && !c.frozen && IsSameImage(right, previous_right_);
        if (intervals_s_.size() >= kMinIntervals)
            c.time_gap = dt_s > config_.gap_factor * Median({intervals_s_.begin(), intervals_s_.end()});
        c.pose_jump = T_world_camera && previous_pose_ &&
                      IsPoseJump(*previous_pose_, *T_world_camera, dt_s, config_);
        if (!c.time_gap) {
            intervals_s_.push_back(dt_s);
            if (intervals_s_.size() > kIntervalWindow) intervals_s_.pop_front();
        }
    }
    has_previous_ = true;
    previous_time_s_ = time_s;
    previous_pose_ = T_world_camera;
    // Copies: a driver may reuse its buffers for the next frame.
    left.copyTo(previous_left_);
    right.copyTo(previous_right_);
    return c;
}

}  // namespace dynobs
