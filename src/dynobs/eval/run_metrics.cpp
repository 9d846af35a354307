#include "dynobs/eval/run_metrics.hpp"

#include <cmath>
#include <utility>

namespace dynobs {
namespace {

using FrameId = std::pair<int, int>;

/// The distance cost of a pair within the threshold (with the evaluator's slack), else nullopt.
std::optional<double> PairCost(const MotPoint& a, const MotPoint& b, double threshold_m) {
    const double d = std::hypot(a.x - b.x, a.y - b.y);
    if (d > threshold_m * (1.0 + 1e-9)) return std::nullopt;
    return d;
}

/// The step-2 assignment of one frame's points.
void MatchFrame(const std::vector<const MotPoint*>& gt, const std::vector<const MotPoint*>& hyp,
                double threshold_m, std::vector<MotMatch>& out) {
    if (gt.empty() || hyp.empty()) return;
    std::vector<std::vector<std::optional<double>>> pair(gt.size());
    double within_sum = 0.0;
    for (size_t i = 0; i < gt.size(); ++i)
        for (const MotPoint* h : hyp) {
            pair[i].push_back(PairCost(*gt[i], *h, threshold_m));
            within_sum += pair[i].back().value_or(0.0);
        }
    // Pairs beyond the threshold cost more than all others together: max matches first.
    std::vector<std::vector<double>> cost(gt.size());
    for (size_t i = 0; i < gt.size(); ++i)
        for (const auto& c : pair[i]) cost[i].push_back(c.value_or(1.0 + within_sum));
    const std::vector<int> col_of_row = SolveAssignment(cost);
    for (size_t i = 0; i < gt.size(); ++i) {
        const int j = col_of_row[i];
        if (j >= 0 && pair[i][static_cast<size_t>(j)])
            out.push_back({gt[i]->frame, gt[i]->id, hyp[static_cast<size_t>(j)]->id});
    }
}

}  // namespace

std::string Validate(const GtSelectionConfig& config) {
    if (!(std::isfinite(config.max_depth_m) && config.max_depth_m > 0.0))
        return "max_depth_m must be a positive, finite depth [m]";
    if (!(config.min_visible_fraction >= 0.0 && config.min_visible_fraction <= 1.0))
        return "min_visible_fraction must be in [0, 1]";
    return {};
}

GtSelection SelectGroundTruth(const std::vector<GtAgentRow>& rows,
                              const std::map<int, Eigen::Isometry3d>& T_world_camera,
                              const GtSelectionConfig& config) {
    GtSelection s;
    s.num_rows = static_cast<int>(rows.size());
    for (const GtAgentRow& r : rows) {
        const auto pose = T_world_camera.find(r.frame);
        if (pose == T_world_camera.end()) {
            ++s.no_pose;
            continue;
        }
        if (!r.in_fov) {
            ++s.out_of_fov;
            continue;
        }
        const double depth = (pose->second.inverse() * r.position).z();
        if (!(depth > 0.0 && depth <= config.max_depth_m)) {
            ++s.too_far;
            continue;
        }
        if (r.visible_fraction < config.min_visible_fraction) {
            ++s.occluded;
            continue;
        }
        s.points.push_back({r.frame, r.id, r.position.x(), r.position.y()});
    }
    return s;
}

std::vector<MotPoint> MovingTracks(const std::vector<TrackRow>& tracks) {
    std::vector<MotPoint> points;
    for (const TrackRow& t : tracks)
        if (t.object_class == "dynamic" || t.object_class == "person")
            points.push_back({t.frame, t.track_id, t.position.x(), t.position.y()});
    return points;
}

std::vector<MotMatch> MatchPerFrame(const std::vector<MotPoint>& gt,
                                    const std::vector<MotPoint>& hyp,
                                    const ClearMotConfig& config) {
    std::map<int, std::pair<std::vector<const MotPoint*>, std::vector<const MotPoint*>>> frames;
    for (const MotPoint& p : gt) frames[p.frame].first.push_back(&p);
    for (const MotPoint& p : hyp) frames[p.frame].second.push_back(&p);
    std::vector<MotMatch> matches;
    for (const auto& [frame, points] : frames)
        MatchFrame(points.first, points.second, config.max_distance_m, matches);
    return matches;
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

}  // namespace dynobs
