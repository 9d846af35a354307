#pragma once
/// The occlusion test of the paper's Section III-D ("Excluding points from voting"): a point of
/// the current frame does not vote when, in the previous frame, it was hidden behind a nearer
/// point of another track. The previous depth map g_{t-delta} is approximated by a seeded sample
/// of h^d_{t-delta} projected into the previous camera.
#include <vector>

#include "dynobs/core/motion_classifier.hpp"
#include "dynobs/core/point_grid.hpp"

namespace dynobs {

/// min(k, n) distinct indices of [0, n): one drawn uniformly from each of that many equal strata
/// (fixed seed), so the sample is random yet spread over the whole cloud and reproducible.
std::vector<int> SampleIndices(size_t n, int k);

/// g_{t-delta} as samples bucketed in square pixel cells of the search radius, so that a 2-D
/// nearest-neighbour query looks at the 3 x 3 cells around it. Borrows `previous`.
class OcclusionTest {
public:
    /// Samples config.occlusion_samples points of previous.dense; T_camera_world is the inverse
    /// of previous.T_world_camera.
    OcclusionTest(const ClassifierFrame& previous, const Eigen::Isometry3f& T_camera_world,
                  const ClassifierConfig& config);

    /// True when the query at pixel uv and depth depth_m (previous camera) was hidden behind a
    /// nearer point whose track is not track_id. Self-occlusion (same track) is not excluded.
    bool Occluded(const Eigen::Vector2f& uv, float depth_m, int track_id);

private:
    /// One projected point of h^d_{t-delta}: a pixel of the approximated depth map g_{t-delta}.
    struct DepthSample {
        Eigen::Vector2f uv;
        float depth_m;                ///< z in the previous camera frame
        Eigen::Vector3f point_world;  ///< the associated 3-D point n_{t-delta} of previous.dense
    };
    /// Index of the sample nearest to uv within the radius, or -1 when there is none.
    int Nearest(const Eigen::Vector2f& uv) const;
    /// Track of the nearest neighbour of sample n's 3-D point in previous.filtered (memoised).
    int OccluderTrack(int n);
    int Bucket(float px, int count) const;
    int CellOf(const Eigen::Vector2f& uv) const;

    const ClassifierFrame& previous_;
    PointGrid filtered_grid_;  ///< over previous.filtered, for the occluder's track
    float radius_px_, margin_m_;
    int cols_, rows_;
    std::vector<int> cell_start_;
    std::vector<DepthSample> samples_;  ///< g_{t-delta}, ordered by cell
    std::vector<int> track_memo_;       ///< occluder track per sample, kTrackUnknown until used
};

}  // namespace dynobs
