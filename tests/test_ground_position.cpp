#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/core/ground_position.hpp"

namespace dynobs {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A 752x480 camera at (0, 0, 0.6) looking along world +x (the suite's rig).
PinholeCamera Camera() {
    PinholeCamera c;
    c.fx = c.fy = 420.0;
    c.cx = 376.0;
    c.cy = 240.0;
    c.width = 752;
    c.height = 480;
    c.baseline_m = 0.12;
    return c;
}

Eigen::Isometry3f CameraPose(float yaw_rad = 0.f) {
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    Eigen::Matrix3f camera_to_forward;  // camera z forward, x right, y down -> world x, -y, -z
    camera_to_forward << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    T.linear() = Eigen::AngleAxisf(yaw_rad, Eigen::Vector3f::UnitZ()) * camera_to_forward;
    T.translation() = Eigen::Vector3f(0.f, 0.f, 0.6f);
    return T;
}

/// The points of `outline` (x-y, closed polygon) a camera at the origin sees: those whose
/// outward normal faces it, sampled uniformly in bearing as a camera would, at 3 heights.
Cloud VisibleSurface(const std::vector<Eigen::Vector2f>& outline) {
    Cloud points;
    for (double bearing = -0.6; bearing <= 0.6; bearing += 0.002) {
        const Eigen::Vector2f ray(static_cast<float>(std::cos(bearing)),
                                  static_cast<float>(std::sin(bearing)));
        float nearest = 1e9f;
        for (size_t k = 0; k < outline.size(); ++k) {
            const Eigen::Vector2f a = outline[k], b = outline[(k + 1) % outline.size()];
            const Eigen::Vector2f e = b - a;
            const float den = ray.x() * e.y() - ray.y() * e.x();
            if (std::abs(den) < 1e-9f) continue;
            const float t = (a.x() * e.y() - a.y() * e.x()) / den;
            const float s = (a.x() * ray.y() - a.y() * ray.x()) / den;
            if (t > 0.f && s >= 0.f && s <= 1.f) nearest = std::min(nearest, t);
        }
        if (nearest > 1e8f) continue;
        for (const float z : {0.3f, 0.6f, 0.9f})
            points.emplace_back(nearest * ray.x(), nearest * ray.y(), z);
    }
    return points;
}

std::vector<Eigen::Vector2f> Ellipse(const Eigen::Vector2f& centre, float a, float b, float yaw) {
    std::vector<Eigen::Vector2f> outline;
    for (int k = 0; k < 180; ++k) {
        const double t = 2.0 * kPi * k / 180.0;
        const Eigen::Vector2f p(a * static_cast<float>(std::cos(t)),
                                b * static_cast<float>(std::sin(t)));
        outline.push_back(centre + Eigen::Rotation2Df(yaw) * p);
    }
    return outline;
}

std::vector<Eigen::Vector2f> Rectangle(const Eigen::Vector2f& centre, float length, float width,
                                       float yaw) {
    std::vector<Eigen::Vector2f> outline;
    for (const auto& [x, y] : {std::pair{1.f, 1.f}, {-1.f, 1.f}, {-1.f, -1.f}, {1.f, -1.f}})
        outline.push_back(centre +
                          Eigen::Rotation2Df(yaw) * Eigen::Vector2f(x * length / 2, y * width / 2));
    return outline;
}

Cluster All(const Cloud& points) {
    std::vector<int> indices(points.size());
    for (size_t i = 0; i < points.size(); ++i) indices[i] = static_cast<int>(i);
    return MakeCluster(points, indices);
}

TEST(GroundPosition, DefaultsAreValidAndBadFieldsNamed) {
    EXPECT_EQ(Validate(GroundPositionConfig{}), "");
    GroundPositionConfig c;
    c.method = "median";
    EXPECT_NE(Validate(c).find("method"), std::string::npos);
    for (const double f : {0.0, 0.6, std::nan("")}) {
        GroundPositionConfig g;
        g.silhouette_fraction = f;
        EXPECT_NE(Validate(g).find("silhouette_fraction"), std::string::npos) << f;
    }
    GroundPositionConfig m;
    m.border_margin_px = -1.0;
    EXPECT_NE(Validate(m).find("border_margin_px"), std::string::npos);
}

/// A silhouette band of 10 % of the points: nearer the grazing points than the default's 20 %,
/// which trades some of that for a steadier position on real stereo (config/README.md).
GroundPositionConfig NarrowBands() {
    GroundPositionConfig c;
    c.silhouette_fraction = 0.1;
    return c;
}

TEST(GroundPosition, APersonsTorsoIsPlacedAtItsCentreNotAtItsNearSide) {
    // The torso of the simulator's person: semi-axes 0.12 m (forward) and 0.20 m, any heading.
    for (const float yaw : {0.f, 0.7f, 1.57f, 2.4f}) {
        const Eigen::Vector2f centre(3.0f, 0.4f);
        const Cloud points = VisibleSurface(Ellipse(centre, 0.12f, 0.20f, yaw));
        const Cluster c = All(points);
        const Eigen::Vector2f at = GroundPosition(points, c, Camera(), CameraPose(), NarrowBands());
        const float centroid_error = (c.centroid.head<2>() - centre).norm();
        // Near the grazing point the depth changes fastest with the bearing: the silhouette
        // band of a finely sampled torso still lies a few centimetres in front of it.
        EXPECT_LT((at - centre).norm(), 0.65f * centroid_error) << "yaw " << yaw;
        EXPECT_LT((at - centre).norm(), 0.1f) << "yaw " << yaw;
        const Eigen::Vector2f by_default =
            GroundPosition(points, c, Camera(), CameraPose(), GroundPositionConfig{});
        EXPECT_LT((by_default - centre).norm(), 0.8f * centroid_error) << "yaw " << yaw;
        // The centroid of the near side is about pi/4 of the depth semi-axis in front.
        EXPECT_GT(centroid_error, 0.09f) << "yaw " << yaw;
    }
}

TEST(GroundPosition, ABedSeenObliquelyIsPlacedAtItsCentre) {
    // Its near end and its side are seen; the grazing points are two opposite corners. (Seen
    // straight from its end only the end is seen, and its length cannot be.)
    const Eigen::Vector2f centre(3.5f, 0.9f);
    const Cloud points = VisibleSurface(Rectangle(centre, 2.1f, 0.95f, 0.f));
    const Cluster c = All(points);
    const float centroid_error = (c.centroid.head<2>() - centre).norm();
    EXPECT_GT(centroid_error, 0.5f);
    // The band of extreme bearings on its side runs forward from the far corner.
    const Eigen::Vector2f at = GroundPosition(points, c, Camera(), CameraPose(), NarrowBands());
    EXPECT_LT((at - centre).norm(), 0.6f * centroid_error);
    const Eigen::Vector2f by_default =
        GroundPosition(points, c, Camera(), CameraPose(), GroundPositionConfig{});
    EXPECT_LT((by_default - centre).norm(), 0.8f * centroid_error);
}

TEST(GroundPosition, TheCentroidMethodAndAClusterCutByTheImageEdgeGiveTheCentroid) {
    const Eigen::Vector2f centre(3.0f, 0.4f);
    const Cloud points = VisibleSurface(Ellipse(centre, 0.12f, 0.20f, 0.f));
    const Cluster c = All(points);
    GroundPositionConfig centroid;
    centroid.method = "centroid";
    EXPECT_EQ(GroundPosition(points, c, Camera(), CameraPose(), centroid), c.centroid.head<2>());
    // Turned so that the torso's left silhouette lies just beyond the image's left edge (world
    // +y is the image's left), then back into the image.
    const float edge_yaw = -static_cast<float>(std::atan(376.0 / 420.0)) +
                           static_cast<float>(std::atan2(0.4 + 0.2, 3.0)) - 0.005f;
    EXPECT_EQ(GroundPosition(points, c, Camera(), CameraPose(edge_yaw), GroundPositionConfig{}),
              c.centroid.head<2>());
    EXPECT_NE(
        GroundPosition(points, c, Camera(), CameraPose(edge_yaw + 0.1f), GroundPositionConfig{}),
        c.centroid.head<2>());
}

TEST(GroundPosition, TinyOrEmptyClustersAndPointsBehindTheCameraGiveTheCentroid) {
    const Cloud one{{2.f, 0.f, 0.5f}};
    EXPECT_EQ(GroundPosition(one, All(one), Camera(), CameraPose(), GroundPositionConfig{}),
              Eigen::Vector2f(2.f, 0.f));
    const Cloud around{{2.f, 0.f, 0.5f}, {-0.5f, 0.1f, 0.5f}, {2.f, 0.3f, 0.5f}};
    const Cluster c = All(around);
    EXPECT_EQ(GroundPosition(around, c, Camera(), CameraPose(), GroundPositionConfig{}),
              c.centroid.head<2>());
    EXPECT_EQ(GroundPosition(around, Cluster{}, Camera(), CameraPose(), GroundPositionConfig{}),
              Eigen::Vector2f::Zero());
}

}  // namespace
}  // namespace dynobs
