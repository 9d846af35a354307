#include "dynobs/core/feature_tracker.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "dynobs/core/config_error.hpp"

namespace dynobs {

namespace {

/// A disparity neighbourhood spanning more than this is a depth edge: no depth there [px at
/// the disparity resolution].
constexpr float kMaxDisparitySpread = 1.0f;

/// The grey image shrunk by `factor` (area averaging).
cv::Mat GreyAt(const cv::Mat& image, int factor) {
    cv::Mat grey = image;
    if (image.channels() != 1)
        cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    if (factor == 1) return grey;
    cv::Mat small;
    cv::resize(grey, small, cv::Size(grey.cols / factor, grey.rows / factor), 0, 0, cv::INTER_AREA);
    return small;
}

/// The grid cell of a point.
int CellOf(const cv::Point2f& p, const cv::Size& size, const FeatureTrackerConfig& c) {
    const int col = std::clamp(static_cast<int>(p.x * c.grid_cols / size.width), 0, c.grid_cols - 1);
    const int row =
        std::clamp(static_cast<int>(p.y * c.grid_rows / size.height), 0, c.grid_rows - 1);
    return row * c.grid_cols + col;
}

}  // namespace

std::string Validate(const FeatureTrackerConfig& c) {
    if (c.downsample_factor < 1 || c.downsample_factor > 8)
        return "downsample_factor must be in [1, 8]";
    if (c.max_features < 8 || c.max_features > 10000) return "max_features must be in [8, 10000]";
    if (c.grid_cols < 1 || c.grid_cols > 64) return "grid_cols must be in [1, 64]";
    if (c.grid_rows < 1 || c.grid_rows > 64) return "grid_rows must be in [1, 64]";
    if (c.fast_threshold < 1 || c.fast_threshold > 255) return "fast_threshold must be in [1, 255]";
    if (c.min_fast_threshold < 1 || c.min_fast_threshold > c.fast_threshold)
        return "min_fast_threshold must be in [1, fast_threshold]";
    if (!(c.min_distance_px >= 1.0 && c.min_distance_px <= 200.0))
        return "min_distance_px must be in [1, 200]";
    if (c.window_px < 5 || c.window_px > 101 || c.window_px % 2 == 0)
        return "window_px must be odd and in [5, 101]";
    if (c.pyramid_levels < 0 || c.pyramid_levels > 8) return "pyramid_levels must be in [0, 8]";
    if (!(c.max_forward_backward_px > 0.0 && c.max_forward_backward_px <= 20.0))
        return "max_forward_backward_px must be in (0, 20]";
    return {};
}

float DisparityAt(const DisparityImage& disparity, int downsample, float u, float v) {
    const int x = static_cast<int>(std::floor(u / static_cast<float>(downsample)));
    const int y = static_cast<int>(std::floor(v / static_cast<float>(downsample)));
    if (x < 1 || y < 1 || x >= disparity.width - 1 || y >= disparity.height - 1) return 0.f;
    float lo = disparity.at(x, y), hi = lo;
    if (!(lo > 0.f)) return 0.f;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const float d = disparity.at(x + dx, y + dy);
            if (!(d > 0.f)) return 0.f;
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
    if (hi - lo > kMaxDisparitySpread) return 0.f;
    return disparity.at(x, y) * static_cast<float>(downsample);
}

FeatureTracker::FeatureTracker(const FeatureTrackerConfig& config) : config_(config) {
    ThrowIfInvalid("odometry", Validate(config));
}

FeatureFrame FeatureTracker::Track(const cv::Mat& left, const DisparityImage& disparity,
                                   int downsample) {
    const cv::Mat grey = GreyAt(left, config_.downsample_factor);
    const cv::Size window(config_.window_px, config_.window_px);
    std::vector<cv::Mat> pyramid;
    cv::buildOpticalFlowPyramid(grey, pyramid, window, config_.pyramid_levels);
    if (!previous_pyramid_.empty() && previous_pyramid_[0].size() != grey.size()) {
        previous_points_.clear();
        previous_ids_.clear();
    }
    std::vector<cv::Point2f> points;
    std::vector<int> ids;
    if (!previous_points_.empty()) {
        std::vector<cv::Point2f> forward, backward;
        std::vector<uchar> ok_forward, ok_backward;
        std::vector<float> error;
        const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.03);
        cv::calcOpticalFlowPyrLK(previous_pyramid_, pyramid, previous_points_, forward,
                                 ok_forward, error, window, config_.pyramid_levels, stop);
        backward = previous_points_;
        cv::calcOpticalFlowPyrLK(pyramid, previous_pyramid_, forward, backward, ok_backward,
                                 error, window, config_.pyramid_levels, stop,
                                 cv::OPTFLOW_USE_INITIAL_FLOW);
        const cv::Rect inside(0, 0, grey.cols, grey.rows);
        const double max_fb2 = config_.max_forward_backward_px * config_.max_forward_backward_px;
        for (size_t i = 0; i < forward.size(); ++i) {
            const cv::Point2f d = backward[i] - previous_points_[i];
            if (ok_forward[i] == 0 || ok_backward[i] == 0 || d.dot(d) > max_fb2 ||
                !inside.contains(forward[i]))
                continue;
            points.push_back(forward[i]);
            ids.push_back(previous_ids_[i]);
        }
    }
    FeatureFrame out;
    out.tracked = static_cast<int>(points.size());
    // New corners where the grid has fewer than its share, strongest first, away from tracks.
    const int cells = config_.grid_cols * config_.grid_rows;
    const int share = std::max(1, (config_.max_features + cells - 1) / cells);
    std::vector<int> per_cell(static_cast<size_t>(cells), 0);
    for (const cv::Point2f& p : points) ++per_cell[static_cast<size_t>(CellOf(p, grey.size(), config_))];
    if (static_cast<int>(points.size()) < config_.max_features) {
        cv::Mat mask(grey.size(), CV_8UC1, cv::Scalar(255));
        const int radius = static_cast<int>(std::lround(config_.min_distance_px));
        for (const cv::Point2f& p : points) cv::circle(mask, p, radius, cv::Scalar(0), -1);
        // Twice the corners wanted, for the grid and the distance rule to choose from.
        const size_t wanted = 2 * static_cast<size_t>(config_.max_features - static_cast<int>(points.size()));
        std::vector<cv::KeyPoint> corners;
        for (int threshold = config_.fast_threshold;; threshold = std::max(threshold / 2, config_.min_fast_threshold)) {
            corners.clear();
            cv::FAST(grey, corners, threshold, true);
            if (corners.size() >= wanted || threshold == config_.min_fast_threshold) break;
        }
        std::sort(corners.begin(), corners.end(),
                  [](const cv::KeyPoint& a, const cv::KeyPoint& b) { return a.response > b.response; });
        const int border = config_.window_px / 2 + 1;
        for (const cv::KeyPoint& k : corners) {
            if (static_cast<int>(points.size()) >= config_.max_features) break;
            const cv::Point pi(static_cast<int>(k.pt.x), static_cast<int>(k.pt.y));
            if (pi.x < border || pi.y < border || pi.x >= grey.cols - border ||
                pi.y >= grey.rows - border || mask.at<uchar>(pi) == 0)
                continue;
            int& n = per_cell[static_cast<size_t>(CellOf(k.pt, grey.size(), config_))];
            if (n >= share) continue;
            ++n;
            cv::circle(mask, pi, radius, cv::Scalar(0), -1);
            points.push_back(k.pt);
            ids.push_back(next_id_++);
        }
    }
    out.features.reserve(points.size());
    // Pixel centres: (x + 0.5) * factor - 0.5 in the full image.
    const auto scale = static_cast<float>(config_.downsample_factor);
    for (size_t i = 0; i < points.size(); ++i) {
        const float u = (points[i].x + 0.5f) * scale - 0.5f, v = (points[i].y + 0.5f) * scale - 0.5f;
        out.features.push_back({ids[i], u, v, DisparityAt(disparity, downsample, u, v)});
    }
    previous_pyramid_ = std::move(pyramid);
    previous_points_ = std::move(points);
    previous_ids_ = std::move(ids);
    return out;
}

}  // namespace dynobs
