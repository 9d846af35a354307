#include "dynobs/core/types.hpp"

#include <gtest/gtest.h>

namespace dynobs {
namespace {

PinholeCamera MakeCamera() { return {376.0, 376.0, 375.5, 239.5, 752, 480, 0.11}; }

TEST(PinholeCamera, ProjectsThePrincipalRayToThePrincipalPoint) {
    const auto uv = MakeCamera().Project({0.f, 0.f, 3.f});
    ASSERT_TRUE(uv.has_value());
    EXPECT_FLOAT_EQ(uv->x(), 375.5f);
    EXPECT_FLOAT_EQ(uv->y(), 239.5f);
}

TEST(PinholeCamera, RejectsPointsBehindTheCamera) {
    EXPECT_FALSE(MakeCamera().Project({0.f, 0.f, -1.f}).has_value());
    EXPECT_FALSE(MakeCamera().Project({1.f, 0.f, 0.f}).has_value());
}

TEST(PinholeCamera, DownsampledCameraSeesTheSameRays) {
    const PinholeCamera full = MakeCamera();
    const PinholeCamera half = full.Downsampled(2);
    EXPECT_EQ(half.width, 376);
    EXPECT_EQ(half.height, 240);
    const Eigen::Vector3f p(0.7f, -0.3f, 2.5f);
    const Eigen::Vector2f a = *full.Project(p), b = *half.Project(p);
    // Pixel u of the full image covers [u - 0.5, u + 0.5] in pixel-centre coordinates.
    EXPECT_NEAR((a.x() + 0.5f) / 2.f - 0.5f, b.x(), 1e-4f);
    EXPECT_NEAR((a.y() + 0.5f) / 2.f - 0.5f, b.y(), 1e-4f);
}

TEST(PinholeCamera, ContainsOnlyPixelsInsideTheImage) {
    const PinholeCamera c = MakeCamera();
    EXPECT_TRUE(c.Contains({0.f, 0.f}));
    EXPECT_TRUE(c.Contains({751.4f, 479.4f}));
    EXPECT_FALSE(c.Contains({751.6f, 10.f}));
    EXPECT_FALSE(c.Contains({10.f, -0.6f}));
}

TEST(PinholeCamera, ValidateNamesTheBadField) {
    EXPECT_EQ(Validate(MakeCamera()), "");
    PinholeCamera c = MakeCamera();
    c.fx = 0.0;
    EXPECT_NE(Validate(c).find("fx"), std::string::npos);
    c = MakeCamera();
    c.fy = std::nan("");
    EXPECT_NE(Validate(c).find("fy"), std::string::npos);
    c = MakeCamera();
    c.baseline_m = -0.1;
    EXPECT_NE(Validate(c).find("baseline_m"), std::string::npos);
    c = MakeCamera();
    c.width = 0;
    EXPECT_NE(Validate(c).find("width"), std::string::npos);
}

TEST(Box2D, ContainsIsHalfOpen) {
    const Box2D b{10.f, 20.f, 5.f, 5.f};
    EXPECT_TRUE(b.Contains({10.f, 20.f}));
    EXPECT_TRUE(b.Contains({14.9f, 24.9f}));
    EXPECT_FALSE(b.Contains({15.f, 22.f}));
    EXPECT_FALSE(b.Contains({12.f, 19.9f}));
}

TEST(Cluster, MakeClusterComputesCentroidAndBounds) {
    const Cloud points{{0.f, 0.f, 0.f}, {2.f, 0.f, 1.f}, {1.f, 3.f, 2.f}, {9.f, 9.f, 9.f}};
    const Cluster c = MakeCluster(points, {0, 1, 2});
    EXPECT_TRUE(c.centroid.isApprox(Eigen::Vector3f(1.f, 1.f, 1.f)));
    EXPECT_TRUE(c.min.isApprox(Eigen::Vector3f(0.f, 0.f, 0.f)));
    EXPECT_TRUE(c.max.isApprox(Eigen::Vector3f(2.f, 3.f, 2.f)));
}

TEST(Cluster, ClustersFromLabelsGroupsAndSkipsNoise) {
    const Cloud points{{0.f, 0.f, 0.f}, {1.f, 0.f, 0.f}, {5.f, 0.f, 0.f}, {7.f, 0.f, 0.f}};
    const auto clusters = ClustersFromLabels(points, {1, kNoise, 0, 1});
    ASSERT_EQ(clusters.size(), 2u);
    EXPECT_EQ(clusters[0].indices, std::vector<int>({2}));
    EXPECT_EQ(clusters[1].indices, std::vector<int>({0, 3}));
    EXPECT_FLOAT_EQ(clusters[1].centroid.x(), 3.5f);
}

TEST(ObjectClass, NamesMatchTheCsvVocabulary) {
    EXPECT_STREQ(ToString(ObjectClass::kStatic), "static");
    EXPECT_STREQ(ToString(ObjectClass::kDynamic), "dynamic");
    EXPECT_STREQ(ToString(ObjectClass::kUncertain), "uncertain");
    EXPECT_STREQ(ToString(ObjectClass::kPerson), "person");
    EXPECT_TRUE(IsMoving(ObjectClass::kPerson));
    EXPECT_FALSE(IsMoving(ObjectClass::kUncertain));
}

}  // namespace
}  // namespace dynobs
