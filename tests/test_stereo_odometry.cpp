/// The pose side of the stereo odometry on synthetic corners: exact where there is no noise,
/// robust to outliers, blind to what it is told to leave out, and visible when it fails.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dynobs/core/config_error.hpp"
#include "dynobs/core/stereo_odometry.hpp"

namespace dynobs {
namespace {

constexpr double kPi = 3.14159265358979323846;

PinholeCamera TestCamera() {
    PinholeCamera c;
    c.fx = c.fy = 376.0;
    c.cx = 375.5;
    c.cy = 239.5;
    c.width = 752;
    c.height = 480;
    c.baseline_m = 0.11;
    return c;
}

/// The camera of a level robot at (x, y) with heading yaw, its optical centre height_m above
/// the ground (world z up, camera x right, y down, z forward).
Eigen::Isometry3d LevelCamera(double x, double y, double yaw, double height_m) {
    Eigen::Matrix3d R_body_camera;
    R_body_camera << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_body_camera;
    T.translation() = Eigen::Vector3d(x, y, height_m);
    return T;
}

/// Random world points in front of the start pose: a room 2-12 m ahead, 0.1-2.5 m high.
std::vector<Eigen::Vector3d> WorldPoints(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(2.0, 12.0), y(-5.0, 5.0), z(0.1, 2.5);
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < n; ++i) points.emplace_back(x(rng), y(rng), z(rng));
    return points;
}

/// The features of the points seen from T_world_camera: id = point index, exact pixel and
/// disparity (points behind the camera or outside the image are not seen).
FeatureFrame See(const std::vector<Eigen::Vector3d>& world, const Eigen::Isometry3d& T_world_camera,
                 const PinholeCamera& c) {
    FeatureFrame f;
    const Eigen::Isometry3d T_cw = T_world_camera.inverse();
    for (size_t i = 0; i < world.size(); ++i) {
        const Eigen::Vector3d p = T_cw * world[i];
        if (p.z() < 0.5) continue;
        const double u = c.fx * p.x() / p.z() + c.cx, v = c.fy * p.y() / p.z() + c.cy;
        if (u < 0 || v < 0 || u >= c.width || v >= c.height) continue;
        f.features.push_back({static_cast<int>(i), static_cast<float>(u), static_cast<float>(v),
                              static_cast<float>(c.fx * c.baseline_m / p.z())});
    }
    return f;
}

/// A ground patch under the camera, in the camera frame (for the ground fit of the first frame).
Cloud GroundBelow(const Eigen::Isometry3d& T_world_camera) {
    Cloud cloud;
    const Eigen::Isometry3d T_cw = T_world_camera.inverse();
    const Eigen::Vector3d c = T_world_camera.translation();
    const Eigen::Vector3d ahead = T_world_camera.linear().col(2);
    for (double a = 1.0; a <= 6.0; a += 0.05)
        for (double b = -2.0; b <= 2.0; b += 0.05) {
            const Eigen::Vector3d side(-ahead.y(), ahead.x(), 0.0);
            const Eigen::Vector3d w = Eigen::Vector3d(c.x(), c.y(), 0.0) + a * ahead + b * side;
            cloud.push_back((T_cw * Eigen::Vector3d(w.x(), w.y(), 0.0)).cast<float>());
        }
    return cloud;
}

double AngleDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / kPi;
}

TEST(StereoOdometryConfig, DefaultsAreValidAndBadFieldsAreNamed) {
    EXPECT_EQ(Validate(OdometryConfig{}), "");
    OdometryConfig c;
    c.source = "gps";
    EXPECT_NE(Validate(c).find("source"), std::string::npos);
    c = {};
    c.min_inliers = 3;
    EXPECT_NE(Validate(c).find("min_inliers"), std::string::npos);
    c = {};
    c.features.window_px = 10;
    EXPECT_NE(Validate(c).find("features.window_px"), std::string::npos);
    c = {};
    c.max_depth_m = 0.1;
    EXPECT_THROW(StereoOdometry(c, InputHealthConfig{}), ConfigError);
}

TEST(GroundFit, RecoversHeightPitchAndRollOfATiltedCamera) {
    const double pitch = -5.0 * kPi / 180.0, roll = 2.0 * kPi / 180.0;
    Eigen::Isometry3d T = LevelCamera(0, 0, 0, 0.8);
    // Pitch about the camera's x axis (negative: the view tilts to the ground), roll about its
    // z (positive: the right side down).
    T.linear() = T.linear() * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Cloud cloud = GroundBelow(T);
    // Walls and clutter above the ground are not the plane.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2.0, 2.0), z(0.2, 2.0), d(2.0, 6.0);
    for (int i = 0; i < 3000; ++i)
        cloud.push_back((T.inverse() * Eigen::Vector3d(d(rng), u(rng), z(rng))).cast<float>());
    const GroundFit fit = FitGround(cloud, OdometryConfig{});
    ASSERT_TRUE(fit.ok);
    EXPECT_NEAR(fit.camera_height_m, 0.8, 1e-3);
    EXPECT_NEAR(fit.pitch_deg, -5.0, 0.05);
    EXPECT_NEAR(fit.roll_deg, 2.0, 0.05);
    // The fitted world frame: z up and the ground at z = 0, x along the view.
    const Eigen::Isometry3d& W = fit.T_world_camera;
    for (size_t i = 0; i < 100; ++i) EXPECT_NEAR((W * cloud[i].cast<double>()).z(), 0.0, 1e-3);
    EXPECT_NEAR(W.linear().col(2).y(), 0.0, 1e-9);  // the view has no sideways component
}

TEST(GroundFit, FailsWithoutAGround) {
    Cloud wall;
    for (double x = -2; x <= 2; x += 0.05)
        for (double y = -1; y <= 1; y += 0.05) wall.emplace_back(x, y, 3.0);
    EXPECT_FALSE(FitGround(wall, OdometryConfig{}).ok);
    EXPECT_FALSE(FitGround({}, OdometryConfig{}).ok);
}

TEST(RefinePose, ConvergesToTheTruePoseOnNoiseFreeCorners) {
    const PinholeCamera camera = TestCamera();
    const std::vector<Eigen::Vector3d> world = WorldPoints(200, 1);
    const Eigen::Isometry3d truth = LevelCamera(0.4, 0.1, 0.05, 0.6);
    const FeatureFrame seen = See(world, truth, camera);
    std::vector<Eigen::Vector3d> points;
    for (const Feature& f : seen.features) points.push_back(world[static_cast<size_t>(f.id)]);
    Eigen::Isometry3d start = truth;
    start.translation() += Eigen::Vector3d(0.05, -0.03, 0.02);
    start.linear() = start.linear() * Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitY()).toRotationMatrix();
    double rms = 1.0;
    const Eigen::Isometry3d refined =
        RefinePose(start, points, seen.features, camera, OdometryConfig{}, &rms);
    EXPECT_LT((refined.translation() - truth.translation()).norm(), 1e-6);
    EXPECT_LT(AngleDeg(refined, truth), 1e-5);
    EXPECT_LT(rms, 1e-4);
}

/// Drives a robot along a curve, seeing `world`; returns the largest position error [m].
struct DriveResult {
    double max_error_m{0.0};
    double max_angle_deg{0.0};
    int flagged{0};
    int excluded{0};
};

template <typename Corrupt>
DriveResult Drive(const std::vector<Eigen::Vector3d>& world, int frames, Corrupt corrupt,
                  const std::unordered_set<int>& moving = {}) {
    const PinholeCamera camera = TestCamera();
    StereoOdometry odometry(OdometryConfig{}, InputHealthConfig{});
    DriveResult r;
    for (int i = 0; i < frames; ++i) {
        const double t = 0.05 * i;
        // 1 m/s forward while turning at 10 deg/s.
        const double yaw = 10.0 * kPi / 180.0 * t;
        const Eigen::Isometry3d truth = LevelCamera(t, 0.02 * t * t, yaw, 0.6);
        FeatureFrame seen = See(world, truth, camera);
        corrupt(i, seen);
        OdometryStatus status;
        const Eigen::Isometry3d pose =
            odometry.Estimate(t, seen, {moving, {}}, GroundBelow(truth), camera, &status);
        r.flagged += status.flagged;
        r.excluded += status.excluded;
        r.max_error_m = std::max(r.max_error_m, (pose.translation() - truth.translation()).norm());
        r.max_angle_deg = std::max(r.max_angle_deg, AngleDeg(pose, truth));
    }
    return r;
}

TEST(StereoOdometry, FollowsACurvedDriveExactlyOnNoiseFreeCorners) {
    const DriveResult r = Drive(WorldPoints(600, 2), 60, [](int, FeatureFrame&) {});
    EXPECT_EQ(r.flagged, 0);
    EXPECT_LT(r.max_error_m, 1e-3);
    EXPECT_LT(r.max_angle_deg, 0.01);
}

TEST(StereoOdometry, RansacIgnoresThirtyPercentOfWrongMatches) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> offset(5.f, 60.f);
    std::bernoulli_distribution wrong(0.3), sign(0.5);
    const DriveResult r = Drive(WorldPoints(600, 3), 60, [&](int i, FeatureFrame& f) {
        if (i == 0) return;  // the keyframe's own corners are where they should be
        for (Feature& x : f.features)
            if (wrong(rng)) {
                x.u += sign(rng) ? offset(rng) : -offset(rng);
                x.v += sign(rng) ? offset(rng) : -offset(rng);
            }
    });
    EXPECT_EQ(r.flagged, 0);
    EXPECT_LT(r.max_error_m, 0.01);
    EXPECT_LT(r.max_angle_deg, 0.1);
}

TEST(StereoOdometry, CornersOnMovingObjectsAreLeftOut) {
    // Most corners are on an object that drives along with the robot (a crowd walking with
    // it): they agree with each other, and RANSAC alone takes them for the static world.
    std::vector<Eigen::Vector3d> world = WorldPoints(400, 4);
    const std::vector<Eigen::Vector3d> carried = WorldPoints(600, 5);
    std::unordered_set<int> moving;
    for (size_t i = 0; i < carried.size(); ++i) {
        moving.insert(static_cast<int>(world.size()));
        world.push_back(carried[i]);
    }
    const size_t first_moving = 400;
    const auto carry = [&](int i, FeatureFrame& f) {
        // The carried points move with the camera: they appear where they were at frame 0.
        if (i == 0) return;
        const PinholeCamera camera = TestCamera();
        const FeatureFrame at_start = See(world, LevelCamera(0, 0, 0, 0.6), camera);
        std::vector<Feature> kept;
        for (const Feature& x : f.features)
            if (static_cast<size_t>(x.id) < first_moving) kept.push_back(x);
        for (const Feature& x : at_start.features)
            if (static_cast<size_t>(x.id) >= first_moving) kept.push_back(x);
        f.features = kept;
    };
    const DriveResult used = Drive(world, 40, carry);
    EXPECT_GT(used.max_error_m, 0.5) << "the carried corners must matter when they are used";
    const DriveResult left_out = Drive(world, 40, carry, moving);
    EXPECT_GT(left_out.excluded, 0);
    EXPECT_LT(left_out.max_error_m, 1e-3);
    EXPECT_LT(left_out.max_angle_deg, 0.01);
}

TEST(StereoOdometry, TooFewCornersIsFlaggedAndPredictedAtConstantVelocity) {
    const PinholeCamera camera = TestCamera();
    const std::vector<Eigen::Vector3d> world = WorldPoints(600, 6);
    StereoOdometry odometry(OdometryConfig{}, InputHealthConfig{});
    OdometryStatus status;
    Eigen::Isometry3d pose;
    for (int i = 0; i < 10; ++i) {  // straight ahead at 1 m/s
        const Eigen::Isometry3d truth = LevelCamera(0.05 * i, 0, 0, 0.6);
        pose = odometry.Estimate(0.05 * i, See(world, truth, camera), {}, GroundBelow(truth),
                                 camera, &status);
        ASSERT_FALSE(status.flagged);
    }
    // A covered lens: no corners at all.
    pose = odometry.Estimate(0.5, FeatureFrame{}, {}, {}, camera, &status);
    EXPECT_TRUE(status.flagged);
    EXPECT_TRUE(status.uncertain());
    EXPECT_TRUE(status.reset);
    EXPECT_NEAR(pose.translation().x(), 0.5, 1e-6);
    // The view is back: a new keyframe was made at the prediction, so the next frame with
    // the same corners can be tracked again after one more reset.
    int flagged_after = 0;
    for (int i = 11; i < 20; ++i) {
        const Eigen::Isometry3d truth = LevelCamera(0.05 * i, 0, 0, 0.6);
        pose = odometry.Estimate(0.05 * i, See(world, truth, camera), {}, {}, camera, &status);
        flagged_after += status.flagged;
        EXPECT_NEAR((pose.translation() - truth.translation()).norm(), 0.0, 1e-3) << i;
    }
    EXPECT_LE(flagged_after, 1);
}

TEST(StereoOdometry, NoGroundMeansNoPoseYet) {
    StereoOdometry odometry(OdometryConfig{}, InputHealthConfig{});
    OdometryStatus status;
    odometry.Estimate(0.0, FeatureFrame{}, {}, {}, TestCamera(), &status);
    EXPECT_TRUE(status.initialising);
    EXPECT_TRUE(status.uncertain());
    EXPECT_FALSE(odometry.ground().ok);
}

TEST(FeaturesInBoxes, TakesTheCornersInsideAGrownBox) {
    FeatureFrame f;
    f.features = {{1, 10.f, 10.f, 0.f}, {2, 50.f, 50.f, 0.f}, {3, 103.f, 50.f, 0.f}};
    const std::vector<Box2D> boxes{{40.f, 40.f, 60.f, 20.f}};
    EXPECT_EQ(FeaturesInBoxes(f, boxes, 0.0), std::vector<int>{2});
    EXPECT_EQ(FeaturesInBoxes(f, boxes, 4.0), (std::vector<int>{2, 3}));
}

}  // namespace
}  // namespace dynobs
