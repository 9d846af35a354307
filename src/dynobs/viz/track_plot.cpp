#include "dynobs/viz/track_plot.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/imgproc.hpp>

#include "dynobs/viz/birds_eye.hpp"
#include "dynobs/viz/drawing.hpp"

namespace dynobs {
namespace {

/// The map's points drawn: obstacles, not the floor or the ceiling (world z up) [m].
constexpr float kMapMinHeightM = 0.2f, kMapMaxHeightM = 2.0f;

/// The view that fits the trajectories and the camera path, with a one-metre margin (world x to
/// the right, y up, as the bird's-eye view).
BirdsEyeView Fit(const TrackPlotInput& in, int size_px) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e30), hi = -lo;
    const auto grow = [&](const Eigen::Vector2d& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    };
    for (const MotPoint& p : in.ground_truth) grow({p.x, p.y});
    for (const MotPoint& p : in.tracks) grow({p.x, p.y});
    for (const Eigen::Vector2d& c : in.camera) grow(c);
    if (lo.x() > hi.x()) lo = hi = Eigen::Vector2d::Zero();
    BirdsEyeView view;
    view.size_px = size_px;
    view.center_m = (lo + hi) / 2.0;
    const double extent_m = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 2.0}) + 1.0;
    view.px_per_m = size_px / extent_m;
    return view;
}

cv::Point At(const BirdsEyeView& view, double x, double y) {
    return draw::ToCv(view.ToPixel({x, y}));
}

/// A distinct, saturated colour per track id.
cv::Scalar TrackColour(int id) {
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((id * 47) % 180, 220, 230)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

/// Points grouped by id in frame order, drawn as polylines broken where frames are missing.
void DrawPaths(cv::Mat& img, const BirdsEyeView& view, std::vector<MotPoint> points, bool ground_truth) {
    std::stable_sort(points.begin(), points.end(), [](const MotPoint& a, const MotPoint& b) {
        return a.id != b.id ? a.id < b.id : a.frame < b.frame;
    });
    for (size_t i = 0; i < points.size(); ++i) {
        const MotPoint& p = points[i];
        const cv::Scalar colour = ground_truth ? cv::Scalar(40, 40, 40) : TrackColour(p.id);
        const cv::Point at = At(view, p.x, p.y);
        if (i > 0 && points[i - 1].id == p.id && p.frame - points[i - 1].frame <= 3)
            cv::line(img, At(view, points[i - 1].x, points[i - 1].y), at, colour, ground_truth ? 1 : 2,
                     cv::LINE_AA);
        else if (!ground_truth)
            draw::Label(img, std::to_string(p.id), at, 0.35, colour, draw::kBlack);
        if (ground_truth) cv::circle(img, at, 1, colour, cv::FILLED);
    }
}

}  // namespace

cv::Mat PlotTracksTopDown(const TrackPlotInput& in, int size_px) {
    cv::Mat img(size_px, size_px, CV_8UC3, cv::Scalar::all(255));
    const BirdsEyeView view = Fit(in, size_px);
    // One-metre grid.
    const double half_m = size_px / (2.0 * view.px_per_m);
    for (double x = std::floor(view.center_m.x() - half_m); x <= view.center_m.x() + half_m; x += 1.0)
        cv::line(img, At(view, x, view.center_m.y() - half_m), At(view, x, view.center_m.y() + half_m),
                 cv::Scalar::all(230));
    for (double y = std::floor(view.center_m.y() - half_m); y <= view.center_m.y() + half_m; y += 1.0)
        cv::line(img, At(view, view.center_m.x() - half_m, y), At(view, view.center_m.x() + half_m, y),
                 cv::Scalar::all(230));
    const cv::Rect inside(0, 0, size_px, size_px);
    for (const Eigen::Vector3f& p : in.static_map) {
        if (p.z() < kMapMinHeightM || p.z() > kMapMaxHeightM) continue;
        const cv::Point at = At(view, p.x(), p.y());
        if (inside.contains(at)) img.at<cv::Vec3b>(at) = cv::Vec3b(170, 170, 170);
    }
    for (size_t i = 1; i < in.camera.size(); ++i)
        cv::line(img, At(view, in.camera[i - 1].x(), in.camera[i - 1].y()),
                 At(view, in.camera[i].x(), in.camera[i].y()), cv::Scalar(200, 120, 0), 2, cv::LINE_AA);
    DrawPaths(img, view, in.tracks, false);
    DrawPaths(img, view, in.ground_truth, true);
    draw::Text(img, in.title, {8, 20}, 0.55, draw::kBlack);
    draw::Text(img, "black: ground truth   colour: estimated tracks   blue: camera   1 m grid",
               {8, size_px - 10}, 0.4, draw::kBlack);
    return img;
}

}  // namespace dynobs
