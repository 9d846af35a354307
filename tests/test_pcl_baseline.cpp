/// The PCL baseline (src/dynobs/baseline/) against the dynobs core on one rendered frame pair of
/// sim::DemoScene() (a person crossing 2.5-4 m ahead, seed 7, SGBM): every step must give exactly
/// dynobs's output, compared bit for bit (no tolerance: the baseline reproduces dynobs's float
/// arithmetic), plus the boundary cases where PCL's own definitions differ.
#include "dynobs/baseline/pcl_core.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "dynobs/core/point_cloud.hpp"
#include "dynobs/core/stereo.hpp"
#include "dynobs/sim/renderer.hpp"

namespace dynobs {
namespace {

using baseline::CoreConfig;
using baseline::CoreFrame;

/// The frame at t = 2.4 s and the one delta = 0.4 s earlier, as the pipeline sees them: SGBM
/// 3-way + WLS at half of 752x480, with its outliers (what the radius filter is for).
struct FramePair {
    CoreFrame now, before;
};

CoreFrame RenderFrame(const sim::Simulator& sim, SgbmDisparity& sgbm, int index) {
    const sim::RenderedFrame f = sim.Render(index);
    CoreFrame frame;
    frame.T_world_camera = f.T_world_camera.cast<float>();
    frame.time_s = f.time_s;
    frame.camera = sgbm.CameraAt(sim.camera());
    frame.points_camera = DisparityToCloud(sgbm.Compute(f.left, f.right), frame.camera);
    return frame;
}

const FramePair& DemoFrames() {
    static const FramePair pair = [] {
        const sim::Simulator sim(sim::DemoScene(), 7);
        SgbmDisparity sgbm(StereoConfig{});
        const int now = static_cast<int>(std::lround(2.4 * sim.frame_rate_hz()));
        const int before = static_cast<int>(std::lround(2.0 * sim.frame_rate_hz()));
        return FramePair{RenderFrame(sim, sgbm, now), RenderFrame(sim, sgbm, before)};
    }();
    return pair;
}

const CoreConfig kConfig{};  // the project defaults (l_d, l_g, l_h, l_l, l_n, l_r, eps, ...)

/// h^d of the frame (dynobs), the input of the voxel filter.
Cloud Dense(const CoreFrame& f) {
    return FilterCloud(f.points_camera, f.T_world_camera, kConfig.filter).dense;
}

std::vector<std::array<float, 3>> SortedPoints(const Cloud& cloud) {
    std::vector<std::array<float, 3>> points;
    for (const auto& p : cloud) points.push_back({p.x(), p.y(), p.z()});
    std::sort(points.begin(), points.end());
    return points;
}

/// True when the labels split the points alike, up to renaming the clusters (noise is noise).
bool SamePartition(const std::vector<int>& a, const std::vector<int>& b) {
    if (a.size() != b.size()) return false;
    std::map<int, int> a_to_b, b_to_a;
    for (size_t i = 0; i < a.size(); ++i) {
        if ((a[i] == kNoise) != (b[i] == kNoise)) return false;
        if (a[i] == kNoise) continue;
        if (a_to_b.try_emplace(a[i], b[i]).first->second != b[i]) return false;
        if (b_to_a.try_emplace(b[i], a[i]).first->second != a[i]) return false;
    }
    return true;
}

void ExpectSameVotes(const std::vector<ClusterVotes>& pcl, const std::vector<ClusterVotes>& ref) {
    ASSERT_EQ(pcl.size(), ref.size());
    for (size_t c = 0; c < ref.size(); ++c) {
        EXPECT_EQ(pcl[c].num_static, ref[c].num_static) << "cluster " << c;
        EXPECT_EQ(pcl[c].num_dynamic, ref[c].num_dynamic) << "cluster " << c;
        EXPECT_EQ(pcl[c].num_outside_fov, ref[c].num_outside_fov) << "cluster " << c;
        EXPECT_EQ(pcl[c].num_occluded, ref[c].num_occluded) << "cluster " << c;
        EXPECT_EQ(pcl[c].frame_class, ref[c].frame_class) << "cluster " << c;
    }
}

TEST(PclBaseline, CropDepthKeepsTheSamePoints) {
    const Cloud& in = DemoFrames().now.points_camera;
    const Cloud ref = CropDepth(in, kConfig.filter.max_depth_m);
    ASSERT_GT(ref.size(), 10000u);
    ASSERT_LT(ref.size(), in.size());  // the frame sees beyond l_d: the crop is exercised
    EXPECT_EQ(SortedPoints(baseline::PclCropDepth(in, kConfig.filter.max_depth_m)),
              SortedPoints(ref));
}

TEST(PclBaseline, CropHeightKeepsTheSamePoints) {
    const CoreFrame& f = DemoFrames().now;
    const FilterConfig& fc = kConfig.filter;
    const Cloud world =
        TransformCloud(CropDepth(f.points_camera, fc.max_depth_m), f.T_world_camera);
    const Cloud ref = CropHeight(world, fc.min_height_m, fc.max_height_m);
    ASSERT_GT(ref.size(), 5000u);
    ASSERT_LT(ref.size(), world.size());  // the floor is cut
    EXPECT_EQ(SortedPoints(baseline::PclCropHeight(world, fc.min_height_m, fc.max_height_m)),
              SortedPoints(ref));
}

TEST(PclBaseline, CropsExcludeTheLowerLimitAndIncludeTheUpper) {
    const Cloud points{{0.f, 0.f, 0.f}, {0.f, 0.f, 0.15f}, {0.f, 0.f, 1.8f},
                       {0.f, 0.f, std::nextafter(1.8f, 2.f)}, {0.f, 0.f, 1.f}};
    EXPECT_EQ(SortedPoints(baseline::PclCropHeight(points, 0.15, 1.8)),
              SortedPoints(CropHeight(points, 0.15, 1.8)));
    EXPECT_EQ(baseline::PclCropHeight(points, 0.15, 1.8).size(), 2u);  // 1.8 and 1.0
    EXPECT_EQ(SortedPoints(baseline::PclCropDepth(points, 1.8)),
              SortedPoints(CropDepth(points, 1.8)));
}

TEST(PclBaseline, VoxelFilterGivesTheSameCentroidsInTheSameOrder) {
    const Cloud dense = Dense(DemoFrames().now);
    const Cloud ref = VoxelFilter(dense, kConfig.filter.voxel_size_m);
    ASSERT_LT(ref.size(), dense.size() / 2);  // voxels hold several points each
    EXPECT_EQ(SortedPoints(baseline::PclVoxelFilter(dense, kConfig.filter.voxel_size_m)),
              SortedPoints(ref));
    EXPECT_EQ(baseline::PclVoxelFilter(dense, kConfig.filter.voxel_size_m), ref);
}

TEST(PclBaseline, RawVoxelGridDiffersFromDynobsOnlyByFloatRounding) {
    // pcl::VoxelGrid sums in float in an unsorted order: same voxels and order, centroids
    // within a few float ulps of 5 m (4.8e-7 m each) times the points of a voxel.
    const Cloud dense = Dense(DemoFrames().now);
    const Cloud ref = VoxelFilter(dense, kConfig.filter.voxel_size_m);
    const Cloud raw = baseline::PclVoxelGridRaw(dense, kConfig.filter.voxel_size_m);
    ASSERT_EQ(raw.size(), ref.size());
    for (size_t i = 0; i < ref.size(); ++i) ASSERT_LT((raw[i] - ref[i]).norm(), 1e-4f) << i;
}

/// Radius-filter settings (l_r [m], l_n): the default, then tight ones where many points sit
/// at the threshold count, so that a count off by one shows.
const std::vector<std::pair<double, int>> kRadiusCases{{0.5, 30}, {0.1, 4}, {0.15, 8}, {0.2, 15}};

TEST(PclBaseline, RadiusOutlierRemovalKeepsTheSamePoints) {
    for (const CoreFrame* f : {&DemoFrames().now, &DemoFrames().before}) {
        const Cloud voxels = VoxelFilter(Dense(*f), kConfig.filter.voxel_size_m);
        for (const auto& [radius_m, min_neighbors] : kRadiusCases) {
            const Cloud ref = RadiusOutlierRemoval(voxels, radius_m, min_neighbors);
            ASSERT_GT(ref.size(), voxels.size() / 2);
            EXPECT_EQ(baseline::PclRadiusOutlierRemoval(voxels, radius_m, min_neighbors), ref)
                << "t " << f->time_s << " l_r " << radius_m << " l_n " << min_neighbors;
        }
    }
}

TEST(PclBaseline, OffByOneNeighbourChangesTheFrameResult) {
    // The frames discriminate: a radius filter or DBSCAN off by one neighbour fails the tests.
    const Cloud voxels = VoxelFilter(Dense(DemoFrames().now), kConfig.filter.voxel_size_m);
    const auto [radius_m, n] = kRadiusCases[1];
    const Cloud ref = RadiusOutlierRemoval(voxels, radius_m, n);
    EXPECT_NE(baseline::PclRadiusOutlierRemoval(voxels, radius_m, n + 1), ref);
    EXPECT_NE(baseline::PclRadiusOutlierRemoval(voxels, radius_m, n - 1), ref);
    const Cloud filtered = RadiusOutlierRemoval(voxels, kConfig.filter.radius_m, 30);
    const DbscanConfig tight{0.1, 5, 1};  // eps of two voxels: core counts near min_points
    const std::vector<int> labels = Dbscan(filtered, tight);
    DbscanConfig off = tight;
    ++off.min_points;
    EXPECT_FALSE(SamePartition(baseline::PclDbscan(filtered, off), labels));
    off.min_points -= 2;
    EXPECT_FALSE(SamePartition(baseline::PclDbscan(filtered, off), labels));
}

TEST(PclBaseline, NeighbourAtExactlyTheRadiusCounts) {
    // d^2 == float(r)^2: inside for dynobs (<=); outside for raw FLANN (<) and, where r is no
    // exact float (0.1), for PCL's double r^2. 0.5 and 0.1f^2 are what the floats compute.
    for (const float r : {0.5f, 0.1f}) {
        const Cloud pair{{0.f, 0.f, 1.f}, {r, 0.f, 1.f}};
        const Cloud apart{{0.f, 0.f, 1.f}, {std::nextafter(r, 1.f), 0.f, 1.f}};
        EXPECT_EQ(RadiusOutlierRemoval(pair, r, 1).size(), 2u) << r;
        EXPECT_EQ(baseline::PclRadiusOutlierRemoval(pair, r, 1).size(), 2u) << r;
        EXPECT_EQ(baseline::PclRadiusOutlierRemoval(apart, r, 1).size(), 0u) << r;
        const DbscanConfig dbscan{r, 2, 1};
        EXPECT_EQ(Dbscan(pair, dbscan), (std::vector<int>{0, 0})) << r;
        EXPECT_EQ(baseline::PclDbscan(pair, dbscan), (std::vector<int>{0, 0})) << r;
        EXPECT_EQ(baseline::PclDbscan(apart, dbscan), (std::vector<int>{kNoise, kNoise})) << r;
    }
}

TEST(PclBaseline, VoteNeedsANeighbourStrictlyCloserThanTheVotingDistance) {
    // l_NN * dt = 0.5 m: a previous point at exactly 0.5 m means the point moved (dynamic).
    ClassifierFrame current, previous;
    current.time_s = 1.0;
    current.filtered = {{0.f, 0.f, 1.f}, {0.f, 0.1f, 1.f}};
    previous.camera = {100.0, 100.0, 50.0, 50.0, 100, 100, 0.1};
    previous.dense = {{0.5f, 0.f, 1.f}, {std::nextafter(0.5f, 0.f), 0.1f, 1.f}};
    ClassifierConfig config;
    config.velocity_threshold_mps = 0.5;
    config.occlusion_samples = 0;
    config.min_votes = 1;
    const std::vector<Cluster> clusters{MakeCluster(current.filtered, {0}),
                                        MakeCluster(current.filtered, {1})};
    const auto ref =
        VoteClusters(current.filtered, current.time_s, clusters, {-1, -1}, previous, config);
    ASSERT_EQ(ref[0].num_dynamic, 1);
    ASSERT_EQ(ref[1].num_static, 1);
    ExpectSameVotes(
        baseline::PclVoteClusters(current.filtered, current.time_s, clusters, previous, config),
        ref);
}

TEST(PclBaseline, FilterCloudGivesTheSameDenseAndFilteredClouds) {
    const CoreFrame& f = DemoFrames().now;
    const FilteredClouds ref = FilterCloud(f.points_camera, f.T_world_camera, kConfig.filter);
    const FilteredClouds pcl =
        baseline::PclFilterCloud(f.points_camera, f.T_world_camera, kConfig.filter);
    EXPECT_EQ(pcl.dense, ref.dense);
    EXPECT_EQ(pcl.filtered, ref.filtered);
}

TEST(PclBaseline, DbscanGivesTheSameClustersAndBorderPoints) {
    const CoreFrame& f = DemoFrames().now;
    const Cloud filtered = FilterCloud(f.points_camera, f.T_world_camera, kConfig.filter).filtered;
    const std::vector<int> ref = Dbscan(filtered, kConfig.dbscan);
    ASSERT_GE(*std::max_element(ref.begin(), ref.end()), 2);  // several clusters
    ASSERT_GT(std::count(ref.begin(), ref.end(), kNoise), 0);
    const std::vector<int> pcl = baseline::PclDbscan(filtered, kConfig.dbscan);
    EXPECT_TRUE(SamePartition(pcl, ref));
    EXPECT_EQ(pcl, ref);  // the same seeds in index order give the same cluster ids too
}

TEST(PclBaseline, DbscanMatchesOverASweepOfEpsAndMinPoints) {
    for (const CoreFrame* f : {&DemoFrames().now, &DemoFrames().before}) {
        const Cloud filtered =
            FilterCloud(f->points_camera, f->T_world_camera, kConfig.filter).filtered;
        for (const double eps_m : {0.05, 0.1, 0.15, 0.3})
            for (const int min_points : {2, 5, 10, 20}) {
                const DbscanConfig config{eps_m, min_points, 1};
                EXPECT_EQ(baseline::PclDbscan(filtered, config), Dbscan(filtered, config))
                    << "t " << f->time_s << " eps " << eps_m << " min_points " << min_points;
            }
    }
}

TEST(PclBaseline, EveryPointVotesAlike) {
    // One cluster per point of h^s: the votes are the per-point nearest-neighbour tests.
    const FramePair& frames = DemoFrames();
    ClassifierFrame current;
    current.time_s = frames.now.time_s;
    current.filtered = FilterCloud(frames.now.points_camera, frames.now.T_world_camera,
                                   kConfig.filter).filtered;
    const auto before = baseline::RunDynobsCore(frames.before, {}, kConfig);
    const ClassifierFrame previous = baseline::VotingFrame(frames.before, before, kConfig);
    std::vector<Cluster> singles;
    for (size_t i = 0; i < current.filtered.size(); ++i)
        singles.push_back(MakeCluster(current.filtered, {static_cast<int>(i)}));
    ClassifierConfig classifier = kConfig.classifier;
    classifier.occlusion_samples = 0;
    const auto ref = VoteClusters(current.filtered, current.time_s, singles,
                                  std::vector<int>(singles.size(), -1), previous, classifier);
    const auto count = [&](int ClusterVotes::*field) {
        int n = 0;
        for (const auto& v : ref) n += v.*field;
        return n;
    };
    ASSERT_GT(count(&ClusterVotes::num_static), 1000);  // the room
    ASSERT_GT(count(&ClusterVotes::num_dynamic), 50);   // the person, and what came into view
    ExpectSameVotes(
        baseline::PclVoteClusters(current.filtered, current.time_s, singles, previous, classifier),
        ref);
    // With the depth-noise radius (beyond the paper) too.
    classifier.disparity_noise_px = 0.5;
    const auto noisy = VoteClusters(current.filtered, current.time_s, singles,
                                    std::vector<int>(singles.size(), -1), previous, classifier);
    ExpectSameVotes(
        baseline::PclVoteClusters(current.filtered, current.time_s, singles, previous, classifier),
        noisy);
}

TEST(PclBaseline, WholeCoreGivesTheSameResult) {
    const FramePair& frames = DemoFrames();
    const auto ref_before = baseline::RunDynobsCore(frames.before, {}, kConfig);
    const auto pcl_before = baseline::RunPclCore(frames.before, {}, kConfig);
    const auto ref = baseline::RunDynobsCore(
        frames.now, baseline::VotingFrame(frames.before, ref_before, kConfig), kConfig);
    const auto pcl = baseline::RunPclCore(
        frames.now, baseline::VotingFrame(frames.before, pcl_before, kConfig), kConfig);
    EXPECT_EQ(pcl.clouds.dense, ref.clouds.dense);
    EXPECT_EQ(pcl.clouds.filtered, ref.clouds.filtered);
    EXPECT_EQ(pcl.labels, ref.labels);
    ASSERT_EQ(pcl.clusters.size(), ref.clusters.size());
    ASSERT_GE(ref.clusters.size(), 2u);
    for (size_t c = 0; c < ref.clusters.size(); ++c)
        EXPECT_EQ(pcl.clusters[c].indices, ref.clusters[c].indices) << "cluster " << c;
    ExpectSameVotes(pcl.votes, ref.votes);
    const auto dynamic = std::count_if(ref.votes.begin(), ref.votes.end(), [](const auto& v) {
        return v.frame_class == ObjectClass::kDynamic;
    });
    EXPECT_GE(dynamic, 1);  // the crossing person
}

TEST(PclBaseline, EmptyInputsGiveEmptyOutputs) {
    const Cloud none;
    EXPECT_TRUE(baseline::PclCropDepth(none, 5.0).empty());
    EXPECT_TRUE(baseline::PclVoxelFilter(none, 0.05).empty());
    EXPECT_TRUE(baseline::PclVoxelGridRaw(none, 0.05).empty());
    EXPECT_TRUE(baseline::PclRadiusOutlierRemoval(none, 0.5, 30).empty());
    EXPECT_TRUE(baseline::PclDbscan(none, kConfig.dbscan).empty());
    const auto r = baseline::RunPclCore(CoreFrame{}, {}, kConfig);
    EXPECT_TRUE(r.clouds.filtered.empty() && r.clusters.empty() && r.votes.empty());
}

}  // namespace
}  // namespace dynobs
