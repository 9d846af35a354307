#include "dynobs/viz/birds_eye.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "dynobs/viz/drawing.hpp"
#include "dynobs/viz/palette.hpp"
#include "dynobs/viz/visualization.hpp"

namespace dynobs {
namespace {

using namespace draw;

const cv::Scalar kArrowColour(255, 255, 255);
const cv::Scalar kCameraColour(160, 200, 90);  // teal, used by nothing else
/// Bird's-eye shading [grey level]: outside the grid, free cell, lethal cell.
constexpr int kOutsideGrey = 18, kFreeGrey = 42, kLethalGrey = 140;
const cv::Scalar kLethalShade = cv::Scalar::all(kLethalGrey);

/// Grey shading of the costs under every pixel centre (brighter = costlier).
void ShadeGrid(cv::Mat& img, const GridLayer& grid, const BirdsEyeView& view) {
    std::vector<int> ix(static_cast<size_t>(img.cols), -1);  // grid column of each image column
    for (int u = 0; u < img.cols; ++u)
        if (const auto c = WorldToCell(grid, view.ToWorld({u + 0.5, 0.0}).x(), grid.origin_y_m))
            ix[static_cast<size_t>(u)] = c->x();
    for (int v = 0; v < img.rows; ++v) {
        const auto c = WorldToCell(grid, grid.origin_x_m, view.ToWorld({0.0, v + 0.5}).y());
        auto* row = img.ptr<cv::Vec3b>(v);
        for (int u = 0; u < img.cols; ++u) {
            const int x = ix[static_cast<size_t>(u)];
            const int cost = c && x >= 0 ? grid.cost[size_t(c->y()) * size_t(grid.width) + x] : -1;
            const int grey = cost >= 0 ? kFreeGrey + cost * (kLethalGrey - kFreeGrey) / kLethalCost
                                       : kOutsideGrey;
            row[u] = cv::Vec3b::all(static_cast<uchar>(grey));
        }
    }
}

/// The camera and its horizontal field of view as a translucent wedge of fov_range_m.
void DrawCamera(cv::Mat& img, const BirdsEyeView& view, const PinholeCamera& camera,
                const Eigen::Isometry3d& T_world_camera, double fov_range_m) {
    const Eigen::Vector2d c = T_world_camera.translation().head<2>();
    auto ray = [&](double u) {  // world x-y direction of image column u
        const Eigen::Vector3d d(camera.fx > 0 ? (u - camera.cx) / camera.fx : 0.0, 0.0, 1.0);
        return Eigen::Vector2d((T_world_camera.linear() * d).head<2>());
    };
    const Eigen::Vector2d forward = ray(camera.cx);
    const cv::Point pc = ToCv(view.ToPixel(c));
    if (camera.fx > 0 && camera.width > 0 && forward.norm() > 1e-6) {
        std::vector<cv::Point> wedge{pc};
        for (int k = 0; k <= 16; ++k) {
            const Eigen::Vector2d r = ray(-0.5 + camera.width * k / 16.0);
            if (r.norm() > 1e-6)
                wedge.push_back(ToCv(view.ToPixel(c + r.normalized() * fov_range_m)));
        }
        const std::vector<std::vector<cv::Point>> polygon{wedge};
        cv::Mat fill = img.clone();
        cv::fillPoly(fill, polygon, kCameraColour, cv::LINE_AA);
        cv::addWeighted(fill, 0.15, img, 0.85, 0.0, img);
        cv::polylines(img, polygon, true, kCameraColour, 1, cv::LINE_AA);
        const Eigen::Vector2d tip = c + forward.normalized() * (12.0 / view.px_per_m);
        cv::line(img, pc, ToCv(view.ToPixel(tip)), kCameraColour, 2, cv::LINE_AA);
    }
    cv::circle(img, pc, 5, kCameraColour, cv::FILLED, cv::LINE_AA);
}

/// Trails: older segments fade into the background.
void DrawTrails(cv::Mat& img, const BirdsEyeView& view, const BirdsEyeTrails& trails) {
    for (const auto& [id, samples] : trails.trails()) {
        const cv::Scalar colour = ClassColourBgr(samples.back().object_class);
        const double t0 = samples.front().time_s, span = std::max(1e-9, samples.back().time_s - t0);
        for (size_t k = 1; k < samples.size(); ++k) {
            const double w = 0.3 + 0.7 * (samples[k].time_s - t0) / span;
            cv::line(img, ToCv(view.ToPixel(samples[k - 1].position)),
                     ToCv(view.ToPixel(samples[k].position)), colour * w, 2, cv::LINE_AA);
        }
    }
}

/// Filtered points as 2x2 px squares: points of no object first, objects on top.
void DrawPoints(cv::Mat& img, const BirdsEyeView& view, const FrameResult& r) {
    const bool labelled = r.point_labels.size() == r.filtered.size();
    for (int pass = 0; pass < 2; ++pass)
        for (size_t i = 0; i < r.filtered.size(); ++i) {
            const int label = labelled ? r.point_labels[i] : -1;
            const bool object = label >= 0 && static_cast<size_t>(label) < r.objects.size();
            if (object != (pass == 1)) continue;
            const cv::Point p = ToCv(view.ToPixel(r.filtered[i].head<2>().cast<double>()));
            const cv::Scalar colour =
                object ? ClassColourBgr(r.objects[static_cast<size_t>(label)].object_class)
                       : Bgr(kNoObjectColour);
            cv::rectangle(img, p, p + cv::Point(1, 1), colour, cv::FILLED);
        }
}

/// A moving or lost track: footprint circle, velocity arrow and id.
void DrawTrack(cv::Mat& img, const BirdsEyeView& view, const Eigen::Vector2d& position,
               const Eigen::Vector2d& velocity, double radius_m, const cv::Scalar& colour,
               const std::string& text, double arrow_time_s) {
    const cv::Point p = ToCv(view.ToPixel(position));
    const int r = std::max(3, int(radius_m * view.px_per_m));
    cv::circle(img, p, r, colour, 1, cv::LINE_AA);
    const cv::Point q = ToCv(view.ToPixel(position + velocity * arrow_time_s));
    const double len = cv::norm(q - p);
    if (len >= 3.0)
        cv::arrowedLine(img, p, q, kArrowColour, 2, cv::LINE_AA, 0, std::min(0.4, 10.0 / len));
    Text(img, text, p + cv::Point(r + 2, -r - 2), 0.45 * view.size_px / 600.0, kTextColour);
}

/// Scale bar of a round length at the bottom left, legend at the top left, time at the top right.
void DrawDecorations(cv::Mat& img, const BirdsEyeView& view, double time_s) {
    const double s = view.size_px / 600.0, font = 0.42 * s;
    double bar_m = 0.1;
    for (const double m : {0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0})
        if (m * view.px_per_m <= view.size_px / 4.0) bar_m = m;
    const int x0 = int(14 * s), y0 = img.rows - int(14 * s), x1 = x0 + int(bar_m * view.px_per_m);
    cv::line(img, {x0, y0}, {x1, y0}, kTextColour, 2);
    for (const int x : {x0, x1})
        cv::line(img, {x, y0 - int(5 * s)}, {x, y0 + int(3 * s)}, kTextColour, 2);
    Text(img, cv::format(bar_m < 1.0 ? "%.1f m" : "%.0f m", bar_m), {x0, y0 - int(9 * s)}, font,
         kTextColour);
    Label(img, cv::format("t = %.2f s", time_s), {img.cols - int(110 * s), int(24 * s)}, font,
          kBlack, kTextColour);

    std::vector<std::pair<std::string, cv::Scalar>> rows;
    for (const auto c : {ObjectClass::kStatic, ObjectClass::kDynamic, ObjectClass::kUncertain,
                         ObjectClass::kPerson})
        rows.emplace_back(ToString(c), ClassColourBgr(c));
    rows.insert(rows.end(), {{"no object", Bgr(kNoObjectColour)},
                             {"velocity", kArrowColour},
                             {"camera, FOV", kCameraColour},
                             {"lethal cost", kLethalShade}});
    const int row_h = int(18 * s), box_w = int(118 * s),
              box_h = row_h * int(rows.size()) + int(8 * s);
    cv::Mat roi = img(cv::Rect(int(6 * s), int(6 * s), box_w, box_h));
    roi *= 0.35;  // a translucent dark box
    for (size_t k = 0; k < rows.size(); ++k) {
        const int y = int(6 * s) + row_h * int(k + 1);
        cv::rectangle(img, cv::Rect(int(14 * s), y - int(10 * s), int(12 * s), int(10 * s)),
                      rows[k].second, cv::FILLED);
        Text(img, rows[k].first, {int(32 * s), y}, font, kTextColour);
    }
}

}  // namespace

BirdsEyeTrails::BirdsEyeTrails(double duration_s)
    : duration_s_(duration_s), last_time_s_(-std::numeric_limits<double>::infinity()) {
    assert(duration_s > 0.0);
}

void BirdsEyeTrails::Add(const FrameResult& result) {
    const double t = result.time_s;
    if (t < last_time_s_) trails_.clear();
    last_time_s_ = t;
    for (const TrackedObject& o : result.objects)
        if (IsMoving(o.object_class))
            trails_[o.track_id].push_back({t, o.filtered_position, o.object_class});
    for (const MovingObject& o : result.lost) {
        auto& trail = trails_[o.track_id];
        const ObjectClass c = trail.empty() ? ObjectClass::kDynamic : trail.back().object_class;
        trail.push_back({t, o.position, c});
    }
    for (auto it = trails_.begin(); it != trails_.end();) {
        auto& samples = it->second;
        while (!samples.empty() && samples.front().time_s < t - duration_s_) samples.pop_front();
        it = samples.empty() ? trails_.erase(it) : std::next(it);
    }
}

std::string Validate(const BirdsEyeConfig& c) {
    if (c.size_px < 64 || c.size_px > 8192) return "size_px must be in [64, 8192]";
    if (!(std::isfinite(c.extent_m) && c.extent_m > 0.0))
        return "extent_m must be a positive number of metres";
    if (!(std::isfinite(c.fov_range_m) && c.fov_range_m >= 0.0))
        return "fov_range_m must be a non-negative number of metres";
    if (!(std::isfinite(c.arrow_time_s) && c.arrow_time_s >= 0.0))
        return "arrow_time_s must be a non-negative number of seconds";
    return {};
}

BirdsEyeView MakeBirdsEyeView(const BirdsEyeConfig& config, const GridLayer& grid,
                              const Eigen::Isometry3d& T_world_camera) {
    BirdsEyeView view;
    view.size_px = config.size_px;
    view.px_per_m = config.size_px / config.extent_m;
    view.center_m = config.follow_camera
                        ? Eigen::Vector2d(T_world_camera.translation().head<2>())
                        : Eigen::Vector2d(grid.origin_x_m + 0.5 * grid.width * grid.resolution_m,
                                          grid.origin_y_m + 0.5 * grid.height * grid.resolution_m);
    return view;
}

cv::Mat DrawBirdsEye(const FrameResult& result, const GridLayer& aggregate,
                     const Eigen::Isometry3d& T_world_camera, const BirdsEyeTrails& trails,
                     const PinholeCamera& camera, const BirdsEyeConfig& config) {
    assert(Validate(config).empty());
    const BirdsEyeView view = MakeBirdsEyeView(config, aggregate, T_world_camera);
    cv::Mat img(config.size_px, config.size_px, CV_8UC3);
    ShadeGrid(img, aggregate, view);
    DrawCamera(img, view, camera, T_world_camera, config.fov_range_m);
    DrawTrails(img, view, trails);
    DrawPoints(img, view, result);
    for (const TrackedObject& o : result.objects) {
        if (!IsMoving(o.object_class)) continue;
        const Eigen::Vector3f extent = o.cluster.max - o.cluster.min;
        const double radius = std::max(0.15, 0.5 * std::max(extent.x(), extent.y()));
        DrawTrack(img, view, o.filtered_position, o.velocity, radius,
                  ClassColourBgr(o.object_class), std::to_string(o.track_id), config.arrow_time_s);
    }
    for (const MovingObject& o : result.lost)
        DrawTrack(img, view, o.position, o.velocity, 0.3,
                  ClassColourBgr(ObjectClass::kDynamic) * 0.6, std::to_string(o.track_id) + " lost",
                  config.arrow_time_s);
    DrawDecorations(img, view, result.time_s);
    return img;
}

}  // namespace dynobs
