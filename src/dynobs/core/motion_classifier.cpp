#include "dynobs/core/motion_classifier.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>
#include <random>

#include "dynobs/core/point_grid.hpp"

namespace dynobs {
namespace {

/// Fixed seed of the depth-map sample: the same inputs always give the same votes.
constexpr std::uint32_t kSampleSeed = 20200519u;
/// Search radius for the track of an occluding point in the previous filtered cloud h^s [m].
constexpr float kOccluderTrackRadiusM = 0.2f;
constexpr int kNoTrack = -1;
constexpr int kTrackUnknown = -2;  ///< memo: occluder track not looked up yet
/// Orders class decisions (time [s], class) by time.
constexpr auto kByTime = [](const auto& a, const auto& b) { return a.first < b.first; };

bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

/// min(k, n) distinct indices of [0, n): one drawn uniformly from each of that many equal strata,
/// so the sample is random yet spread over the whole cloud (h^d is in image order) and needs no
/// n-sized buffer. A raw mt19937 gives the same numbers in every standard library.
std::vector<int> SampleIndices(size_t n, int k) {
    const size_t num = std::min(n, static_cast<size_t>(k));
    std::vector<int> indices(num);
    std::mt19937 rng(kSampleSeed);
    for (size_t i = 0; i < num; ++i)  // stratum i is [i n / num, (i + 1) n / num)
        indices[i] = static_cast<int>(i * n / num + rng() % ((i + 1) * n / num - i * n / num));
    return indices;
}

/// One projected point of h^d_{t-delta}: a pixel of the approximated depth map g_{t-delta}.
struct DepthSample {
    Eigen::Vector2f uv;
    float depth_m;                ///< z in the previous camera frame
    Eigen::Vector3f point_world;  ///< the associated 3-D point n_{t-delta} of previous.dense
};

/// The occlusion test of Section III-D "Excluding points from voting". g_{t-delta} is kept as
/// samples bucketed in square pixel cells of the search radius, so that a 2-D nearest-neighbour
/// query looks at the 3 x 3 cells around it.
class OcclusionTest {
public:
    OcclusionTest(const ClassifierFrame& previous, const Eigen::Isometry3f& T_camera_world,
                  const ClassifierConfig& config)
        : previous_(previous),
          filtered_grid_(previous.filtered, kOccluderTrackRadiusM),
          radius_px_(static_cast<float>(config.occlusion_radius_px)),
          margin_m_(static_cast<float>(config.occlusion_depth_margin_m)),
          cols_(std::max(1, static_cast<int>(std::ceil(previous.camera.width / radius_px_)))),
          rows_(std::max(1, static_cast<int>(std::ceil(previous.camera.height / radius_px_)))) {
        const auto picked = SampleIndices(previous.dense.size(), config.occlusion_samples);
        std::vector<DepthSample> projected;
        projected.reserve(picked.size());
        for (const int i : picked) {
            const Eigen::Vector3f& p_world = previous.dense[static_cast<size_t>(i)];
            const Eigen::Vector3f p = T_camera_world * p_world;
            const auto uv = previous.camera.Project(p);
            if (uv && previous.camera.Contains(*uv)) projected.push_back({*uv, p.z(), p_world});
        }
        // Counting sort by cell: cell_start_[c] .. cell_start_[c + 1] are the samples of cell c.
        cell_start_.assign(static_cast<size_t>(cols_ * rows_ + 1), 0);
        for (const DepthSample& s : projected) ++cell_start_[static_cast<size_t>(CellOf(s.uv) + 1)];
        std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
        std::vector<int> next(cell_start_.begin(), cell_start_.end() - 1);
        samples_.resize(projected.size());
        for (const DepthSample& s : projected)
            samples_[static_cast<size_t>(next[static_cast<size_t>(CellOf(s.uv))]++)] = s;
        track_memo_.assign(samples_.size(), kTrackUnknown);
    }

    /// True when the query at pixel uv and depth depth_m (previous camera) was hidden behind a
    /// nearer point whose track is not track_id. Self-occlusion (same track) is not excluded.
    bool Occluded(const Eigen::Vector2f& uv, float depth_m, int track_id) {
        const int n = Nearest(uv);
        if (n < 0 || !(samples_[static_cast<size_t>(n)].depth_m < depth_m - margin_m_))
            return false;
        const int occluder = OccluderTrack(n);
        return occluder == kNoTrack || occluder != track_id;
    }

private:
    /// Index of the sample nearest to uv within the radius, or -1 when there is none.
    int Nearest(const Eigen::Vector2f& uv) const {
        const int cx = Bucket(uv.x(), cols_), cy = Bucket(uv.y(), rows_);
        float best_d2 = radius_px_ * radius_px_;
        int best = -1;
        // The cells x - 1 .. x + 1 of a row are one run of samples_, in the same order as cell
        // by cell (the order matters: the last of equally near samples wins).
        const int x0 = std::max(0, cx - 1), x1 = std::min(cols_ - 1, cx + 1);
        for (int y = std::max(0, cy - 1); y <= std::min(rows_ - 1, cy + 1); ++y) {
            const int end = cell_start_[static_cast<size_t>(y * cols_ + x1 + 1)];
            for (int k = cell_start_[static_cast<size_t>(y * cols_ + x0)]; k < end; ++k) {
                const float d2 = (samples_[static_cast<size_t>(k)].uv - uv).squaredNorm();
                if (d2 <= best_d2) {
                    best_d2 = d2;
                    best = k;
                }
            }
        }
        return best;
    }

    /// Track of the nearest neighbour of sample n's 3-D point in previous.filtered (memoised).
    int OccluderTrack(int n) {
        int& track = track_memo_[static_cast<size_t>(n)];
        if (track != kTrackUnknown) return track;
        const Eigen::Vector3f& p = samples_[static_cast<size_t>(n)].point_world;
        float best_d2 = 0.f;
        int best = -1;
        filtered_grid_.VisitWithin(p, kOccluderTrackRadiusM, [&](int i) {
            const float d2 = (previous_.filtered[static_cast<size_t>(i)] - p).squaredNorm();
            if (best < 0 || d2 < best_d2) {
                best_d2 = d2;
                best = i;
            }
            return true;
        });
        track = best < 0 ? kNoTrack : previous_.point_track_ids[static_cast<size_t>(best)];
        return track;
    }

    /// Pixel coordinates run from -0.5 (the edge of pixel 0), see PinholeCamera::Contains.
    int Bucket(float px, int count) const {
        return std::clamp(static_cast<int>(std::floor((px + 0.5f) / radius_px_)), 0, count - 1);
    }
    int CellOf(const Eigen::Vector2f& uv) const {
        return Bucket(uv.y(), rows_) * cols_ + Bucket(uv.x(), cols_);
    }

    const ClassifierFrame& previous_;
    PointGrid filtered_grid_;  ///< over previous.filtered, for the occluder's track
    float radius_px_, margin_m_;
    int cols_, rows_;
    std::vector<int> cell_start_;
    std::vector<DepthSample> samples_;  ///< g_{t-delta}, ordered by cell
    std::vector<int> track_memo_;       ///< occluder track per sample, kTrackUnknown until used
};

enum class PointVote { kStatic, kDynamic, kOutsideFov, kOccluded };

/// Everything one point's vote needs of the previous frame.
class Voter {
public:
    Voter(const ClassifierFrame& previous, const PointGrid& dense_grid, float radius_m,
          const ClassifierConfig& config)
        : previous_(previous),
          dense_grid_(dense_grid),
          T_camera_world_(previous.T_world_camera.inverse()),
          radius_m_(radius_m),
          noise_m_per_m2_(previous.camera.baseline_m > 0.0 && previous.camera.fx > 0.0
                              ? static_cast<float>(config.disparity_noise_px /
                                                   (previous.camera.fx * previous.camera.baseline_m))
                              : 0.0f) {
        if (config.occlusion_samples > 0) occlusion_.emplace(previous, T_camera_world_, config);
    }

    /// Vote of the world point p of a cluster of track track_id.
    PointVote Vote(const Eigen::Vector3f& p, int track_id) {
        const Eigen::Vector3f p_camera = T_camera_world_ * p;
        const float radius =
            std::max(radius_m_, noise_m_per_m2_ * p_camera.z() * p_camera.z());
        // The search ball must lie within the depth the previous frame kept (l_d): a static
        // point just inside l_d had its earlier measurement, as likely just beyond it, cropped.
        const auto uv = previous_.camera.Project(p_camera);
        if (!uv || !previous_.camera.Contains(*uv) ||
            static_cast<double>(p_camera.z() + radius) > previous_.max_depth_m)
            return PointVote::kOutsideFov;
        if (occlusion_ && occlusion_->Occluded(*uv, p_camera.z(), track_id))
            return PointVote::kOccluded;
        // Static iff some point of h^d_{t-delta} is strictly closer than the radius: d/dt < l_NN.
        const bool has_near = dense_grid_.AnyCloserThan(p, radius);
        return has_near ? PointVote::kStatic : PointVote::kDynamic;
    }

private:
    const ClassifierFrame& previous_;
    const PointGrid& dense_grid_;
    Eigen::Isometry3f T_camera_world_;
    float radius_m_;
    float noise_m_per_m2_;  ///< depth noise per squared metre of depth [1/m]
    std::optional<OcclusionTest> occlusion_;
};

/// l_NN * dt [m], or nullopt when the frames cannot be compared (dt <= 0 or nothing observed).
std::optional<float> VotingRadius(const ClassifierFrame& current, const ClassifierFrame& previous,
                                  const ClassifierConfig& config) {
    const double dt = current.time_s - previous.time_s;
    if (!(dt > 0.0) || previous.dense.empty()) return std::nullopt;
    return static_cast<float>(config.velocity_threshold_mps * dt);
}

}  // namespace

std::string Validate(const ClassifierConfig& c) {
    if (!PositiveFinite(c.delta_s)) return "delta_s must be a positive number of seconds";
    if (!PositiveFinite(c.velocity_threshold_mps))
        return "velocity_threshold_mps must be a positive speed [m/s]";
    if (c.min_dynamic_votes < 1) return "min_dynamic_votes must be >= 1";
    if (!(c.min_dynamic_fraction > 0.0 && c.min_dynamic_fraction <= 1.0))
        return "min_dynamic_fraction must be in (0, 1]";
    if (!(std::isfinite(c.tau_s) && c.tau_s >= 0.0))
        return "tau_s must be a non-negative number of seconds";
    if (c.min_votes < 1) return "min_votes must be >= 1";
    if (c.min_consistent_decisions < 1) return "min_consistent_decisions must be >= 1";
    if (c.occlusion_samples < 0) return "occlusion_samples must be >= 0 (0 disables occlusion)";
    if (!PositiveFinite(c.occlusion_radius_px))
        return "occlusion_radius_px must be a positive number of pixels";
    if (!(std::isfinite(c.occlusion_depth_margin_m) && c.occlusion_depth_margin_m >= 0.0))
        return "occlusion_depth_margin_m must be a non-negative number of metres";
    if (!(std::isfinite(c.disparity_noise_px) && c.disparity_noise_px >= 0.0))
        return "disparity_noise_px must be a non-negative number of pixels";
    return {};
}

ObjectClass DecideClass(const ClusterVotes& votes, const ClassifierConfig& config) {
    const int num_votes = votes.num_static + votes.num_dynamic;
    if (num_votes < config.min_votes || num_votes <= 0) return ObjectClass::kUncertain;
    const double fraction = static_cast<double>(votes.num_dynamic) / num_votes;
    if (votes.num_dynamic >= config.min_dynamic_votes || fraction >= config.min_dynamic_fraction)
        return ObjectClass::kDynamic;
    return ObjectClass::kStatic;
}

std::vector<ClusterVotes> VoteClusters(const ClassifierFrame& current,
                                       const std::vector<Cluster>& clusters,
                                       const std::vector<int>& cluster_track_ids,
                                       const ClassifierFrame& previous,
                                       const ClassifierConfig& config) {
    const std::optional<float> radius = VotingRadius(current, previous, config);
    if (!radius) return std::vector<ClusterVotes>(clusters.size());
    const PointGrid dense_grid(previous.dense, *radius);
    return VoteClusters(current, clusters, cluster_track_ids, previous, dense_grid, config);
}

std::vector<ClusterVotes> VoteClusters(const ClassifierFrame& current,
                                       const std::vector<Cluster>& clusters,
                                       const std::vector<int>& cluster_track_ids,
                                       const ClassifierFrame& previous,
                                       const PointGrid& previous_dense_grid,
                                       const ClassifierConfig& config) {
    assert(cluster_track_ids.size() == clusters.size());
    assert(previous.point_track_ids.size() == previous.filtered.size());
    std::vector<ClusterVotes> out(clusters.size());
    const std::optional<float> radius = VotingRadius(current, previous, config);
    if (!radius || clusters.empty()) return out;
    Voter voter(previous, previous_dense_grid, *radius, config);
    for (size_t c = 0; c < clusters.size(); ++c) {
        ClusterVotes& v = out[c];
        for (const int i : clusters[c].indices) {
            switch (voter.Vote(current.filtered[static_cast<size_t>(i)], cluster_track_ids[c])) {
                case PointVote::kStatic: ++v.num_static; break;
                case PointVote::kDynamic: ++v.num_dynamic; break;
                case PointVote::kOutsideFov: ++v.num_outside_fov; break;
                case PointVote::kOccluded: ++v.num_occluded; break;
            }
        }
        v.frame_class = DecideClass(v, config);
    }
    return out;
}

ObjectClass ClassHistory::Update(int track_id, double time_s, ObjectClass frame_class) {
    auto it = history_.find(track_id);
    if (frame_class != ObjectClass::kUncertain) {  // ordered by time even if out of order
        it = history_.try_emplace(track_id).first;
        const std::pair<double, ObjectClass> entry(time_s, frame_class);
        it->second.insert(std::upper_bound(it->second.begin(), it->second.end(), entry, kByTime),
                          entry);
    }
    if (it == history_.end()) return ObjectClass::kUncertain;
    auto& entries = it->second;
    const double oldest_s = time_s - tau_s_;
    while (!entries.empty() && entries.front().first < oldest_s) entries.pop_front();
    if (entries.empty()) {
        history_.erase(it);
        return ObjectClass::kUncertain;
    }
    const ObjectClass first = entries.front().second;
    for (const auto& e : entries)
        if (e.second != first) return ObjectClass::kUncertain;
    return static_cast<int>(entries.size()) >= min_decisions_ ? first : ObjectClass::kUncertain;
}

void ClassHistory::Relabel(int from_id, int to_id) {
    if (from_id == to_id) return;
    auto from = history_.extract(from_id);
    if (from.empty()) return;
    auto& target = history_[to_id];
    target.insert(target.end(), from.mapped().begin(), from.mapped().end());
    std::stable_sort(target.begin(), target.end(), kByTime);
}

void ClassHistory::Prune(double time_s) {
    const double oldest_s = time_s - tau_s_;
    for (auto it = history_.begin(); it != history_.end();) {
        auto& entries = it->second;
        while (!entries.empty() && entries.front().first < oldest_s) entries.pop_front();
        it = entries.empty() ? history_.erase(it) : std::next(it);
    }
}

}  // namespace dynobs
