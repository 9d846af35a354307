#include "dynobs/core/occlusion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>

namespace dynobs {
namespace {

/// Fixed seed of the depth-map sample: the same inputs always give the same votes.
constexpr std::uint32_t kSampleSeed = 20200519u;
/// Search radius for the track of an occluding point in the previous filtered cloud h^s [m].
constexpr float kOccluderTrackRadiusM = 0.2f;
constexpr int kNoTrack = -1;
constexpr int kTrackUnknown = -2;  ///< memo: occluder track not looked up yet

}  // namespace

std::vector<int> SampleIndices(size_t n, int k) {
    // A raw mt19937 gives the same numbers in every standard library; h^d is in image order, so
    // strata spread the sample over the image without an n-sized buffer.
    const size_t num = std::min(n, static_cast<size_t>(k));
    std::vector<int> indices(num);
    std::mt19937 rng(kSampleSeed);
    for (size_t i = 0; i < num; ++i)  // stratum i is [i n / num, (i + 1) n / num)
        indices[i] = static_cast<int>(i * n / num + rng() % ((i + 1) * n / num - i * n / num));
    return indices;
}

OcclusionTest::OcclusionTest(const ClassifierFrame& previous,
                             const Eigen::Isometry3f& T_camera_world,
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

bool OcclusionTest::Occluded(const Eigen::Vector2f& uv, float depth_m, int track_id) {
    const int n = Nearest(uv);
    if (n < 0 || !(samples_[static_cast<size_t>(n)].depth_m < depth_m - margin_m_)) return false;
    const int occluder = OccluderTrack(n);
    return occluder == kNoTrack || occluder != track_id;
}

int OcclusionTest::Nearest(const Eigen::Vector2f& uv) const {
    const int cx = Bucket(uv.x(), cols_), cy = Bucket(uv.y(), rows_);
    float best_d2 = radius_px_ * radius_px_;
    int best = -1;
    // The cells x - 1 .. x + 1 of a row are one run of samples_, in the same order as cell by
    // cell (the order matters: the last of equally near samples wins).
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

int OcclusionTest::OccluderTrack(int n) {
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
int OcclusionTest::Bucket(float px, int count) const {
    return std::clamp(static_cast<int>(std::floor((px + 0.5f) / radius_px_)), 0, count - 1);
}

int OcclusionTest::CellOf(const Eigen::Vector2f& uv) const {
    return Bucket(uv.y(), rows_) * cols_ + Bucket(uv.x(), cols_);
}

}  // namespace dynobs
