#include "dynobs/core/point_cloud.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

namespace dynobs {
namespace {

/// Camera at the disparity resolution of a 752x480 sensor downsampled by 2 (fy != fx on purpose).
PinholeCamera MakeCamera() { return PinholeCamera{215.0, 220.0, 187.3, 121.6, 376, 240, 0.11}; }

/// Seeded disparity image: values in [0.5, 60] px, with ~10% invalid (0, negative or NaN).
DisparityImage MakeDisparity(int width, int height, unsigned seed) {
    DisparityImage d;
    d.width = width;
    d.height = height;
    d.values.resize(static_cast<size_t>(width * height));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> uniform(0.5f, 60.f);
    std::uniform_int_distribution<int> pick(0, 29);
    for (float& value : d.values) {
        const int k = pick(rng);
        value = k == 0 ? 0.f : k == 1 ? -1.f : k == 2 ? std::nanf("") : uniform(rng);
    }
    return d;
}

/// Naive reference: the pinhole back-projection written the textbook way, z first.
Cloud NaiveCloud(const DisparityImage& d, const PinholeCamera& c, int stride, float min_d) {
    Cloud points;
    for (int v = 0; v < d.height; v += stride) {
        for (int u = 0; u < d.width; u += stride) {
            const double disp = d.at(u, v);
            if (!(disp > min_d) || !std::isfinite(disp)) continue;
            const double z = c.fx * c.baseline_m / disp;
            points.emplace_back(static_cast<float>((u - c.cx) * z / c.fx),
                                static_cast<float>((v - c.cy) * z / c.fy), static_cast<float>(z));
        }
    }
    return points;
}

void ExpectSameClouds(const Cloud& a, const Cloud& b, float rel_tol) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i)
        ASSERT_LE((a[i] - b[i]).norm(), rel_tol * (1.f + b[i].norm())) << "point " << i;
}

TEST(PointCloud, KnownDisparityGivesKnownPoints) {
    // fx = 200, b = 0.1 m: d = 10 px -> z = 2 m, d = 40 px -> z = 0.5 m.
    const PinholeCamera cam{200.0, 100.0, 1.0, 1.0, 3, 2, 0.1};
    DisparityImage d{3, 2, {10.f, 0.f, 40.f, -2.f, 20.f, 10.f}};
    const Cloud cloud = DisparityToCloud(d, cam);
    ASSERT_EQ(cloud.size(), 4u);
    // Row-major order over valid pixels: (0,0), (2,0), (1,1), (2,1).
    EXPECT_TRUE(cloud[0].isApprox(Eigen::Vector3f(-0.01f, -0.02f, 2.f), 1e-6f));
    EXPECT_TRUE(cloud[1].isApprox(Eigen::Vector3f(0.0025f, -0.005f, 0.5f), 1e-6f));
    EXPECT_TRUE(cloud[2].isApprox(Eigen::Vector3f(0.f, 0.f, 1.f), 1e-6f));  // principal point
    EXPECT_TRUE(cloud[3].isApprox(Eigen::Vector3f(0.01f, 0.f, 2.f), 1e-6f));
}

TEST(PointCloud, MatchesTheNaiveReferenceForEveryStride) {
    const PinholeCamera cam = MakeCamera();
    const DisparityImage d = MakeDisparity(cam.width, cam.height, 11u);
    for (const int stride : {1, 2, 3, 7}) {
        SCOPED_TRACE(stride);
        ExpectSameClouds(DisparityToCloud(d, cam, stride), NaiveCloud(d, cam, stride, 0.f), 1e-5f);
    }
}

TEST(PointCloud, FillingTheLastFramesCloudGivesTheFreshResultInTheSameBuffer) {
    const PinholeCamera cam = MakeCamera();
    const DisparityImage first = MakeDisparity(cam.width, cam.height, 11u);
    const DisparityImage second = MakeDisparity(cam.width, cam.height, 12u);
    Cloud points;
    DisparityToCloud(first, cam, points);
    EXPECT_EQ(points, DisparityToCloud(first, cam));
    const Eigen::Vector3f* buffer = points.data();
    for (const int stride : {1, 3}) {
        SCOPED_TRACE(stride);
        DisparityToCloud(second, cam, points, stride, 5.f);
        EXPECT_EQ(points, DisparityToCloud(second, cam, stride, 5.f));
        EXPECT_EQ(points.data(), buffer);  // no new allocation
    }
}

TEST(PointCloud, StrideSamplesEveryStrideThPixelInBothDirections) {
    const PinholeCamera cam{100.0, 100.0, 4.5, 3.5, 10, 8, 0.1};
    DisparityImage d{10, 8, std::vector<float>(80, 5.f)};
    EXPECT_EQ(DisparityToCloud(d, cam, 1).size(), 80u);
    EXPECT_EQ(DisparityToCloud(d, cam, 2).size(), 5u * 4u);
    EXPECT_EQ(DisparityToCloud(d, cam, 3).size(), 4u * 3u);  // u in {0,3,6,9}, v in {0,3,6}
    const Cloud strided = DisparityToCloud(d, cam, 3);
    // Second point is pixel (3, 0), the fifth is (0, 3).
    const auto uv1 = cam.Project(strided[1]);
    const auto uv4 = cam.Project(strided[4]);
    ASSERT_TRUE(uv1 && uv4);
    EXPECT_NEAR(uv1->x(), 3.f, 1e-4f);
    EXPECT_NEAR(uv1->y(), 0.f, 1e-4f);
    EXPECT_NEAR(uv4->x(), 0.f, 1e-4f);
    EXPECT_NEAR(uv4->y(), 3.f, 1e-4f);
}

TEST(PointCloud, MinDisparityDropsFarPointsStrictly) {
    const PinholeCamera cam{100.0, 100.0, 1.0, 0.0, 4, 1, 0.1};
    DisparityImage d{4, 1, {1.f, 2.f, 3.f, std::numeric_limits<float>::infinity()}};
    EXPECT_EQ(DisparityToCloud(d, cam, 1, 0.f).size(), 3u);  // inf would be z = 0: dropped
    const Cloud kept = DisparityToCloud(d, cam, 1, 2.f);     // d <= 2 dropped
    ASSERT_EQ(kept.size(), 1u);
    EXPECT_NEAR(kept[0].z(), 100.f * 0.1f / 3.f, 1e-6f);
    const PinholeCamera big = MakeCamera();
    const DisparityImage d2 = MakeDisparity(big.width, big.height, 13u);
    ExpectSameClouds(DisparityToCloud(d2, big, 2, 8.f), NaiveCloud(d2, big, 2, 8.f), 1e-5f);
    for (const auto& p : DisparityToCloud(d2, big, 1, 8.f))
        ASSERT_LT(p.z(), big.fx * big.baseline_m / 8.0);
}

TEST(PointCloud, EveryPointProjectsBackToItsPixel) {
    const PinholeCamera cam = MakeCamera();
    DisparityImage d{cam.width, cam.height, {}};
    d.values.assign(static_cast<size_t>(cam.width * cam.height), 0.f);
    std::mt19937 rng(21u);
    std::uniform_real_distribution<float> uniform(1.f, 50.f);
    for (float& value : d.values) value = uniform(rng);
    const Cloud cloud = DisparityToCloud(d, cam);
    ASSERT_EQ(cloud.size(), d.values.size());
    for (size_t i = 0; i < cloud.size(); ++i) {
        const auto uv = cam.Project(cloud[i]);
        ASSERT_TRUE(uv.has_value());
        ASSERT_NEAR(uv->x(), static_cast<float>(static_cast<int>(i) % cam.width), 1e-3f);
        ASSERT_NEAR(uv->y(), static_cast<float>(static_cast<int>(i) / cam.width), 1e-3f);
        ASSERT_NEAR(cloud[i].z(), cam.fx * cam.baseline_m / d.values[i], 1e-5 * cloud[i].z());
    }
}

TEST(PointCloud, AgreesWithOpenCvReprojectImageTo3D) {
    // OpenCV's Q matrix assumes fx == fy; it maps (u, v, d) to (u - cx, v - cy, f) / (d / b).
    PinholeCamera cam = MakeCamera();
    cam.fy = cam.fx;
    const DisparityImage d = MakeDisparity(cam.width, cam.height, 14u);
    const cv::Mat disp(cam.height, cam.width, CV_32F, const_cast<float*>(d.values.data()));
    cv::Matx44d q(1, 0, 0, -cam.cx, 0, 1, 0, -cam.cy, 0, 0, 0, cam.fx, 0, 0, 1.0 / cam.baseline_m,
                  0);
    cv::Mat xyz;
    cv::reprojectImageTo3D(disp, xyz, q);
    Cloud reference;
    for (int v = 0; v < cam.height; ++v) {
        for (int u = 0; u < cam.width; ++u) {
            if (!(d.at(u, v) > 0.f)) continue;
            const cv::Vec3f p = xyz.at<cv::Vec3f>(v, u);
            reference.emplace_back(p[0], p[1], p[2]);
        }
    }
    ExpectSameClouds(DisparityToCloud(d, cam), reference, 1e-5f);
}

TEST(PointCloud, CameraOfTheWrongSizeIsAProgrammerError) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const PinholeCamera cam = MakeCamera();
    const DisparityImage d = MakeDisparity(cam.width / 2, cam.height / 2, 15u);
#ifdef NDEBUG
    EXPECT_TRUE(DisparityToCloud(d, cam).empty());
    EXPECT_TRUE(DisparityToCloud(d, cam.Downsampled(2), 0).empty());
#else
    EXPECT_DEATH(DisparityToCloud(d, cam), "camera size");
    EXPECT_DEATH(DisparityToCloud(d, cam.Downsampled(2), 0), "stride");
#endif
    EXPECT_FALSE(DisparityToCloud(d, cam.Downsampled(2)).empty());
}

TEST(PointCloud, EmptyDisparityGivesAnEmptyCloud) {
    EXPECT_TRUE(DisparityToCloud(DisparityImage{}, PinholeCamera{}).empty());
    EXPECT_TRUE(TransformCloud({}, Eigen::Isometry3f::Identity()).empty());
}

TEST(PointCloud, TransformCloudAppliesRotationThenTranslation) {
    // Camera looking along world +x, mounted 1 m high: camera z -> world x, camera x -> world -y,
    // camera y (down) -> world -z.
    Eigen::Matrix3f R;
    R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    Eigen::Isometry3f T_world_camera = Eigen::Isometry3f::Identity();
    T_world_camera.linear() = R;
    T_world_camera.translation() = Eigen::Vector3f(0.5f, 0.f, 1.f);
    const Cloud camera_points{{0.f, 0.f, 2.f}, {1.f, 0.f, 0.f}, {0.f, 1.f, 0.f}, {1.f, 2.f, 3.f}};
    const Cloud world = TransformCloud(camera_points, T_world_camera);
    ASSERT_EQ(world.size(), 4u);
    EXPECT_TRUE(world[0].isApprox(Eigen::Vector3f(2.5f, 0.f, 1.f)));
    EXPECT_TRUE(world[1].isApprox(Eigen::Vector3f(0.5f, -1.f, 1.f)));
    EXPECT_TRUE(world[2].isApprox(Eigen::Vector3f(0.5f, 0.f, 0.f)));
    EXPECT_TRUE(world[3].isApprox(Eigen::Vector3f(3.5f, -1.f, -1.f)));
}

TEST(PointCloud, TransformCloudMatchesEigenAndInvertsExactly) {
    std::mt19937 rng(31u);
    std::uniform_real_distribution<float> uniform(-5.f, 5.f);
    Cloud points(500);
    for (auto& p : points) p = Eigen::Vector3f(uniform(rng), uniform(rng), uniform(rng));
    const Eigen::Isometry3f T =
        Eigen::Translation3f(1.f, -2.f, 0.3f) *
        Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1.f, 2.f, -0.5f).normalized());
    const Cloud moved = TransformCloud(points, T);
    const Cloud back = TransformCloud(moved, T.inverse());
    ASSERT_EQ(moved.size(), points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        ASSERT_LE((moved[i] - T * points[i]).norm(), 1e-5f);
        ASSERT_LE((back[i] - points[i]).norm(), 1e-5f);
        // The rotation part keeps lengths.
        ASSERT_NEAR((moved[i] - T.translation()).norm(), points[i].norm(), 1e-4f);
    }
}

}  // namespace
}  // namespace dynobs
