#include "dynobs/eval/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace dynobs {
namespace {

using FrameId = std::pair<int, int>;

/// SelectGroundTruth, with `moving` (one flag per row) or without (nullptr: every agent).
GtSelection Select(const std::vector<GtAgentRow>& rows,
                   const std::map<int, Eigen::Isometry3d>& T_world_camera,
                   const GtSelectionConfig& config, const std::vector<bool>* moving) {
    GtSelection s;
    s.num_rows = static_cast<int>(rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
        const GtAgentRow& r = rows[i];
        const auto pose = T_world_camera.find(r.frame);
        if (pose == T_world_camera.end()) {
            ++s.no_pose;
            continue;
        }
        const MotPoint point{r.frame, r.id, r.position.x(), r.position.y()};
        const double depth = (pose->second.inverse() * r.position).z();
        int* const reason = !r.in_fov                                         ? &s.out_of_fov
                            : !(depth > 0.0 && depth <= config.max_depth_m)   ? &s.too_far
                            : r.visible_fraction < config.min_visible_fraction ? &s.occluded
                            : moving && !(*moving)[i]                          ? &s.standing
                                                                               : nullptr;
        if (reason) {
            ++*reason;
            s.excluded.push_back(point);
        } else {
            s.points.push_back(point);
        }
    }
    return s;
}

}  // namespace

std::string Validate(const GtSelectionConfig& config) {
    if (!(std::isfinite(config.max_depth_m) && config.max_depth_m > 0.0))
        return "max_depth_m must be a positive, finite depth [m]";
    if (!(config.min_visible_fraction >= 0.0 && config.min_visible_fraction <= 1.0))
        return "min_visible_fraction must be in [0, 1]";
    if (!(std::isfinite(config.min_speed_mps) && config.min_speed_mps >= 0.0))
        return "min_speed_mps must be a non-negative, finite speed [m/s]";
    return {};
}

GtSelection SelectGroundTruth(const std::vector<GtAgentRow>& rows,
                              const std::map<int, Eigen::Isometry3d>& T_world_camera,
                              const GtSelectionConfig& config) {
    return Select(rows, T_world_camera, config, nullptr);
}

std::vector<bool> MovingRows(const std::vector<GtAgentRow>& rows, double min_speed_mps,
                             double hold_s) {
    std::vector<size_t> order(rows.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return std::pair(rows[a].id, rows[a].time_s) < std::pair(rows[b].id, rows[b].time_s);
    });
    std::vector<bool> moving(rows.size(), false);
    std::map<int, double> last_moving_s;  // id -> time it last was faster than min_speed_mps
    for (const size_t i : order) {
        const GtAgentRow& r = rows[i];
        if (r.velocity.norm() > min_speed_mps) {
            last_moving_s[r.id] = r.time_s;
            moving[i] = true;
        } else if (const auto last = last_moving_s.find(r.id); last != last_moving_s.end()) {
            moving[i] = r.time_s - last->second <= hold_s + 1e-9;  // at tau is within
        }
    }
    return moving;
}

GtSelection SelectMovingGroundTruth(const std::vector<GtAgentRow>& rows,
                                    const std::map<int, Eigen::Isometry3d>& T_world_camera,
                                    const GtSelectionConfig& config, double hold_s) {
    const std::vector<bool> moving = MovingRows(rows, config.min_speed_mps, hold_s);
    return Select(rows, T_world_camera, config, &moving);
}

std::vector<MotPoint> MovingTracks(const std::vector<TrackRow>& tracks) {
    std::vector<MotPoint> points;
    for (const TrackRow& t : tracks)
        if (t.object_class == "dynamic" || t.object_class == "person")
            points.push_back({t.frame, t.track_id, t.position.x(), t.position.y()});
    return points;
}

ScoredHypotheses DropDontCare(const std::vector<MotPoint>& hyp, const GtSelection& selection,
                              double max_distance_m) {
    std::map<int, std::vector<const MotPoint*>> counted, excluded;
    for (const MotPoint& p : selection.points) counted[p.frame].push_back(&p);
    for (const MotPoint& p : selection.excluded) excluded[p.frame].push_back(&p);
    const auto near_any = [&](const std::map<int, std::vector<const MotPoint*>>& by_frame,
                              const MotPoint& h) {
        const auto it = by_frame.find(h.frame);
        if (it == by_frame.end()) return false;
        for (const MotPoint* g : it->second)
            if (std::hypot(g->x - h.x, g->y - h.y) <= max_distance_m) return true;
        return false;
    };
    max_distance_m *= 1.0 + 1e-9;  // the slack of EvaluateGroundPlane: at the threshold is within
    ScoredHypotheses out;
    for (const MotPoint& h : hyp) {
        if (!near_any(counted, h) && near_any(excluded, h)) {
            ++out.num_ignored;
        } else {
            out.scored.push_back(h);
        }
    }
    return out;
}

VelocityError VelocityRmse(const std::vector<MotMatch>& matches, const std::vector<GtAgentRow>& gt,
                           const std::vector<TrackRow>& tracks) {
    std::map<FrameId, Eigen::Vector2d> gt_v, track_v;
    for (const GtAgentRow& r : gt) gt_v[{r.frame, r.id}] = r.velocity;
    for (const TrackRow& t : tracks) track_v[{t.frame, t.track_id}] = t.velocity;
    VelocityError e;
    double sum_squared = 0.0;
    for (const MotMatch& m : matches) {
        const auto g = gt_v.find({m.frame, m.gt_id});
        const auto t = track_v.find({m.frame, m.hyp_id});
        if (g == gt_v.end() || t == track_v.end()) continue;
        sum_squared += (g->second - t->second).squaredNorm();
        ++e.num_matches;
    }
    if (e.num_matches > 0) e.rmse_mps = std::sqrt(sum_squared / e.num_matches);
    return e;
}

SelectionScore ScoreSelection(GtSelection selection, const std::vector<GtAgentRow>& gt,
                              const std::vector<TrackRow>& tracks, const ClearMotConfig& mot) {
    SelectionScore score;
    score.selection = std::move(selection);
    const ScoredHypotheses hyp =
        DropDontCare(MovingTracks(tracks), score.selection, mot.max_distance_m);
    score.ignored_hypotheses = hyp.num_ignored;
    score.mot = EvaluateGroundPlane(score.selection.points, hyp.scored, mot);
    score.velocity = VelocityRmse(score.mot.matches, gt, tracks);
    return score;
}

}  // namespace dynobs
