#pragma once
/// Small OpenCV drawing helpers shared by the image overlay and the bird's-eye view (viz only).
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

namespace dynobs::draw {

inline const cv::Scalar kTextColour(235, 235, 235);
inline const cv::Scalar kBlack = cv::Scalar::all(0);
inline constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

/// An RGB triple (palette.hpp ClassColour) as an OpenCV BGR colour.
inline cv::Scalar Bgr(const std::array<std::uint8_t, 3>& c) { return cv::Scalar(c[2], c[1], c[0]); }

/// An 8-bit image as BGR (grey is expanded; BGR is shared, not copied).
inline cv::Mat ToBgr(const cv::Mat& image) {
    if (image.channels() != 1) return image;
    cv::Mat bgr;
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
}

inline cv::Point ToCv(const Eigen::Vector2d& uv) { return {cvFloor(uv.x()), cvFloor(uv.y())}; }

inline void Text(cv::Mat& img, const std::string& text, cv::Point at, double scale,
                 const cv::Scalar& c) {
    cv::putText(img, text, at, kFont, scale, c, 1, cv::LINE_AA);
}

/// Text on a filled box kept inside the image, with its bottom-left corner at `at` (or its
/// top-left corner when `below`).
inline void Label(cv::Mat& img, const std::string& text, cv::Point at, double scale,
                  const cv::Scalar& bg, const cv::Scalar& fg, bool below = false) {
    int baseline = 0;
    const cv::Size s = cv::getTextSize(text, kFont, scale, 1, &baseline);
    const int w = s.width + 4, h = s.height + baseline + 4;
    at.x = std::clamp(at.x, 0, std::max(0, img.cols - w));
    at.y = std::clamp(below ? at.y + h : at.y, h, std::max(h, img.rows));
    cv::rectangle(img, cv::Rect(at.x, at.y - h, w, h), bg, cv::FILLED);
    Text(img, text, {at.x + 2, at.y - baseline - 2}, scale, fg);
}

}  // namespace dynobs::draw
