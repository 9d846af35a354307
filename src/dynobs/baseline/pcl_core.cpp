#include "dynobs/baseline/pcl_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include <pcl/common/centroid.h>
#include <pcl/filters/passthrough.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace dynobs::baseline {
namespace {

using PclCloud = pcl::PointCloud<pcl::PointXYZ>;
using KdTree = pcl::KdTreeFLANN<pcl::PointXYZ>;

constexpr float kInfinity = std::numeric_limits<float>::infinity();

/// A PCL copy of `points`; is_dense (no non-finite point) as PCL's filters expect it.
PclCloud::Ptr ToPcl(const Cloud& points) {
    auto cloud = pcl::make_shared<PclCloud>();
    cloud->resize(points.size());
    bool all_finite = true;
    for (size_t i = 0; i < points.size(); ++i) {
        (*cloud)[i].getVector3fMap() = points[i];
        all_finite = all_finite && points[i].allFinite();
    }
    cloud->is_dense = all_finite;
    return cloud;
}

Cloud FromPcl(const PclCloud& cloud) {
    Cloud points(cloud.size());
    for (size_t i = 0; i < cloud.size(); ++i) points[i] = cloud[i].getVector3fMap();
    return points;
}

/// FLANN keeps d^2 < float(r^2). The r whose float square is the float after float(radius)^2
/// makes that d^2 <= float(radius)^2, dynobs's inclusive test (PointGrid::VisitWithin).
double InclusiveFlannRadius(double radius_m) {
    const float r = static_cast<float>(radius_m);
    return std::sqrt(static_cast<double>(std::nextafter(r * r, kInfinity)));
}

/// pcl::RadiusOutlierRemoval keeps d^2 <= r^2 in double. An r^2 halfway between float(radius)^2
/// and the next float (rounding of the square stays far from both) is dynobs's float test.
double InclusiveDoubleRadius(double radius_m) {
    const float r = static_cast<float>(radius_m);
    const float r2 = r * r;
    return std::sqrt(0.5 * (static_cast<double>(r2) + std::nextafter(r2, kInfinity)));
}

/// Points with above < z <= max: PassThrough keeps [min, max], so min is the float after above.
PclCloud::Ptr CropZ(const PclCloud::ConstPtr& in, float above, float max) {
    pcl::PassThrough<pcl::PointXYZ> pass;
    pass.setInputCloud(in);
    pass.setFilterFieldName("z");
    pass.setFilterLimits(std::nextafter(above, kInfinity), max);
    auto out = pcl::make_shared<PclCloud>();
    pass.filter(*out);
    return out;
}

/// pcl::VoxelGrid, with its leaf layout (voxel of each input point) kept when asked.
PclCloud::Ptr VoxelGrid(const PclCloud::ConstPtr& in, double leaf_m,
                        pcl::VoxelGrid<pcl::PointXYZ>& grid, bool save_layout) {
    const auto leaf = static_cast<float>(leaf_m);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.setSaveLeafLayout(save_layout);
    grid.setInputCloud(in);
    auto out = pcl::make_shared<PclCloud>();
    grid.filter(*out);
    return out;
}

/// VoxelGrid's voxels with each centroid recomputed in double over its points in input order.
PclCloud::Ptr VoxelCentroids(const PclCloud::ConstPtr& in, double leaf_m) {
    if (in->empty()) return pcl::make_shared<PclCloud>();
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    PclCloud::Ptr out = VoxelGrid(in, leaf_m, grid, true);
    // No divisions: PCL refused a grid of over 2^31 cells and returned the input; so do we.
    if (grid.getNrDivisions().isZero()) return out;
    // Counting sort of the input by output voxel: start[v] .. start[v + 1] are voxel v's points.
    std::vector<int> voxel_of(in->size(), -1);
    std::vector<int> start(out->size() + 1, 0);
    for (size_t i = 0; i < in->size(); ++i) {
        if (!pcl::isXYZFinite((*in)[i])) continue;  // VoxelGrid skipped them too
        voxel_of[i] = grid.getCentroidIndex((*in)[i]);
        ++start[static_cast<size_t>(voxel_of[i] + 1)];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    pcl::Indices members(static_cast<size_t>(start.back()));
    std::vector<int> next(start.begin(), start.end() - 1);
    for (size_t i = 0; i < in->size(); ++i) {
        if (voxel_of[i] < 0) continue;
        int& slot = next[static_cast<size_t>(voxel_of[i])];
        members[static_cast<size_t>(slot++)] = static_cast<int>(i);
    }
    pcl::Indices voxel;
    Eigen::Vector4d centroid;
    for (size_t v = 0; v < out->size(); ++v) {
        voxel.assign(members.begin() + start[v], members.begin() + start[v + 1]);
        pcl::compute3DCentroid(*in, voxel, centroid);
        (*out)[v].getVector3fMap() = centroid.head<3>().cast<float>();
    }
    return out;
}

PclCloud::Ptr RadiusOutliers(const PclCloud::ConstPtr& in, double radius_m, int min_neighbors) {
    if (min_neighbors <= 0 || in->empty()) return pcl::make_shared<PclCloud>(*in);
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> ror;
    ror.setInputCloud(in);
    ror.setRadiusSearch(InclusiveDoubleRadius(radius_m));
    ror.setMinNeighborsInRadius(min_neighbors);
    auto out = pcl::make_shared<PclCloud>();
    ror.filter(*out);
    return out;
}

/// DBSCAN's labels with neighbourhoods from FLANN (dynobs's DbscanLabels, so the labels and
/// border assignment are dynobs's).
std::vector<int> DbscanLabelsFlann(const PclCloud::ConstPtr& cloud, const DbscanConfig& config) {
    if (cloud->empty()) return {};
    KdTree tree(false);  // unsorted results: the neighbour order does not change the labels
    tree.setInputCloud(cloud);
    const double radius = InclusiveFlannRadius(config.eps_m);
    pcl::Indices found;
    std::vector<float> sqr_distances;
    return DbscanLabels(
        cloud->size(), config.min_points,
        [&](int i) { return tree.radiusSearch(i, radius, found, sqr_distances) >= config.min_points; },
        [&](int i, std::vector<int>& out) {
            tree.radiusSearch(i, radius, found, sqr_distances);
            out.assign(found.begin(), found.end());
        });
}

/// True when p (camera frame of `previous`) was not observed by `previous`: outside its image,
/// or its search ball of `radius` reaching beyond its l_d (Voter::Vote).
/// Filter -> DBSCAN -> clusters of min_cluster_points -> vote, with the given step functions.
template <typename Filter, typename Clusterer, typename Vote>
CoreResult RunCore(const CoreFrame& frame, const CoreConfig& config, Filter filter,
                   Clusterer cluster, Vote vote) {
    CoreResult r;
    r.clouds = filter(frame.points_camera, frame.T_world_camera, config.filter);
    r.labels = cluster(r.clouds.filtered, config.dbscan);
    r.clusters = LargeClusters(r.clouds.filtered, r.labels, config.dbscan);
    r.votes = vote(r.clouds.filtered, frame.time_s, r.clusters);
    return r;
}

}  // namespace

Cloud PclCropDepth(const Cloud& points_camera, double max_depth_m) {
    return FromPcl(*CropZ(ToPcl(points_camera), 0.f, static_cast<float>(max_depth_m)));
}

Cloud PclCropHeight(const Cloud& points_world, double min_height_m, double max_height_m) {
    return FromPcl(*CropZ(ToPcl(points_world), static_cast<float>(min_height_m),
                          static_cast<float>(max_height_m)));
}

Cloud PclVoxelFilter(const Cloud& points, double leaf_m) {
    return FromPcl(*VoxelCentroids(ToPcl(points), leaf_m));
}

Cloud PclVoxelGridRaw(const Cloud& points, double leaf_m) {
    if (points.empty()) return {};
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    return FromPcl(*VoxelGrid(ToPcl(points), leaf_m, grid, false));
}

Cloud PclRadiusOutlierRemoval(const Cloud& points, double radius_m, int min_neighbors) {
    return FromPcl(*RadiusOutliers(ToPcl(points), radius_m, min_neighbors));
}

FilteredClouds PclFilterCloud(const Cloud& points_camera, const Eigen::Isometry3f& T_world_camera,
                              const FilterConfig& config) {
    PclCloud::Ptr world =
        CropZ(ToPcl(points_camera), 0.f, static_cast<float>(config.max_depth_m));
    // Eigen's product, as FilterCloud: pcl::transformPointCloud sums in another order.
    for (auto& p : *world) p.getVector3fMap() = T_world_camera * p.getVector3fMap();
    const PclCloud::Ptr dense = CropZ(world, static_cast<float>(config.min_height_m),
                                      static_cast<float>(config.max_height_m));
    FilteredClouds result;
    result.dense = FromPcl(*dense);
    result.filtered = FromPcl(*RadiusOutliers(VoxelCentroids(dense, config.voxel_size_m),
                                              config.radius_m, config.min_neighbors));
    return result;
}

std::vector<int> PclDbscan(const Cloud& points, const DbscanConfig& config) {
    return DbscanLabelsFlann(ToPcl(points), config);
}

std::vector<ClusterVotes> PclVoteClusters(const Cloud& points, double time_s,
                                          const std::vector<Cluster>& clusters,
                                          const ClassifierFrame& previous,
                                          const ClassifierConfig& config) {
    std::vector<ClusterVotes> out(clusters.size());
    const double dt = time_s - previous.time_s;
    if (!(dt > 0.0) || previous.dense.empty() || clusters.empty()) return out;
    // Static iff d^2 < r * r with dynobs's float radius r = max(l_NN * dt, depth noise)
    // (Voter::Vote, the same float expressions).
    const auto radius = static_cast<float>(config.velocity_threshold_mps * dt);
    const float noise_m_per_m2 =
        previous.camera.baseline_m > 0.0 && previous.camera.fx > 0.0
            ? static_cast<float>(config.disparity_noise_px /
                                 (previous.camera.fx * previous.camera.baseline_m))
            : 0.0f;
    KdTree tree(false);
    tree.setInputCloud(ToPcl(previous.dense));
    const Eigen::Isometry3f T_camera_world = previous.T_world_camera.inverse();
    pcl::Indices nearest;
    std::vector<float> sqr_distances;
    for (size_t c = 0; c < clusters.size(); ++c) {
        ClusterVotes& v = out[c];
        for (const int i : clusters[c].indices) {
            const Eigen::Vector3f& p = points[static_cast<size_t>(i)];
            const Eigen::Vector3f p_camera = T_camera_world * p;
            const float r = std::max(radius, noise_m_per_m2 * p_camera.z() * p_camera.z());
            if (OutsidePreviousView(previous, p_camera, r)) {
                ++v.num_outside_fov;
                continue;
            }
            // The nearest neighbour (exact: FLANN's eps is 0) decides, strictly as dynobs.
            tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 1, nearest, sqr_distances);
            if (sqr_distances[0] < r * r)
                ++v.num_static;
            else
                ++v.num_dynamic;
        }
        v.frame_class = DecideClass(v, config);
    }
    return out;
}

CoreResult RunPclCore(const CoreFrame& frame, const ClassifierFrame& previous,
                      const CoreConfig& config) {
    return RunCore(frame, config, PclFilterCloud, PclDbscan,
                   [&](const Cloud& points, double time_s, const std::vector<Cluster>& c) {
                       return PclVoteClusters(points, time_s, c, previous, config.classifier);
                   });
}

CoreResult RunDynobsCore(const CoreFrame& frame, const ClassifierFrame& previous,
                         const CoreConfig& config) {
    ClassifierConfig classifier = config.classifier;
    // Like for like: the PCL core has no occlusion test and no spread of l_dyn^abs's votes.
    classifier.occlusion_samples = 0;
    classifier.max_dynamic_spread_m = 0.0;
    return RunCore(frame, config, FilterCloud, Dbscan,
                   [&](const Cloud& points, double time_s, const std::vector<Cluster>& c) {
                       return VoteClusters(points, time_s, c, std::vector<int>(c.size(), -1),
                                           previous, classifier);
                   });
}

ClassifierFrame VotingFrame(const CoreFrame& frame, const CoreResult& result,
                            const CoreConfig& config) {
    return {frame.time_s,        result.clouds.dense,  result.clouds.filtered,
            std::vector<int>(result.clouds.filtered.size(), -1),
            frame.camera,        frame.T_world_camera,
            VotingDepth(config.filter.max_depth_m, frame.camera, config.classifier)};
}

}  // namespace dynobs::baseline
