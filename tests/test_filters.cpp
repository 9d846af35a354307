#include "dynobs/core/filters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "test_utils.hpp"

namespace dynobs {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Naive VoxelFilter: std::map keyed by (z, y, x), centroid summed in input order.
Cloud NaiveVoxelFilter(const Cloud& points, double leaf_m) {
    const float inv = 1.f / static_cast<float>(leaf_m);
    std::map<std::tuple<int, int, int>, std::vector<Eigen::Vector3f>> voxels;
    for (const auto& p : points) {
        const auto f = [&](float v) { return static_cast<int>(std::floor(v * inv)); };
        voxels[{f(p.z()), f(p.y()), f(p.x())}].push_back(p);
    }
    Cloud out;
    for (const auto& [key, members] : voxels) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (const auto& p : members) sum += p.cast<double>();
        out.push_back((sum / static_cast<double>(members.size())).cast<float>());
    }
    return out;
}

/// Brute-force radius filter: keep points with >= min_neighbors OTHER points within radius.
Cloud NaiveRadiusOutlierRemoval(const Cloud& points, double radius_m, int min_neighbors) {
    const float r = static_cast<float>(radius_m);
    Cloud out;
    for (size_t i = 0; i < points.size(); ++i) {
        int others = 0;
        for (size_t j = 0; j < points.size(); ++j)
            others += j != i && (points[j] - points[i]).squaredNorm() <= r * r;
        if (others >= min_neighbors) out.push_back(points[i]);
    }
    return out;
}

void ExpectSameClouds(const Cloud& a, const Cloud& b) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "point " << i;
}

TEST(Filters, DefaultsArePaperValuesAndValid) {
    const FilterConfig config;
    EXPECT_EQ(config.max_depth_m, 5.0);    // l_d
    EXPECT_EQ(config.min_height_m, 0.15);  // l_g
    EXPECT_EQ(config.max_height_m, 1.8);   // l_h
    EXPECT_EQ(config.voxel_size_m, 0.05);  // l_l
    EXPECT_EQ(config.min_neighbors, 30);   // l_n
    EXPECT_EQ(config.radius_m, 0.5);       // l_r
    EXPECT_EQ(Validate(config), "");
}

TEST(Filters, ValidateRejectsEachBadFieldByName) {
    const std::vector<std::pair<std::string, void (*)(FilterConfig&)>> cases = {
        {"max_depth_m", [](FilterConfig& c) { c.max_depth_m = 0.0; }},
        {"max_depth_m", [](FilterConfig& c) { c.max_depth_m = -1.0; }},
        {"max_depth_m", [](FilterConfig& c) { c.max_depth_m = kInf; }},
        {"min_height_m", [](FilterConfig& c) { c.min_height_m = kNan; }},
        {"max_height_m", [](FilterConfig& c) { c.max_height_m = kInf; }},
        {"min_height_m", [](FilterConfig& c) { c.min_height_m = c.max_height_m; }},
        {"voxel_size_m", [](FilterConfig& c) { c.voxel_size_m = 0.0; }},
        {"voxel_size_m", [](FilterConfig& c) { c.voxel_size_m = kNan; }},
        {"min_neighbors", [](FilterConfig& c) { c.min_neighbors = -1; }},
        {"radius_m", [](FilterConfig& c) { c.radius_m = 0.0; }},
        {"radius_m", [](FilterConfig& c) { c.radius_m = kInf; }},
    };
    for (const auto& [field, mutate] : cases) {
        FilterConfig config;
        mutate(config);
        const std::string message = Validate(config);
        EXPECT_NE(message.find(field), std::string::npos) << field << ": '" << message << "'";
    }
    FilterConfig zero_neighbors;
    zero_neighbors.min_neighbors = 0;
    zero_neighbors.min_height_m = -0.5;
    EXPECT_EQ(Validate(zero_neighbors), "");
}

TEST(Filters, CropDepthKeepsPositiveDepthUpToLimitInclusive) {
    const Cloud points{{0, 0, 0.f},  {1, 2, 5.f},           {0, 0, 5.0001f}, {0, 0, -1.f},
                       {3, 0, 0.1f}, {0, 0, std::nanf("")}, {-1, -1, 2.5f}};
    const Cloud kept = CropDepth(points, 5.0);
    ExpectSameClouds(kept, {{1, 2, 5.f}, {3, 0, 0.1f}, {-1, -1, 2.5f}});
    EXPECT_TRUE(CropDepth({}, 5.0).empty());
}

TEST(Filters, CropHeightExcludesLowerBoundAndIncludesUpperBound) {
    const Cloud points{{0, 0, 0.15f},   {0, 0, 0.1501f}, {1, 1, 1.8f},
                       {0, 0, 1.8001f}, {0, 0, -2.f},    {5, 5, 1.0f}};
    const Cloud kept = CropHeight(points, 0.15, 1.8);
    ExpectSameClouds(kept, {{0, 0, 0.1501f}, {1, 1, 1.8f}, {5, 5, 1.0f}});
}

TEST(Filters, VoxelFilterMatchesNaiveMapReference) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const Cloud points = test::RandomCloud(5000, -1.f, 1.f, seed);
        for (const double leaf : {0.05, 0.1, 0.37}) {
            SCOPED_TRACE(::testing::Message() << "seed " << seed << " leaf " << leaf);
            const Cloud fast = VoxelFilter(points, leaf);
            ExpectSameClouds(fast, NaiveVoxelFilter(points, leaf));
            EXPECT_LT(fast.size(), points.size());
        }
    }
}

TEST(Filters, VoxelFilterAveragesPointsOfOneVoxel) {
    const Cloud points{{0.01f, 0.01f, 0.01f}, {0.03f, 0.04f, 0.02f}, {0.02f, 0.01f, 0.03f}};
    const Cloud out = VoxelFilter(points, 0.05);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(out[0].isApprox(Eigen::Vector3f(0.02f, 0.02f, 0.02f), 1e-6f));
}

TEST(Filters, VoxelFilterOrdersVoxelsWithXFastest) {
    const Cloud points{{0.1f, 0.1f, 1.1f},
                       {0.1f, 1.1f, 0.1f},
                       {1.1f, 0.1f, 0.1f},
                       {0.1f, 0.1f, 0.1f},
                       {1.1f, 1.1f, 0.1f}};
    const Cloud out = VoxelFilter(points, 1.0);
    ExpectSameClouds(out, {{0.1f, 0.1f, 0.1f},
                           {1.1f, 0.1f, 0.1f},
                           {0.1f, 1.1f, 0.1f},
                           {1.1f, 1.1f, 0.1f},
                           {0.1f, 0.1f, 1.1f}});
}

TEST(Filters, VoxelFilterSplitsNegativeCoordinatesAndBoundaries) {
    // floor: -0.01 is in voxel -1, 0.01 in voxel 0; 0.25 lies exactly on the boundary of voxel 1.
    const Cloud points{{0.01f, 0, 0}, {-0.01f, 0, 0}, {0.25f, 0, 0}, {0.2499f, 0, 0}};
    const Cloud out = VoxelFilter(points, 0.25);
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[0], Eigen::Vector3f(-0.01f, 0, 0));
    EXPECT_NEAR(out[1].x(), (0.01f + 0.2499f) / 2.f, 1e-7f);
    EXPECT_EQ(out[2], Eigen::Vector3f(0.25f, 0, 0));
    ExpectSameClouds(VoxelFilter(test::RandomCloud(3000, -3.f, -1.f, 9), 0.2),
                     NaiveVoxelFilter(test::RandomCloud(3000, -3.f, -1.f, 9), 0.2));
}

TEST(Filters, VoxelFilterMatchesReferenceWhenCloudSpansMoreCellsThanTheKeyPacks) {
    // 2e5 m at 1 cm leaves spans 2e7 > 2^21 cells along x: the rank-key path must agree too.
    Cloud points = test::RandomCloud(2000, -0.5f, 0.5f, 4);
    for (const auto& p : test::RandomCloud(2000, -0.5f, 0.5f, 5))
        points.push_back(p + Eigen::Vector3f(1e5f, 0.f, 0.f));
    points = test::Concat(points, {{-1e5f, 0.2f, 0.1f}, {-1e5f, 0.2f, 0.1f}});
    ExpectSameClouds(VoxelFilter(points, 0.01), NaiveVoxelFilter(points, 0.01));
    ExpectSameClouds(VoxelFilter(points, 0.5), NaiveVoxelFilter(points, 0.5));
}

TEST(Filters, VoxelFilterMatchesReferenceWhenTheKeyNeedsSeveralRadixPasses) {
    // The linear voxel index over the box spans 26 bits (3 passes of 11) and, for the two far
    // corners, 60 bits (6 passes): the radix sort must keep the (z, y, x) order in every pass.
    Cloud wide = test::RandomCloud(20000, -20.f, 20.f, 6);
    for (auto& p : wide) p.z() *= 0.1f;
    ExpectSameClouds(VoxelFilter(wide, 0.05), NaiveVoxelFilter(wide, 0.05));
    Cloud corners = test::RandomCloud(3000, -0.5f, 0.5f, 7);
    corners = test::Concat(corners, {{-5e4f, -5e4f, -5e4f}, {5e4f, 5e4f, 5e4f}});
    ExpectSameClouds(VoxelFilter(corners, 0.05), NaiveVoxelFilter(corners, 0.05));
}

TEST(Filters, VoxelFilterHandlesEmptySingleAndNonFinitePoints) {
    EXPECT_TRUE(VoxelFilter({}, 0.05).empty());
    ExpectSameClouds(VoxelFilter({{1.f, -2.f, 3.f}}, 0.05), {{1.f, -2.f, 3.f}});
    const float nan = std::nanf("");
    const Cloud with_nan{{nan, 0, 0}, {0.01f, 0.01f, 0.01f}, {0, 0, INFINITY}};
    ExpectSameClouds(VoxelFilter(with_nan, 0.05), {{0.01f, 0.01f, 0.01f}});
}

TEST(Filters, RadiusOutlierRemovalMatchesBruteForce) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
        Cloud points = test::RandomCloud(1500, -2.f, 2.f, seed);
        points = test::Concat(points, test::MakeBlob({0.5f, 0.5f, 0.5f}, 500, 0.1f, seed));
        for (const auto& [radius, min_n] :
             std::vector<std::pair<double, int>>{{0.5, 30}, {0.3, 5}, {0.2, 1}, {0.1, 12}}) {
            SCOPED_TRACE(::testing::Message() << "seed " << seed << " r " << radius);
            const Cloud fast = RadiusOutlierRemoval(points, radius, min_n);
            ExpectSameClouds(fast, NaiveRadiusOutlierRemoval(points, radius, min_n));
            EXPECT_GT(fast.size(), 0u);
            EXPECT_LT(fast.size(), points.size());
        }
    }
}

TEST(Filters, RadiusOutlierRemovalCountsOnlyOtherPointsAndIncludesRadius) {
    const Cloud pair{{0, 0, 0}, {0.5f, 0, 0}};
    EXPECT_EQ(RadiusOutlierRemoval(pair, 0.5, 1).size(), 2u);  // exactly at radius: neighbour
    EXPECT_EQ(RadiusOutlierRemoval(pair, 0.49, 1).size(), 0u);
    EXPECT_EQ(RadiusOutlierRemoval(pair, 0.5, 2).size(), 0u);  // the point itself never counts
    EXPECT_EQ(RadiusOutlierRemoval({{1, 1, 1}}, 0.5, 1).size(), 0u);
    EXPECT_EQ(RadiusOutlierRemoval({{1, 1, 1}}, 0.5, 0).size(), 1u);
    EXPECT_EQ(RadiusOutlierRemoval(Cloud(3, Eigen::Vector3f(1, 1, 1)), 0.1, 2).size(), 3u);
    EXPECT_TRUE(RadiusOutlierRemoval({}, 0.5, 30).empty());
}

TEST(Filters, RadiusOutlierRemovalKeepsInputOrderAndDropsIsolatedPoint) {
    Cloud points = test::MakeBlob({0, 0, 1}, 200, 0.05f, 3);
    points.insert(points.begin() + 50, Eigen::Vector3f(3.f, 0.f, 1.f));
    const Cloud out = RadiusOutlierRemoval(points, 0.5, 30);
    Cloud expected = points;
    expected.erase(expected.begin() + 50);
    ExpectSameClouds(out, expected);
}

TEST(Filters, FilterCloudCropsTransformsAndFilters) {
    // Camera 1 m above the ground looking along world +x: x_c -> -y_w, y_c -> -z_w, z_c -> x_w.
    Eigen::Matrix3f R;
    R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    Eigen::Isometry3f T_world_camera = Eigen::Isometry3f::Identity();
    T_world_camera.linear() = R;
    T_world_camera.translation() = Eigen::Vector3f(0.f, 0.f, 1.f);
    // A person-sized blob 3 m ahead (world z ~ 1), floor points, a far point, a ceiling point
    // and one isolated point within the crops.
    Cloud camera = test::MakeBlob({0.f, 0.f, 3.f}, 3000, 0.15f, 5);
    const Cloud extra{{0.f, 0.95f, 2.f}, {0.f, 0.f, 6.f}, {0.f, -1.5f, 2.f}, {1.5f, 0.f, 1.5f}};
    camera = test::Concat(camera, extra);
    const FilterConfig config;
    const FilteredClouds out = FilterCloud(camera, T_world_camera, config);

    Cloud expected_dense;
    for (const auto& p : CropDepth(camera, config.max_depth_m))
        expected_dense.push_back(T_world_camera * p);
    expected_dense = CropHeight(expected_dense, config.min_height_m, config.max_height_m);
    ExpectSameClouds(out.dense, expected_dense);
    ExpectSameClouds(out.filtered, RadiusOutlierRemoval(VoxelFilter(out.dense, config.voxel_size_m),
                                                        config.radius_m, config.min_neighbors));
    ASSERT_FALSE(out.filtered.empty());
    for (const auto& p : out.dense) {
        EXPECT_GT(p.z(), 0.15f);
        EXPECT_LE(p.z(), 1.8f);
        EXPECT_LE(p.x(), 5.f);
    }
    const Eigen::Vector3f isolated = T_world_camera * extra[3];
    EXPECT_NE(std::find(out.dense.begin(), out.dense.end(), isolated), out.dense.end());
    for (const auto& p : out.filtered) EXPECT_GT((p - isolated).norm(), 0.3f);
    EXPECT_LT(out.filtered.size(), out.dense.size());
}

}  // namespace
}  // namespace dynobs
