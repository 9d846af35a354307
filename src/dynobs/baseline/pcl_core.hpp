#pragma once
/// A PCL baseline of the dynobs core (issue 6): the filters of Section III-B, DBSCAN and the
/// per-point voting search of Section III-D built on PCL 1.13 (pcl::PassThrough,
/// pcl::VoxelGrid, pcl::RadiusOutlierRemoval, pcl::KdTreeFLANN), with the inputs, configs and
/// outputs of the dynobs functions, so that both run side by side on the same data. Only
/// dynobs types cross this interface; no PCL header reaches the callers.
///
/// Every Pcl* function gives exactly the output of its dynobs counterpart (tests/
/// test_pcl_baseline.cpp compares them bit for bit). Where PCL's definition differs, PCL's
/// primitive is adapted rather than dynobs's code copied:
/// - Crops: pcl::PassThrough keeps [min, max], dynobs (min, max]: the lower limit passed is
///   the next float above min. PassThrough also drops points with a non-finite x or y,
///   which dynobs's crops (testing z only) keep; DisparityToCloud gives finite points.
/// - Voxel filter: pcl::VoxelGrid has dynobs's voxels and output order, but sums each
///   centroid in float in the order of an unstable sort; dynobs sums in double in input
///   order, so the centroids differ in the last bits. The baseline keeps VoxelGrid's voxels
///   (its leaf layout) and recomputes each centroid with pcl::compute3DCentroid in double over
///   the voxel's points in input order. PclVoxelGridRaw is VoxelGrid's own output.
/// - Radius filter: pcl::RadiusOutlierRemoval (1.13, dense cloud) keeps a point whose
///   (l_n + 1)-th nearest neighbour, itself included, is within l_r: dynobs's count. PCL
///   compares the squared radius in double, dynobs in float; the radius passed puts PCL's
///   r^2 between dynobs's float r^2 and the next float.
/// - FLANN's radius search is strict (d^2 < float(r^2)); DBSCAN's eps-neighbourhood is
///   inclusive (d^2 <= float(eps)^2): the radius passed makes float(r^2) the next float.
/// - DBSCAN: PCL has none. PclDbscan is dynobs's algorithm (seeds in index order, a border
///   point goes to the first cluster that reaches it) on radiusSearch neighbourhoods, so the
///   labels, not only the partition, are dynobs's.
/// - Voting: the nearest neighbour in h^d_{t-delta} (nearestKSearch, k = 1, exact) votes
///   static iff d^2 < r^2, dynobs's strict test, with dynobs's radius r (l_NN * dt, or the
///   depth noise where ClassifierConfig::disparity_noise_px makes that larger). The
///   field-of-view exclusion uses dynobs's PinholeCamera (pcl::FrustumCulling tests planes, not
///   the pixel rectangle).
///   The occlusion exclusion has no PCL counterpart and is not done: compare against
///   VoteClusters with occlusion_samples = 0, as RunDynobsCore does.
/// Bit-exactness assumes that both sides compute d^2 = (dx^2 + dy^2) + dz^2 without fused
/// multiply-adds, as the default flags (no -march) do.
#include <vector>

#include "dynobs/core/dbscan.hpp"
#include "dynobs/core/filters.hpp"
#include "dynobs/core/motion_classifier.hpp"

namespace dynobs::baseline {

/// CropDepth by pcl::PassThrough on camera z: keeps 0 < z <= max_depth_m.
Cloud PclCropDepth(const Cloud& points_camera, double max_depth_m);
/// CropHeight by pcl::PassThrough on world z: keeps min_height_m < z <= max_height_m.
Cloud PclCropHeight(const Cloud& points_world, double min_height_m, double max_height_m);
/// VoxelFilter by pcl::VoxelGrid (leaf l_l), centroids in double as dynobs (see above).
Cloud PclVoxelFilter(const Cloud& points, double leaf_m);
/// pcl::VoxelGrid's output unchanged: float centroids, for timing PCL as it comes.
Cloud PclVoxelGridRaw(const Cloud& points, double leaf_m);
/// RadiusOutlierRemoval by pcl::RadiusOutlierRemoval (l_r, l_n). Points must be finite.
Cloud PclRadiusOutlierRemoval(const Cloud& points, double radius_m, int min_neighbors);
/// FilterCloud on PCL: the crops, the transform (Eigen, as dynobs), the voxel and radius filters.
FilteredClouds PclFilterCloud(const Cloud& points_camera, const Eigen::Isometry3f& T_world_camera,
                              const FilterConfig& config);
/// Dbscan with neighbourhoods from pcl::KdTreeFLANN::radiusSearch. Points must be finite.
std::vector<int> PclDbscan(const Cloud& points, const DbscanConfig& config);
/// VoteClusters without the occlusion exclusion, nearest neighbours from pcl::KdTreeFLANN.
std::vector<ClusterVotes> PclVoteClusters(const Cloud& points, double time_s,
                                          const std::vector<Cluster>& clusters,
                                          const ClassifierFrame& previous,
                                          const ClassifierConfig& config);

/// The configs of the core steps, as in PipelineConfig (filter, clustering, classification).
struct CoreConfig {
    FilterConfig filter;
    DbscanConfig dbscan;
    ClassifierConfig classifier;  ///< occlusion_samples is ignored: no occlusion exclusion
};

/// One frame's input to the core: the camera-frame cloud of DisparityToCloud and its pose.
struct CoreFrame {
    Eigen::Isometry3f T_world_camera{Eigen::Isometry3f::Identity()};
    double time_s{0.0};
    Cloud points_camera;   ///< camera frame [m]
    PinholeCamera camera;  ///< at the disparity's resolution
};

/// What the core makes of one frame.
struct CoreResult {
    FilteredClouds clouds;            ///< h^d and h^s, world frame
    std::vector<int> labels;          ///< DBSCAN label per point of h^s (or kNoise)
    std::vector<Cluster> clusters;    ///< the clusters of >= min_cluster_points points
    std::vector<ClusterVotes> votes;  ///< one per cluster, against the previous frame
};

/// Filter -> DBSCAN -> per-point vote against `previous` (e.g. VotingFrame of the frame about
/// delta earlier), every step on PCL.
CoreResult RunPclCore(const CoreFrame& frame, const ClassifierFrame& previous,
                      const CoreConfig& config);
/// The same on the dynobs functions (FilterCloud, Dbscan, VoteClusters with
/// occlusion_samples = 0), for the side-by-side comparison.
CoreResult RunDynobsCore(const CoreFrame& frame, const ClassifierFrame& previous,
                         const CoreConfig& config);
/// The frame as a later frame votes against it (no track ids: the occlusion test is off).
ClassifierFrame VotingFrame(const CoreFrame& frame, const CoreResult& result,
                            const CoreConfig& config);

}  // namespace dynobs::baseline
