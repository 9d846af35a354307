#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "dynobs/sim/procedural.hpp"
#include "dynobs/sim/ray_hits.hpp"
#include "dynobs/sim/renderer.hpp"
#include "dynobs/sim/scene.hpp"
#include "dynobs/sim/world.hpp"

namespace dynobs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A small, fast scene: 376x240, camera standing at the origin looking along +x, floor only.
Scene SmallScene() {
    Scene s;
    s.rig.width = 376;
    s.rig.height = 240;
    s.duration_s = 2.0;
    return s;
}

/// A person (or a rigid person-sized box) walking along +y, 3 m in front of a standing camera.
Scene CrossingScene(AgentKind kind) {
    Scene s = SmallScene();
    s.boxes.push_back({{6.0, -6.0, 0.0}, {6.2, 6.0, 3.0}, Texture{0.5, 0.5, 0.02, 3, 9}});
    Agent a;
    a.kind = kind;
    a.path = Path{{{3.0, -1.5}, {3.0, 1.5}}, 1.2, 0.0};
    a.footprint_m = {0.4, 0.5};
    a.height_m = 1.75;
    s.agents.push_back(a);
    return s;
}

cv::Mat MaskOf(const RenderedFrame& f, int id) { return f.instance == (id + 1); }

/// IoU of two masks after moving the second so that the centroids coincide (pure translation).
double AlignedIoU(const cv::Mat& a, const cv::Mat& b) {
    const cv::Moments ma = cv::moments(a, true), mb = cv::moments(b, true);
    const double dx = ma.m10 / ma.m00 - mb.m10 / mb.m00, dy = ma.m01 / ma.m00 - mb.m01 / mb.m00;
    cv::Mat shifted;
    const cv::Mat T = (cv::Mat_<double>(2, 3) << 1, 0, std::round(dx), 0, 1, std::round(dy));
    cv::warpAffine(b, shifted, T, b.size(), cv::INTER_NEAREST);
    return double(cv::countNonZero(a & shifted)) / cv::countNonZero(a | shifted);
}

TEST(Sim, RigDefaultsAreThePaperCamera) {
    const StereoRig rig;
    EXPECT_EQ(rig.width, 752);
    EXPECT_EQ(rig.height, 480);
    EXPECT_DOUBLE_EQ(rig.hfov_deg, 90.0);
    EXPECT_DOUBLE_EQ(rig.baseline_m, 0.11);
    EXPECT_DOUBLE_EQ(rig.frame_rate_hz, 20.0);
    const PinholeCamera cam = rig.LeftCamera();
    EXPECT_NEAR(cam.fx, 376.0, 1e-9);
    EXPECT_NEAR(cam.fy, 376.0, 1e-9);
    EXPECT_DOUBLE_EQ(cam.cx, 375.5);
    EXPECT_DOUBLE_EQ(cam.cy, 239.5);
    EXPECT_DOUBLE_EQ(cam.baseline_m, 0.11);
    EXPECT_EQ(Validate(rig), "");
    EXPECT_EQ(Validate(cam), "");
}

TEST(Sim, SceneDefaultsAreValidAndDocumented) {
    const CameraTrajectory cam;
    EXPECT_DOUBLE_EQ(cam.height_m, 0.6);
    EXPECT_DOUBLE_EQ(cam.tilt_deg, 5.0);
    EXPECT_TRUE(cam.yaw_follows_path);
    EXPECT_EQ(cam.path.waypoints.size(), 1u);  // standing still
    const Agent person;
    EXPECT_EQ(person.kind, AgentKind::kPerson);
    EXPECT_DOUBLE_EQ(person.height_m, 1.75);
    EXPECT_DOUBLE_EQ(person.stride_m, 1.4);
    EXPECT_DOUBLE_EQ(person.path.speed_mps, 1.2);
    EXPECT_DOUBLE_EQ(person.path.start_delay_s, 0.0);
    const Texture t;
    EXPECT_DOUBLE_EQ(t.albedo, 0.5);
    EXPECT_DOUBLE_EQ(t.contrast, 0.5);
    EXPECT_DOUBLE_EQ(t.cell_m, 0.02);  // 2 cm: inside the 1-5 cm band SGM needs
    EXPECT_EQ(t.octaves, 3);
    const Scene scene;
    EXPECT_DOUBLE_EQ(scene.duration_s, 8.0);
    EXPECT_EQ(scene.num_frames(), 160);
    EXPECT_EQ(Validate(scene), "");
    const RenderConfig rc;
    EXPECT_EQ(rc.num_threads, 2);
    EXPECT_DOUBLE_EQ(rc.noise_sigma, 2.0);
    EXPECT_DOUBLE_EQ(rc.ambient, 0.35);
    EXPECT_DOUBLE_EQ(rc.gain, 235.0);
    EXPECT_DOUBLE_EQ(rc.sky_grey, 190.0);
    EXPECT_EQ(Validate(rc), "");
    EXPECT_EQ(Validate(DemoScene()), "");
    EXPECT_EQ(Validate(EndToEndScene()), "");
    EXPECT_STREQ(ToString(AgentKind::kObject), "object");
}

TEST(Sim, FramesAndImageSidesAreBoundedWithTheRangeInTheMessage) {
    Scene s = CrossingScene(AgentKind::kPerson);
    s.duration_s = 1e300;  // once overflowed lround into a single frame
    EXPECT_EQ(Validate(s),
              "duration_s must be in (0, 5000] s at rig.frame_rate_hz 20 (at most 100000 frames)");
    EXPECT_EQ(s.num_frames(), kMaxFrames);
    s.duration_s = kMaxFrames / s.rig.frame_rate_hz;  // the bound itself renders
    EXPECT_EQ(Validate(s), "");
    EXPECT_EQ(s.num_frames(), kMaxFrames);
    s.rig.frame_rate_hz = 1e9;
    EXPECT_EQ(Validate(s), "rig.frame_rate_hz must be in (0, 1000] Hz");
    s.rig.frame_rate_hz = 20.0;
    s.rig.width = 2000000000;
    EXPECT_EQ(Validate(s), "rig.width must be in [16, 8192] pixels");
}

TEST(Sim, ValidateNamesEachBadSceneField) {
    Scene base = CrossingScene(AgentKind::kPerson);
    const std::vector<std::pair<std::string, std::function<void(Scene&)>>> cases = {
        {"rig.width", [](Scene& s) { s.rig.width = 0; }},
        {"rig.width", [](Scene& s) { s.rig.width = 2000000000; }},
        {"rig.height", [](Scene& s) { s.rig.height = kMaxImageSide + 1; }},
        {"rig.frame_rate_hz", [](Scene& s) { s.rig.frame_rate_hz = 1e9; }},
        {"duration_s", [](Scene& s) { s.duration_s = 1e6; }},
        {"duration_s", [](Scene& s) { s.duration_s = 1e300; }},
        {"rig.hfov_deg", [](Scene& s) { s.rig.hfov_deg = 180.0; }},
        {"rig.baseline_m", [](Scene& s) { s.rig.baseline_m = 0.0; }},
        {"rig.frame_rate_hz", [](Scene& s) { s.rig.frame_rate_hz = -1.0; }},
        {"camera.path.waypoints", [](Scene& s) { s.camera.path.waypoints.clear(); }},
        {"camera.path.speed_mps", [](Scene& s) { s.camera.path.speed_mps = 0.0; }},
        {"camera.path.start_delay_s", [](Scene& s) { s.camera.path.start_delay_s = -1.0; }},
        {"camera.height_m", [](Scene& s) { s.camera.height_m = 0.0; }},
        {"camera.tilt_deg", [](Scene& s) { s.camera.tilt_deg = 90.0; }},
        {"camera.yaw_deg", [](Scene& s) { s.camera.yaw_deg = NAN; }},
        {"duration_s", [](Scene& s) { s.duration_s = 0.0; }},
        {"floor_texture.albedo", [](Scene& s) { s.floor_texture.albedo = 1.5; }},
        {"floor_texture.contrast", [](Scene& s) { s.floor_texture.contrast = -0.1; }},
        {"floor_texture.cell_m", [](Scene& s) { s.floor_texture.cell_m = 0.0; }},
        {"floor_texture.octaves", [](Scene& s) { s.floor_texture.octaves = 0; }},
        {"boxes[0].max", [](Scene& s) { s.boxes[0].max.z() = s.boxes[0].min.z(); }},
        {"boxes[0].min", [](Scene& s) { s.boxes[0].min.x() = INFINITY; }},
        {"boxes[0].texture.albedo", [](Scene& s) { s.boxes[0].texture.albedo = NAN; }},
        {"agents[0].path.waypoints", [](Scene& s) { s.agents[0].path.waypoints[0].x() = NAN; }},
        {"agents[0].height_m", [](Scene& s) { s.agents[0].height_m = 0.0; }},
        {"agents[0].stride_m", [](Scene& s) { s.agents[0].stride_m = 0.0; }},
        {"agents[0].footprint_m", [](Scene& s) { s.agents[0].footprint_m.x() = 0.0; }},
        {"agents[0].texture.octaves", [](Scene& s) { s.agents[0].texture.octaves = 9; }},
        {"agents[0].legs_texture.cell_m", [](Scene& s) { s.agents[0].legs_texture.cell_m = -1; }},
        {"agents[0].skin_texture.albedo", [](Scene& s) { s.agents[0].skin_texture.albedo = 2; }},
    };
    for (const auto& [field, mutate] : cases) {
        Scene s = base;
        mutate(s);
        EXPECT_EQ(Validate(s).rfind(field, 0), 0u) << field << " -> " << Validate(s);
    }
    const std::vector<std::pair<std::string, std::function<void(RenderConfig&)>>> render = {
        {"num_threads", [](RenderConfig& c) { c.num_threads = 0; }},
        {"noise_sigma", [](RenderConfig& c) { c.noise_sigma = -1.0; }},
        {"ambient", [](RenderConfig& c) { c.ambient = 1.5; }},
        {"gain", [](RenderConfig& c) { c.gain = 0.0; }},
        {"sky_grey", [](RenderConfig& c) { c.sky_grey = 300.0; }},
        {"light_dir_world", [](RenderConfig& c) { c.light_dir_world.setZero(); }},
    };
    for (const auto& [field, mutate] : render) {
        RenderConfig c;
        mutate(c);
        EXPECT_EQ(Validate(c).rfind(field, 0), 0u) << field << " -> " << Validate(c);
    }
}

TEST(Sim, PathIsPiecewiseLinearWithDelayAndHold) {
    const Path path{{{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}}, 1.0, 0.5};
    PathSample s = SamplePath(path, 0.2);  // waiting
    EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(0, 0)));
    EXPECT_EQ(s.velocity, Eigen::Vector2d::Zero());
    s = SamplePath(path, 1.5);
    EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(1, 0)));
    EXPECT_TRUE(s.velocity.isApprox(Eigen::Vector2d(1, 0)));
    EXPECT_NEAR(s.yaw_rad, 0.0, 1e-12);
    s = SamplePath(path, 3.5);
    EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(2, 1)));
    EXPECT_TRUE(s.velocity.isApprox(Eigen::Vector2d(0, 1)));
    EXPECT_NEAR(s.yaw_rad, kPi / 2, 1e-12);
    EXPECT_NEAR(s.distance_m, 3.0, 1e-12);
    s = SamplePath(path, 10.0);  // arrived: stands still, keeps the last heading
    EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(2, 2)));
    EXPECT_EQ(s.velocity, Eigen::Vector2d::Zero());
    EXPECT_NEAR(s.distance_m, 4.0, 1e-12);
    EXPECT_NEAR(s.yaw_rad, kPi / 2, 1e-12);
}

TEST(Sim, VelocitiesEqualFiniteDifferencesOfPositions) {
    int checked = 0;
    for (const Scene& scene : {DemoScene(), EndToEndScene()}) {
        const double dt = 1e-4;
        for (int i = 0; i < scene.num_frames(); ++i) {
            const double t = i / scene.rig.frame_rate_hz;
            const SceneState a = EvaluateScene(scene, t - dt), b = EvaluateScene(scene, t + dt);
            const SceneState now = EvaluateScene(scene, t);
            for (size_t k = 0; k < now.agents.size(); ++k) {
                if (!a.agents[k].velocity.isApprox(b.agents[k].velocity)) continue;  // a corner
                const Eigen::Vector2d fd =
                    (b.agents[k].position - a.agents[k].position).head<2>() / (2 * dt);
                EXPECT_NEAR((fd - now.agents[k].velocity).norm(), 0.0, 1e-6) << "t " << t;
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 200);
    // The rendered ground truth of the end-to-end object: exactly (0, 1) m/s between frames.
    const Simulator sim(EndToEndScene(), 1);
    const RenderedFrame f0 = sim.Render(10), f1 = sim.Render(11);
    const Eigen::Vector2d fd = (f1.agents[0].position - f0.agents[0].position).head<2>() * 20.0;
    EXPECT_NEAR((fd - Eigen::Vector2d(0.0, 1.0)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((f0.agents[0].velocity - Eigen::Vector2d(0.0, 1.0)).norm(), 0.0, 1e-12);
}

TEST(Sim, CameraPoseIsAtHeightWithDownwardTilt) {
    CameraTrajectory c;
    c.path = Path{{{1.0, 2.0}, {1.0, 5.0}}, 0.5, 0.0};  // drives along +y
    const Eigen::Isometry3d T = CameraPose(c, 2.0);
    EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(1.0, 3.0, 0.6)));
    const double tilt = 5.0 * kPi / 180.0;
    EXPECT_TRUE(T.linear().col(2).isApprox(Eigen::Vector3d(0, std::cos(tilt), -std::sin(tilt))));
    EXPECT_NEAR(T.linear().col(0).z(), 0.0, 1e-12);  // image rows stay level
    EXPECT_LT(T.linear().col(1).z(), -0.99);         // camera y points down
    EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
    c.yaw_follows_path = false;
    c.yaw_deg = 180.0;
    EXPECT_LT(CameraPose(c, 2.0).linear().col(2).x(), -0.99);
}

TEST(Sim, RenderIsDeterministicForASeedAndAnyThreadCount) {
    const Scene scene = CrossingScene(AgentKind::kPerson);
    RenderConfig one_thread;
    one_thread.num_threads = 1;
    const RenderedFrame a = Simulator(scene, 5).Render(3), b = Simulator(scene, 5).Render(3);
    const RenderedFrame c = Simulator(scene, 5, one_thread).Render(3);
    const RenderedFrame d = Simulator(scene, 6).Render(3);
    for (const RenderedFrame* f : {&b, &c}) {
        EXPECT_EQ(cv::norm(a.left, f->left, cv::NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(a.right, f->right, cv::NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(a.depth, f->depth, cv::NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(a.instance, f->instance, cv::NORM_INF), 0.0);
        EXPECT_EQ(a.agents[0].visible_fraction, f->agents[0].visible_fraction);
    }
    EXPECT_GT(cv::countNonZero(a.left != d.left), a.left.total() / 2);  // other noise, textures
    EXPECT_EQ(cv::norm(a.depth, d.depth, cv::NORM_INF), 0.0);           // same geometry
}

TEST(Sim, SensorNoiseHasTheConfiguredSigma) {
    RenderConfig clean;
    clean.noise_sigma = 0.0;
    const Scene scene = SmallScene();
    cv::Mat noisy, ideal, diff;
    Simulator(scene, 3).Render(0).left.convertTo(noisy, CV_32F);
    Simulator(scene, 3, clean).Render(0).left.convertTo(ideal, CV_32F);
    cv::Scalar mean, stddev;
    cv::meanStdDev(noisy - ideal, mean, stddev, (ideal > 5) & (ideal < 250));
    EXPECT_NEAR(mean[0], 0.0, 0.05);
    EXPECT_NEAR(stddev[0], 2.0, 0.1);  // (+ a little rounding noise)
    const cv::Mat frame0 = Simulator(scene, 3).Render(0).left;
    EXPECT_GT(cv::countNonZero(Simulator(scene, 3).Render(1).left != frame0), 0);  // per frame
}

TEST(Sim, FloorDepthMatchesCameraHeightAndTilt) {
    const Scene scene = SmallScene();
    const PinholeCamera cam = scene.rig.LeftCamera();
    const RenderedFrame f = Simulator(scene, 1).Render(0);
    const double tilt = 5.0 * kPi / 180.0;
    int floor_rows = 0;
    for (int v = 0; v < cam.height; ++v) {
        const double b = (v - cam.cy) / cam.fy;
        const double down = std::sin(tilt) + b * std::cos(tilt);  // -z of the ray per unit depth
        for (const int u : {0, 100, 300}) {
            const float z = f.depth.at<float>(v, u);
            if (down <= 0.0) {
                EXPECT_EQ(z, 0.f) << "sky above the horizon, v " << v;
            } else {
                EXPECT_NEAR(z, 0.6 / down, 1e-5 * 0.6 / down) << "v " << v;
                ++floor_rows;
            }
        }
    }
    EXPECT_GT(floor_rows, 3 * 100);
    EXPECT_EQ(cv::countNonZero(f.instance), 0);
}

TEST(Sim, BoxFaceDepthMatchesGeometry) {
    Scene scene = SmallScene();
    scene.camera.tilt_deg = 0.0;
    scene.boxes.push_back({{3.0, -0.5, 0.0}, {3.6, 0.5, 1.2}, Texture{}});
    const PinholeCamera cam = scene.rig.LeftCamera();
    const RenderedFrame f = Simulator(scene, 1).Render(0);
    // Front face x = 3 m faces the camera: every pixel on it has depth 3.
    for (int v = 90; v < 150; ++v)  // the face spans u 156..219, v 82..157
        for (int u = 160; u < 215; ++u) EXPECT_NEAR(f.depth.at<float>(v, u), 3.0f, 1e-5f);
    // The top edge 0.6 m above the optical centre: fy * 0.6 / 3 px above cy.
    const int top = static_cast<int>(std::ceil(cam.cy - cam.fy * 0.6 / 3.0));
    EXPECT_NEAR(f.depth.at<float>(top + 1, 188), 3.0f, 1e-5f);
    EXPECT_EQ(f.depth.at<float>(top - 2, 188), 0.f);  // sky above it
}

TEST(Sim, StereoPairAgreesWithDepthUnderSgbm) {
    const Simulator sim(EndToEndScene(), 11);
    const PinholeCamera cam = sim.camera();
    const auto sgbm = cv::StereoSGBM::create(0, 64, 5, 8 * 25, 32 * 25, 1, 0, 10, 100, 2);
    for (const int frame : {0, 40}) {
        const RenderedFrame f = sim.Render(frame);
        cv::Mat disp16;
        sgbm->compute(f.left, f.right, disp16);
        int textured = 0, valid = 0, good = 0;
        for (int v = 0; v < cam.height; ++v)
            for (int u = 64; u < cam.width; ++u) {
                const float z = f.depth.at<float>(v, u);
                if (z <= 0.f) continue;  // sky: no texture
                ++textured;
                const float d = disp16.at<std::int16_t>(v, u) / 16.f;
                if (d <= 0.f) continue;
                ++valid;
                good += std::abs(d - cam.fx * cam.baseline_m / z) <= 1.0;
            }
        std::printf("frame %d: %d textured, %.3f valid, %.3f of them within 1 px\n", frame,
                    textured, double(valid) / textured, double(good) / valid);
        EXPECT_GT(valid, 0.8 * textured) << "frame " << frame;
        EXPECT_GE(good, 0.95 * valid) << "frame " << frame;  // issue 3: >= 95 % within 1 px
    }
}

TEST(Sim, AgentPositionLiesInsideItsInstanceMask) {
    Scene scene = DemoScene();
    scene.rig.width = 376;
    scene.rig.height = 240;
    const Simulator sim(scene, 2);
    const PinholeCamera cam = sim.camera();
    int checked = 0;
    for (int i = 0; i < sim.num_frames(); i += 8) {
        const RenderedFrame f = sim.Render(i);
        for (const AgentState& a : f.agents) {
            const auto uv = cam.Project((f.T_world_camera.inverse() * a.position).cast<float>());
            EXPECT_EQ(a.in_fov, uv && cam.Contains(*uv));
            if (!a.in_fov || a.visible_fraction <= 0.5) continue;
            const int u = int(std::lround(uv->x())), v = int(std::lround(uv->y()));
            EXPECT_EQ(f.instance.at<std::uint16_t>(v, u), a.id + 1) << "frame " << i;
            ++checked;
        }
    }
    EXPECT_GE(checked, 8);
}

TEST(Sim, PersonLimbsChangeTheMaskShapeButARigidBoxDoesNot) {
    double person_iou = 0.0, box_iou = 0.0;
    const int pairs = 4;
    for (const AgentKind kind : {AgentKind::kPerson, AgentKind::kObject}) {
        const Simulator sim(CrossingScene(kind), 4);
        for (int k = 0; k < pairs; ++k) {  // a quarter gait cycle (0.35 m) apart: 6 frames
            const double iou =
                AlignedIoU(MaskOf(sim.Render(5 + 3 * k), 0), MaskOf(sim.Render(11 + 3 * k), 0));
            (kind == AgentKind::kPerson ? person_iou : box_iou) += iou / pairs;
        }
    }
    std::printf("aligned IoU a quarter gait cycle apart: person %.3f, rigid box %.3f\n", person_iou,
                box_iou);
    EXPECT_LT(person_iou, 0.7);
    EXPECT_GT(box_iou, 0.85);  // perspective alone shows a little more of one side face
}

TEST(Sim, VisibleFractionMatchesAnUnoccludedRender) {
    Scene occluded = CrossingScene(AgentKind::kPerson);
    occluded.boxes.push_back({{2.0, -0.6, 0.0}, {2.3, -0.1, 1.0}, Texture{}});  // hides the legs
    const Scene clear = CrossingScene(AgentKind::kPerson);
    for (const int frame : {8, 12, 16}) {
        const RenderedFrame with = Simulator(occluded, 1).Render(frame);
        const RenderedFrame without = Simulator(clear, 1).Render(frame);
        const double expected =
            double(cv::countNonZero(MaskOf(with, 0))) / cv::countNonZero(MaskOf(without, 0));
        EXPECT_NEAR(with.agents[0].visible_fraction, expected, 0.01) << "frame " << frame;
        EXPECT_NEAR(without.agents[0].visible_fraction, 1.0, 0.01);
        EXPECT_LT(with.agents[0].visible_fraction, 0.9);
    }
}

TEST(Sim, EndToEndSceneKeepsTheObjectInRangeAndView) {
    const Scene scene = EndToEndScene();
    EXPECT_EQ(scene.num_frames(), 80);
    ASSERT_EQ(scene.agents.size(), 1u);
    for (int i = 0; i < scene.num_frames(); ++i) {
        const SceneState s = EvaluateScene(scene, i / 20.0);
        const Eigen::Vector3d p_camera = s.T_world_camera.inverse() * s.agents[0].position;
        EXPECT_GE(p_camera.norm(), 2.0);
        EXPECT_LE(p_camera.norm(), 4.0);
        EXPECT_LT(std::abs(p_camera.x()) + 0.35, p_camera.z());  // whole box inside the 90 deg
        EXPECT_EQ(s.agents[0].velocity, Eigen::Vector2d(0.0, 1.0));
    }
    EXPECT_GT(
        (CameraPose(scene.camera, 4.0).translation() - CameraPose(scene.camera, 0.0).translation())
            .norm(),
        0.9);
    const RenderedFrame f = Simulator(scene, 1).Render(79);
    EXPECT_TRUE(f.agents[0].in_fov);
    EXPECT_GT(f.agents[0].visible_fraction, 0.9);
}

TEST(Sim, DemoScenePutsPersonAndBoxWhereTheBriefSays) {
    const Scene scene = DemoScene();
    EXPECT_EQ(scene.num_frames(), 160);
    EXPECT_DOUBLE_EQ(scene.camera.path.speed_mps, 0.3);
    ASSERT_EQ(scene.agents.size(), 1u);
    EXPECT_EQ(scene.agents[0].kind, AgentKind::kPerson);
    const SceneState mid = EvaluateScene(scene, 3.5);  // the person crosses the optical axis
    const Eigen::Vector3d p = mid.T_world_camera.inverse() * mid.agents[0].position;
    EXPECT_GT(p.z(), 2.5);
    EXPECT_LT(p.z(), 4.0);
    EXPECT_NEAR(mid.agents[0].velocity.norm(), 1.2, 1e-12);
    int small_boxes = 0;
    for (const StaticBox& b : scene.boxes) {
        const Eigen::Vector3d size = b.max - b.min;
        if (size.maxCoeff() > 1.0) continue;  // walls, ceiling, pillars
        ++small_boxes;
        EXPECT_TRUE(size.isApprox(Eigen::Vector3d(0.6, 0.6, 0.8)));
        EXPECT_NEAR(0.5 * (b.min + b.max).head<2>().norm(), 3.0, 0.3);
    }
    EXPECT_EQ(small_boxes, 1);
}

/// Reference: march along the ray and return the first t where `inside` holds.
float MarchedHit(const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                 const std::function<bool(const Eigen::Vector3f&)>& inside) {
    for (float t = 0.02f; t < 10.f; t += 5e-4f)
        if (inside(o + t * d)) return t;
    return kNoHit;
}

TEST(Sim, RayHitsMatchARayMarchingReference) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    const Eigen::Vector3f h(0.3f, 0.5f, 0.2f);
    const float r = 0.25f, hl = 0.4f;
    using Inside = std::function<bool(const Eigen::Vector3f&)>;
    using Hit = std::function<float(const Eigen::Vector3f&, const Eigen::Vector3f&)>;
    const std::vector<std::pair<Inside, Hit>> shapes = {
        {[&](const Eigen::Vector3f& p) { return (p.cwiseAbs() - h).maxCoeff() <= 0.f; },
         [&](const Eigen::Vector3f& o, const Eigen::Vector3f& d) {
             return HitBox(-h - o, h - o, SafeInverse(d), 0.02f);
         }},
        {[&](const Eigen::Vector3f& p) { return p.norm() <= r; },
         [&](const Eigen::Vector3f& o, const Eigen::Vector3f& d) {
             return HitSphere(o, d, r, 0.02f);
         }},
        {[&](const Eigen::Vector3f& p) {
             return (p - Eigen::Vector3f(0, 0, std::clamp(p.z(), -hl, hl))).norm() <= r;
         },
         [&](const Eigen::Vector3f& o, const Eigen::Vector3f& d) {
             return HitCapsule(o, d, r, hl, 0.02f);
         }},
        {[&](const Eigen::Vector3f& p) { return p.head<2>().norm() <= r && std::abs(p.z()) <= hl; },
         [&](const Eigen::Vector3f& o, const Eigen::Vector3f& d) {
             return HitCylinder(o, d, r, hl, 0.02f);
         }},
    };
    for (const auto& [inside, hit] : shapes) {
        int hits = 0, disagree = 0;
        for (int i = 0; i < 300; ++i) {
            const Eigen::Vector3f o = 2.f * Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized();
            const Eigen::Vector3f target = 0.6f * Eigen::Vector3f(u(rng), u(rng), u(rng));
            const Eigen::Vector3f d = (target - o) * (0.5f + 0.5f * std::abs(u(rng)));
            const float fast = hit(o, d), ref = MarchedHit(o, d, inside);
            hits += fast < kNoHit;
            if ((fast < kNoHit) != (ref < kNoHit)) {
                ++disagree;  // grazing rays only
            } else if (fast < kNoHit) {
                EXPECT_NEAR(fast, ref, 1e-3f);
            }
        }
        EXPECT_GT(hits, 40);
        EXPECT_LE(disagree, 3);
    }
}

TEST(Sim, BoxScreenBoundsContainEveryVisiblePointOfTheBox) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    PinholeCamera cam = SmallScene().rig.LeftCamera();
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::Vector3d half(0.2 + std::abs(u(rng)), 0.1 + std::abs(u(rng)), 0.3);
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() =
            Eigen::AngleAxisd(kPi * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
                .toRotationMatrix();
        T.translation() = Eigen::Vector3d(2 * u(rng), u(rng), 1.5 * u(rng) + 1.0);
        const auto b = BoxScreenBounds(T, half, cam, 0.02);
        for (int i = 0; i < 200; ++i) {
            const Eigen::Vector3d q =
                T * half.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
            const auto uv = cam.Project(q.cast<float>());
            if (q.z() < 0.02 || !uv || !cam.Contains(*uv)) continue;
            ASSERT_TRUE(b.has_value()) << trial;
            EXPECT_GE(uv->x(), b->u0);
            EXPECT_LE(uv->x(), b->u1);
            EXPECT_GE(uv->y(), b->v0);
            EXPECT_LE(uv->y(), b->v1);
            EXPECT_GE(q.z(), b->z_min - 1e-6);
        }
    }
}

TEST(Sim, TextureHasCentimetreContrastAndFadesWithDistance) {
    const TextureParams tp = PrepareTexture(Texture{}, 99);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-5.f, 5.f);
    double sum = 0, sum2 = 0, far_dev = 0, step = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const float s = u(rng), t = u(rng);
        const double near = Reflectance(tp, s, t, 0, 0.001f);
        sum += near, sum2 += near * near;
        step += std::abs(near - Reflectance(tp, s + 0.02f, t, 0, 0.001f));  // 2 cm apart
        far_dev = std::max(far_dev, std::abs(Reflectance(tp, s, t, 0, 1.0f) - 0.5));
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, 0.5, 0.02);
    EXPECT_NEAR(sd, 0.25, 0.04);  // contrast 0.5 -> standard deviation 0.25
    EXPECT_GT(step / n, 0.12);    // strong change within 2 cm: texture SGM can match
    EXPECT_LT(far_dev, 1e-6);     // 1 m pixels: all octaves faded, no aliasing
    EXPECT_NE(Reflectance(tp, 1.f, 1.f, 0, 1e-3f), Reflectance(tp, 1.f, 1.f, 1, 1e-3f));
    double g = 0, g2 = 0;
    for (std::uint32_t k = 0; k < 100000; ++k) g += Gaussian(k), g2 += Gaussian(k) * Gaussian(k);
    EXPECT_NEAR(g / 1e5, 0.0, 0.01);
    EXPECT_NEAR(std::sqrt(g2 / 1e5), 1.0, 0.01);
}

TEST(SimWorld, WallDoorwayLeavesAGapWithALintel) {
    WallSpec wall;
    wall.from = {0.0, 2.0};
    wall.to = {6.0, 2.0};
    wall.doorways = {Doorway{3.0, 1.0, 2.0}};
    EXPECT_EQ(Validate(wall), "");
    const std::vector<StaticBox> boxes = WallBoxes(wall);
    ASSERT_EQ(boxes.size(), 3u);
    for (const StaticBox& b : boxes) {
        EXPECT_EQ(Validate(b), "");
        EXPECT_DOUBLE_EQ(b.min.y(), 1.9);
        EXPECT_DOUBLE_EQ(b.max.y(), 2.1);
        const bool in_gap = b.max.x() > 2.5 + 1e-9 && b.min.x() < 3.5 - 1e-9;
        if (in_gap) {
            EXPECT_DOUBLE_EQ(b.min.z(), 2.0);  // only the lintel spans the gap
        }
    }
    wall.doorways[0].at_m = 5.8;  // sticks out of the wall
    EXPECT_NE(Validate(wall).find("doorways"), std::string::npos);
    wall.to = {6.0, 3.0};
    EXPECT_NE(Validate(wall).find("parallel"), std::string::npos);
}

TEST(SimWorld, TableIsATopOnFourLegsAndRoomHasFourWallsAndACeiling) {
    const TableSpec table;
    EXPECT_EQ(Validate(table), "");
    const std::vector<StaticBox> t = TableBoxes(table);
    ASSERT_EQ(t.size(), 5u);
    EXPECT_DOUBLE_EQ(t[0].max.z(), 0.75);
    for (size_t i = 1; i < t.size(); ++i) EXPECT_DOUBLE_EQ(t[i].max.z(), t[0].min.z());
    const RoomSpec room;
    EXPECT_EQ(Validate(room), "");
    const std::vector<StaticBox> r = RoomBoxes(room);
    ASSERT_EQ(r.size(), 5u);
    for (const StaticBox& b : r) EXPECT_EQ(Validate(b), "");
    EXPECT_DOUBLE_EQ(r.back().min.z(), 2.8);
    EXPECT_EQ(Validate(PillarBox(PillarSpec{})), "");
}

TEST(SimWorld, GroupMembersWalkSideBySide) {
    Agent leader;
    leader.path = Path{{{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}}, 1.0, 0.0};
    const std::vector<Agent> group = GroupMembers(leader, GroupSpec{3, 0.7});
    ASSERT_EQ(group.size(), 3u);
    EXPECT_TRUE(group[1].path.waypoints[0].isApprox(Eigen::Vector2d(0.0, 0.0)));
    EXPECT_TRUE(group[0].path.waypoints[0].isApprox(Eigen::Vector2d(0.0, -0.7)));
    EXPECT_TRUE(group[2].path.waypoints[0].isApprox(Eigen::Vector2d(0.0, 0.7)));
    EXPECT_NE(group[0].texture.seed, group[2].texture.seed);
    for (const double t : {0.5, 2.0}) {  // on the first leg: side by side, same speed
        const PathSample a = SamplePath(group[0].path, t), c = SamplePath(group[2].path, t);
        EXPECT_NEAR((a.position - c.position).norm(), 1.4, 1e-9);
        EXPECT_TRUE(a.velocity.isApprox(c.velocity));
    }
}

TEST(SimWorld, StaticMapCoversBoxFacesAndTheFloorAtTheSpacing) {
    Scene scene;
    scene.boxes.push_back({{1.0, 1.0, 0.0}, {2.0, 2.0, 1.0}, Texture{}});
    scene.boxes.push_back({{0.0, 0.0, 0.0}, {3.0, 0.1, 1.0}, Texture{}});
    const std::vector<Eigen::Vector3f> points = SampleStaticMap(scene, 0.02);
    // Box 1: 5 faces of 1 m^2; box 2 roughly 6.8 m^2; floor 3 x 2 m minus 1.3 m^2 footprints.
    EXPECT_NEAR(points.size() * 0.02 * 0.02, 5.0 + 6.8 + 6.0 - 1.3, 2.0);
    for (const Eigen::Vector3f& p : points) {
        EXPECT_GE(p.z(), 0.f);
        if (p.z() == 0.f) {
            EXPECT_FALSE(p.x() > 1.f && p.x() < 2.f && p.y() > 1.f && p.y() < 2.f);
        }
    }
}

TEST(Sim, SegmentSpeedsSetTheSpeedOfEachSegment) {
    Path path{{{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}}, 9.0, 1.0};
    path.segment_speeds_mps = {1.0, 0.5};  // replaces speed_mps
    EXPECT_EQ(Validate(path), "");
    EXPECT_TRUE(SamplePath(path, 2.0).position.isApprox(Eigen::Vector2d(1.0, 0.0)));
    EXPECT_TRUE(SamplePath(path, 2.0).velocity.isApprox(Eigen::Vector2d(1.0, 0.0)));
    EXPECT_TRUE(SamplePath(path, 4.0).position.isApprox(Eigen::Vector2d(2.0, 0.5)));
    EXPECT_TRUE(SamplePath(path, 4.0).velocity.isApprox(Eigen::Vector2d(0.0, 0.5)));
    EXPECT_TRUE(SamplePath(path, 9.0).position.isApprox(Eigen::Vector2d(2.0, 1.0)));
    path.segment_speeds_mps = {1.0};
    EXPECT_NE(Validate(path).find("segment_speeds_mps"), std::string::npos);
}

TEST(Sim, WaitsStandStillAtTheirWaypointFacingTheSegmentJustWalked) {
    Path path{{{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}}, 1.0, 0.5};
    path.waits_s = {0.5, 1.0, 3.0};  // walks from t = 1; at (2, 0) from t = 3 to t = 4
    EXPECT_EQ(Validate(path), "");
    PathSample s = SamplePath(path, 0.8);  // start delay, then the wait at the first waypoint
    EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(0.0, 0.0)));
    EXPECT_EQ(s.velocity, Eigen::Vector2d::Zero());
    EXPECT_NEAR(s.yaw_rad, 0.0, 1e-12);
    s = SamplePath(path, 2.0);
    EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(1.0, 0.0)));
    EXPECT_TRUE(s.velocity.isApprox(Eigen::Vector2d(1.0, 0.0)));
    for (const double t : {3.0, 3.5, 3.99}) {
        s = SamplePath(path, t);
        EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(2.0, 0.0))) << t;
        EXPECT_EQ(s.velocity, Eigen::Vector2d::Zero()) << t;
        EXPECT_NEAR(s.yaw_rad, 0.0, 1e-12) << t;  // the segment just walked, not the next one
        EXPECT_NEAR(s.distance_m, 2.0, 1e-12) << t;
    }
    s = SamplePath(path, 5.0);
    EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(2.0, 1.0)));
    EXPECT_TRUE(s.velocity.isApprox(Eigen::Vector2d(0.0, 1.0)));
    EXPECT_NEAR(s.yaw_rad, kPi / 2, 1e-12);
    EXPECT_TRUE(SamplePath(path, 20.0).position.isApprox(Eigen::Vector2d(2.0, 2.0)));
    // No waits and zero waits are the same path, to the bit.
    Path plain = path, zeros = path;
    plain.waits_s.clear();
    zeros.waits_s = {0.0, 0.0, 0.0};
    for (double t = 0.0; t < 6.0; t += 0.05) {
        EXPECT_EQ(SamplePath(plain, t).position, SamplePath(zeros, t).position) << t;
        EXPECT_EQ(SamplePath(plain, t).velocity, SamplePath(zeros, t).velocity) << t;
    }
    path.waits_s = {1.0, 1.0};
    EXPECT_EQ(Validate(path), "waits_s must be empty or hold one wait per waypoint");
    path.waits_s = {0.0, -1.0, 0.0};
    EXPECT_EQ(Validate(path), "waits_s must be >= 0 seconds");
    path.waits_s = {0.0, NAN, 0.0};
    EXPECT_EQ(Validate(path), "waits_s must be >= 0 seconds");
}

TEST(Sim, HeadingDegTurnsAnAgentOnlyWhileItStands) {
    std::vector<Agent> agents(1);
    agents[0].path = Path{{{0.0, 0.0}, {0.0, 2.0}, {2.0, 2.0}}, 1.0, 1.0};
    agents[0].path.waits_s = {0.0, 1.0, 0.0};  // stands at (0, 2) from t = 3 to t = 4
    EXPECT_NEAR(SampleAgent(agents, 0, 0.5).yaw_rad, kPi / 2, 1e-12);  // unset: the path's
    agents[0].heading_deg = 180.0;
    EXPECT_EQ(Validate(agents[0]), "");
    for (const double t : {0.5, 3.5, 9.0})  // before the start, waiting, arrived
        EXPECT_NEAR(SampleAgent(agents, 0, t).yaw_rad, kPi, 1e-12) << t;
    EXPECT_NEAR(SampleAgent(agents, 0, 2.0).yaw_rad, kPi / 2, 1e-12);  // walking: the path's
    EXPECT_NEAR(SampleAgent(agents, 0, 4.5).yaw_rad, 0.0, 1e-12);
    EXPECT_TRUE(SampleAgent(agents, 0, 3.5).position.isApprox(Eigen::Vector2d(0.0, 2.0)));
    agents[0].heading_deg = INFINITY;
    EXPECT_EQ(Validate(agents[0]), "heading_deg must be finite");
}

/// A person pushing a trolley along +x (turning left at (4, 0)) who lets it go at t = 3 s.
std::vector<Agent> PushedTrolley(double coast_tau_s) {
    std::vector<Agent> agents(2);
    agents[0].path = Path{{{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}}, 1.0, 0.0};
    agents[1].kind = AgentKind::kObject;
    agents[1].pushed_by = PushSpec{0, {0.8, 0.1}, 3.0, coast_tau_s};
    return agents;
}

TEST(Sim, PushedObjectMovesWithItsPersonThenCoastsOrStaysWhereLetGo) {
    std::vector<Agent> agents = PushedTrolley(1.0);
    EXPECT_EQ(ValidatePusher(agents, 1), "");
    PathSample s = SampleAgent(agents, 1, 2.0);  // held: 0.8 m ahead of her, 0.1 m to her left
    EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(2.8, 0.1)));
    EXPECT_TRUE(s.velocity.isApprox(Eigen::Vector2d(1.0, 0.0)));
    EXPECT_NEAR(s.yaw_rad, 0.0, 1e-12);
    s = SampleAgent(agents, 1, 3.0);  // let go at (3.8, 0.1), 1 m/s
    EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(3.8, 0.1)));
    EXPECT_TRUE(s.velocity.isApprox(Eigen::Vector2d(1.0, 0.0)));
    s = SampleAgent(agents, 1, 4.0);  // coasting on while she turns: v = e^-1, x = 1 - e^-1 on
    EXPECT_NEAR((s.position - Eigen::Vector2d(3.8 + 1.0 - std::exp(-1.0), 0.1)).norm(), 0, 1e-12);
    EXPECT_NEAR((s.velocity - Eigen::Vector2d(std::exp(-1.0), 0.0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(s.yaw_rad, 0.0, 1e-12);
    EXPECT_TRUE(SampleAgent(agents, 0, 5.0).position.isApprox(Eigen::Vector2d(4.0, 1.0)));
    s = SampleAgent(agents, 1, 60.0);
    EXPECT_NEAR((s.position - Eigen::Vector2d(4.8, 0.1)).norm(), 0.0, 1e-9);
    EXPECT_LT(s.velocity.norm(), 1e-12);
    agents = PushedTrolley(0.0);  // stops where it was let go
    s = SampleAgent(agents, 1, 5.0);
    EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(3.8, 0.1)));
    EXPECT_EQ(s.velocity, Eigen::Vector2d::Zero());
    agents[1].pushed_by.release_s = INFINITY;  // held on round the corner: it turns with her
    s = SampleAgent(agents, 1, 5.0);
    EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(4.0 - 0.1, 1.8)));
    EXPECT_TRUE(s.velocity.isApprox(Eigen::Vector2d(0.0, 1.0)));
    EXPECT_NEAR(s.yaw_rad, kPi / 2, 1e-12);
}

TEST(Sim, PushedObjectsAndTheirPeopleAreChecked) {
    const std::vector<Agent> base = PushedTrolley(1.0);
    const std::vector<std::pair<std::string, std::function<void(std::vector<Agent>&)>>> cases = {
        {"pushed_by.agent 1 is the object itself", [](auto& a) { a[1].pushed_by.agent = 1; }},
        {"pushed_by.agent 5 is not an agent index (0 to 1)",
         [](auto& a) { a[1].pushed_by.agent = 5; }},
        {"pushed_by.agent 0 is not a person", [](auto& a) { a[0].kind = AgentKind::kObject; }},
    };
    for (const auto& [message, mutate] : cases) {
        std::vector<Agent> agents = base;
        mutate(agents);
        EXPECT_EQ(ValidatePusher(agents, 1), message);
    }
    const std::vector<std::pair<std::string, std::function<void(Agent&)>>> fields = {
        {"pushed_by: only an object can be pushed", [](Agent& a) { a.kind = AgentKind::kPerson; }},
        {"pushed_by.agent must be an agent index >= 0", [](Agent& a) { a.pushed_by.agent = -2; }},
        {"path must be empty",
         [](Agent& a) {
             a.path.waypoints = {{0.0, 0.0}};
         }},
        {"heading_deg must be unset", [](Agent& a) { a.heading_deg = 0.0; }},
        {"pushed_by.offset_m", [](Agent& a) { a.pushed_by.offset_m.x() = NAN; }},
        {"pushed_by.release_s", [](Agent& a) { a.pushed_by.release_s = -1.0; }},
        {"pushed_by.release_s", [](Agent& a) { a.pushed_by.release_s = NAN; }},
        {"pushed_by.coast_tau_s", [](Agent& a) { a.pushed_by.coast_tau_s = INFINITY; }},
    };
    for (const auto& [message, mutate] : fields) {
        Agent a = base[1];
        mutate(a);
        EXPECT_EQ(Validate(a).rfind(message, 0), 0u) << message << " -> " << Validate(a);
    }
    Scene scene = SmallScene();
    scene.agents = base;
    EXPECT_EQ(Validate(scene), "");
    scene.agents[1].pushed_by.agent = 1;
    EXPECT_EQ(Validate(scene), "agents[1].pushed_by.agent 1 is the object itself");
}

TEST(Sim, PushedObjectIsRenderedAtItsGroundTruthAndMovesAsItsVelocitySays) {
    Scene scene = SmallScene();
    scene.duration_s = 4.0;
    scene.agents = PushedTrolley(1.5);
    scene.agents[0].path = Path{{{4.0, -2.5}, {4.0, 2.5}}, 1.0, 0.0};  // crossing 4 m ahead
    scene.agents[1].height_m = 0.9;
    const Simulator sim(scene, 3);
    const RenderedFrame f = sim.Render(30);  // t = 1.5: held, 0.8 m ahead of her
    EXPECT_TRUE(f.agents[1].position.isApprox(Eigen::Vector3d(3.9, -0.2, 0.45)));
    const auto uv =
        sim.camera().Project((f.T_world_camera.inverse() * f.agents[1].position).cast<float>());
    ASSERT_TRUE(uv && f.agents[1].in_fov);
    EXPECT_EQ(f.instance.at<std::uint16_t>(int(std::lround(uv->y())), int(std::lround(uv->x()))),
              2);
    const double dt = 1e-4;
    for (const double t : {0.5, 2.5, 3.5}) {  // held, and coasting after the release at 3 s
        const SceneState a = EvaluateScene(scene, t - dt), b = EvaluateScene(scene, t + dt);
        const Eigen::Vector2d fd =
            (b.agents[1].position - a.agents[1].position).head<2>() / (2 * dt);
        EXPECT_NEAR((fd - EvaluateScene(scene, t).agents[1].velocity).norm(), 0.0, 1e-6) << t;
    }
}

TEST(Sim, YawRateTurnsTheRobotInPlace) {
    CameraTrajectory c;
    c.path.start_delay_s = 1.0;
    c.yaw_rate_dps = 90.0;
    const Eigen::Vector3d before = CameraPose(c, 0.5).linear().col(2);
    const Eigen::Vector3d after = CameraPose(c, 2.0).linear().col(2);  // turned 90 deg left
    EXPECT_GT(before.x(), 0.99);
    EXPECT_GT(after.y(), 0.99);
    EXPECT_TRUE(CameraPose(c, 2.0).translation().isApprox(CameraPose(c, 0.0).translation()));
}

TEST(Sim, RollingBallIsASphereWhoseCentreIsTheGroundTruth) {
    Scene scene = CrossingScene(AgentKind::kObject);
    scene.agents[0].object_shape = ObjectShape::kSphere;
    scene.agents[0].height_m = 0.4;
    const Simulator sim(scene, 2);
    const RenderedFrame f = sim.Render(20);
    const AgentState& a = f.agents[0];
    EXPECT_NEAR(a.position.z(), 0.2, 1e-12);
    const auto uv = sim.camera().Project((f.T_world_camera.inverse() * a.position).cast<float>());
    ASSERT_TRUE(uv && a.in_fov);
    EXPECT_EQ(f.instance.at<std::uint16_t>(int(std::lround(uv->y())), int(std::lround(uv->x()))),
              1);
    // Diameter 0.4 m at 3 m: about fx * 0.4 / 3 = 25 px across, a disc of ~490 px.
    EXPECT_NEAR(cv::countNonZero(MaskOf(f, 0)), kPi * 12.5 * 12.5, 120.0);
}

TEST(Sim, ExposureStepsScaleTheImageAndAWindowGlows) {
    Scene scene = SmallScene();
    scene.boxes.push_back({{4.0, -1.0, 0.5}, {4.1, 1.0, 2.0}, Texture{0.9, 0.02, 0.02, 3, 5}});
    scene.boxes.back().texture.emission = 1.0;
    scene.exposure = {ExposureStep{1.0, 0.5}};
    RenderConfig clean;
    clean.noise_sigma = 0.0;
    const Simulator sim(scene, 1, clean);
    const RenderedFrame early = sim.Render(0), late = sim.Render(30);
    cv::Mat window = (early.depth > 3.9f) & (early.depth < 4.2f);
    window.rowRange(window.rows / 2, window.rows).setTo(0);  // the floor there is as far
    ASSERT_GT(cv::countNonZero(window), 100);
    EXPECT_GT(cv::mean(early.left, window)[0], 250.0);  // saturated, like a bright window
    const cv::Mat floor = (early.depth > 0.f) & ~window & (early.left < 250);
    const double before = cv::mean(early.left, floor)[0], after = cv::mean(late.left, floor)[0];
    EXPECT_NEAR(after, 0.5 * before, 1.0) << before;
}

TEST(Sim, ShinyLowTextureFloorHasAViewDependentHighlight) {
    Scene scene = SmallScene();
    scene.floor_texture.contrast = 0.0;
    scene.floor_texture.specular = 1.0;
    scene.lights = {Eigen::Vector3d(8.0, 0.0, 2.8)};  // mirrored 1.4 m ahead
    RenderConfig clean;
    clean.noise_sigma = 0.0;
    const RenderedFrame f = Simulator(scene, 1, clean).Render(0);
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(f.left, &lo, &hi, nullptr, nullptr, f.depth > 0.f);
    EXPECT_GT(hi - lo, 100.0);  // a bright highlight on an otherwise uniform floor
    // The highlight sits at other surface points for the right camera: rows match, but the
    // right image shifted by the floor's disparity does not reproduce it.
    const PinholeCamera cam = scene.rig.LeftCamera();
    cv::Point peak;
    cv::minMaxLoc(f.left, nullptr, nullptr, nullptr, &peak, f.depth > 0.f);
    const float d = float(cam.fx * cam.baseline_m / f.depth.at<float>(peak));
    const int u_right = int(std::lround(peak.x - d));
    const int left_grey = f.left.at<std::uint8_t>(peak);
    EXPECT_GT(std::abs(left_grey - int(f.right.at<std::uint8_t>(peak.y, u_right))), 3);
    Scene matte = scene;
    matte.floor_texture.specular = 0.0;
    const RenderedFrame m = Simulator(matte, 1, clean).Render(0);
    cv::minMaxLoc(m.left, &lo, &hi, nullptr, nullptr, m.depth > 0.f);
    EXPECT_LT(hi - lo, 3.0);  // contrast 0: stereo has nothing to match
}

TEST(Sim, MotionBlurSmearsMovingEdgesOnlyAndKeepsExactGroundTruth) {
    const Scene scene = CrossingScene(AgentKind::kObject);
    RenderConfig blur, sharp;
    blur.motion_blur_samples = 3;
    blur.shutter_s = 0.05;
    blur.noise_sigma = sharp.noise_sigma = 0.0;
    const RenderedFrame b = Simulator(scene, 1, blur).Render(20);
    const RenderedFrame s = Simulator(scene, 1, sharp).Render(20);
    EXPECT_EQ(cv::norm(b.depth, s.depth, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(b.instance, s.instance, cv::NORM_INF), 0.0);
    cv::Mat moving;
    cv::dilate(MaskOf(s, 0), moving, cv::Mat::ones(9, 21, CV_8U));
    cv::Mat diff;
    cv::absdiff(b.left, s.left, diff);
    EXPECT_GT(cv::countNonZero((diff > 10) & moving), 50);
    EXPECT_EQ(cv::countNonZero((diff > 1) & ~moving), 0);  // the static world stays sharp
    blur.motion_blur_samples = 2;
    EXPECT_NE(Validate(blur), "");
}

}  // namespace
}  // namespace dynobs::sim
