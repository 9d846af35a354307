#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <string>

#include "dynobs/io/errors.hpp"
#include "dynobs/sim/renderer.hpp"
#include "dynobs/sim_io/scenario_yaml.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

fs::path ScenarioDir() { return fs::path(DYNOBS_SOURCE_DIR) / "scenarios"; }

/// The InputError message of parsing `text`, or "" when it parses.
std::string ErrorOf(const std::string& text) {
    try {
        ParseScenario(text, "s.yaml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(ScenarioYaml, EmptyMappingGivesTheStructDefaults) {
    const Scenario s = ParseScenario("duration_s: 8\n", "dir/my_scene.yaml");
    EXPECT_EQ(s.name, "my_scene");
    EXPECT_EQ(s.seed, 1u);
    const sim::Scene d;
    EXPECT_EQ(s.scene.rig.width, d.rig.width);
    EXPECT_DOUBLE_EQ(s.scene.camera.height_m, d.camera.height_m);
    EXPECT_DOUBLE_EQ(s.scene.camera.tilt_deg, d.camera.tilt_deg);
    EXPECT_DOUBLE_EQ(s.render.noise_sigma, sim::RenderConfig{}.noise_sigma);
    EXPECT_EQ(s.render.motion_blur_samples, 1);
    EXPECT_DOUBLE_EQ(s.writer.pose_noise_m, 0.0);
    EXPECT_DOUBLE_EQ(s.writer.static_map_spacing_m, 0.02);
    EXPECT_TRUE(s.scene.boxes.empty());
    EXPECT_TRUE(s.scene.agents.empty());
}

TEST(ScenarioYaml, DefaultsOfTheNewFieldsAreNeutral) {
    const sim::Texture t;
    EXPECT_DOUBLE_EQ(t.specular, 0.0);
    EXPECT_DOUBLE_EQ(t.specular_exponent, 60.0);
    EXPECT_DOUBLE_EQ(t.emission, 0.0);
    EXPECT_DOUBLE_EQ(sim::CameraTrajectory{}.yaw_rate_dps, 0.0);
    EXPECT_EQ(sim::Agent{}.object_shape, sim::ObjectShape::kBox);
    EXPECT_DOUBLE_EQ(sim::RenderConfig{}.shutter_s, 0.02);
    EXPECT_DOUBLE_EQ(sim::ExposureAt(sim::Scene{}, 5.0), 1.0);
    EXPECT_TRUE(sim::Path{}.waits_s.empty());
    EXPECT_FALSE(sim::Agent{}.heading_deg.has_value());
    const sim::PushSpec push;
    EXPECT_EQ(push.agent, -1);  // not pushed
    EXPECT_TRUE(push.offset_m.isApprox(Eigen::Vector2d(0.8, 0.0)));
    EXPECT_EQ(push.release_s, INFINITY);
    EXPECT_DOUBLE_EQ(push.coast_tau_s, 0.0);
    EXPECT_DOUBLE_EQ(SimWriterOptions{}.pose_drift_m_per_sqrt_s, 0.0);
    EXPECT_DOUBLE_EQ(SimWriterOptions{}.pose_drift_deg_per_sqrt_s, 0.0);
}

TEST(ScenarioYaml, ReadsWaitsHeadingsPushesAndPoseDrift) {
    const Scenario s = ParseScenario(R"(
camera: {path: {waypoints: [[0, 0], [2, 0]], waits_s: [0, 3]}}
writer: {pose_drift_m_per_sqrt_s: 0.03, pose_drift_deg_per_sqrt_s: 0.2}
agents:
  - {path: {waypoints: [[1, 1]]}, group: {count: 2}, heading_deg: 90}
  - path: {waypoints: [[1, 1], [5, 1], [5, 3]], waits_s: [1, 2.5, 0]}
  - type: object
    pushed_by: {agent: 2, offset_m: [0.9, -0.1], release_s: 4, coast_tau_s: 1.5}
  - {type: object, pushed_by: {agent: 2}}
)",
                                     "x.yaml");
    EXPECT_EQ(s.scene.camera.path.waits_s, (std::vector<double>{0.0, 3.0}));
    EXPECT_DOUBLE_EQ(s.writer.pose_drift_m_per_sqrt_s, 0.03);
    EXPECT_DOUBLE_EQ(s.writer.pose_drift_deg_per_sqrt_s, 0.2);
    ASSERT_EQ(s.scene.agents.size(), 5u);  // the group is agents 0 and 1
    EXPECT_EQ(s.scene.agents[1].heading_deg, 90.0);
    EXPECT_EQ(s.scene.agents[2].path.waits_s, (std::vector<double>{1.0, 2.5, 0.0}));
    const sim::PushSpec& push = s.scene.agents[3].pushed_by;
    EXPECT_EQ(push.agent, 2);
    EXPECT_TRUE(push.offset_m.isApprox(Eigen::Vector2d(0.9, -0.1)));
    EXPECT_DOUBLE_EQ(push.release_s, 4.0);
    EXPECT_DOUBLE_EQ(push.coast_tau_s, 1.5);
    EXPECT_TRUE(s.scene.agents[3].path.waypoints.empty());
    EXPECT_EQ(s.scene.agents[4].pushed_by.release_s, INFINITY);  // the struct's defaults
    EXPECT_EQ(sim::Validate(s.scene), "");
}

TEST(ScenarioYaml, BadWaitsPushesAndDriftAreErrorsNamingFileLineAndKey) {
    const std::string person = "agents:\n  - {path: {waypoints: [[0, 0]]}, group: {count: 2}}\n";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {person + "  - {type: object, pushed_by: {agent: 2}}\n",
         "s.yaml:3: key 'agents[1]': pushed_by.agent 2 is the object itself"},
        {person + "  - {type: object, pushed_by: {agent: 7}}\n",
         "s.yaml:3: key 'agents[1]': pushed_by.agent 7 is not an agent index (0 to 2)"},
        {person + "  - {type: object, pushed_by: {agent: 0}}\n"
                  "  - {type: object, pushed_by: {agent: 2}}\n",
         "s.yaml:4: key 'agents[2]': pushed_by.agent 2 is not a person"},
        {person + "  - {pushed_by: {agent: 0}}\n",
         "s.yaml:3: key 'agents[1]': pushed_by: only an object can be pushed"},
        {person + "  - {type: object, pushed_by: {agent: 0}, path: {waypoints: [[1, 1]]}}\n",
         "s.yaml:3: key 'agents[1]': path must be empty for a pushed object"},
        {person + "  - {type: object, pushed_by: {agent: 0}, heading_deg: 3}\n",
         "s.yaml:3: key 'agents[1]': heading_deg must be unset for a pushed object"},
        {person + "  - {type: object, pushed_by: {agent: 0}, group: {count: 2}}\n",
         "s.yaml:3: key 'agents[1].group': a pushed object cannot be a group"},
        {person + "  - {type: object, pushed_by: {offset_m: [1, 0]}}\n",
         "s.yaml:3: key 'agents[1].pushed_by.agent': missing"},
        {person + "  - {type: object, pushed_by: {agent: -1}}\n",
         "s.yaml:3: key 'agents[1].pushed_by.agent': must be an agent index >= 0"},
        {person + "  - {type: object, pushed_by: {agent: 0, release: 3}}\n",
         "s.yaml:3: key 'agents[1].pushed_by.release': unknown key"},
        {person + "  - {type: object, pushed_by: {agent: 0, coast_tau_s: -1}}\n",
         "s.yaml:3: key 'agents[1]': pushed_by.coast_tau_s must be >= 0 seconds"},
        {"agents:\n  - {path: {waypoints: [[0, 0], [1, 0]], waits_s: [1]}}\n",
         "s.yaml:2: key 'agents[0].path': waits_s must be empty or hold one wait per waypoint"},
        {"agents:\n  - path: {waypoints: [[0, 0]], waits_s: [-2]}\n",
         "s.yaml:2: key 'agents[0].path': waits_s must be >= 0 seconds"},
        {"agents:\n  - {path: {waypoints: [[0, 0]]}, heading_deg: north}\n",
         "s.yaml:2: key 'agents[0].heading_deg': must be a number"},
        {"writer:\n  pose_drift_m_per_sqrt_s: -0.1\n",
         "s.yaml:2: key 'writer': pose_drift_m_per_sqrt_s must be in [0, 10)"},
        {"writer: {pose_drift_deg_per_sqrt_s: 100}\n",
         "s.yaml:1: key 'writer': pose_drift_deg_per_sqrt_s must be in [0, 90)"},
    };
    for (const auto& [text, message] : cases)
        EXPECT_EQ(ErrorOf(text).rfind(message, 0), 0u) << text << " -> " << ErrorOf(text);
}

TEST(ScenarioYaml, ReadsEveryElementType) {
    const Scenario s = ParseScenario(R"(
seed: 7
camera: {path: {waypoints: [[0, 0], [2, 0]], speed_mps: 1.2}, yaw_rate_dps: 10}
render: {noise_sigma: 3, motion_blur_samples: 3}
writer: {pose_noise_m: 0.01, pose_noise_deg: 0.2}
floor_texture: {contrast: 0.0, specular: 0.5}
lights: [[1, 2, 3]]
exposure: [{time_s: 1, factor: 0.5}]
world:
  - {type: room, min: [0, 0], max: [4, 3]}
  - {type: wall, from: [0, 1], to: [4, 1], doorways: [{at_m: 2}]}
  - {type: pillar, centre: [1, 1]}
  - {type: table, centre: [3, 2]}
  - {type: box, min: [0, 0, 0], max: [1, 1, 1], texture: {emission: 1}}
agents:
  - {type: person, path: {waypoints: [[1, 1], [2, 2]]}, group: {count: 3}}
  - {type: object, shape: sphere, height_m: 0.3, path: {waypoints: [[1, 1]]}}
)",
                                     "x.yaml");
    EXPECT_EQ(s.seed, 7u);
    EXPECT_DOUBLE_EQ(s.scene.camera.yaw_rate_dps, 10.0);
    EXPECT_EQ(s.render.motion_blur_samples, 3);
    EXPECT_DOUBLE_EQ(s.writer.pose_noise_deg, 0.2);
    EXPECT_DOUBLE_EQ(s.scene.floor_texture.specular, 0.5);
    EXPECT_EQ(s.scene.lights.size(), 1u);
    EXPECT_DOUBLE_EQ(sim::ExposureAt(s.scene, 1.5), 0.5);
    // room 5 + wall 3 (two pieces and a lintel) + pillar 1 + table 5 + box 1
    EXPECT_EQ(s.scene.boxes.size(), 15u);
    ASSERT_EQ(s.scene.agents.size(), 4u);
    EXPECT_NEAR((s.scene.agents[0].path.waypoints[0] - s.scene.agents[2].path.waypoints[0]).norm(),
                1.4, 1e-9);
    EXPECT_EQ(s.scene.agents[3].object_shape, sim::ObjectShape::kSphere);
    EXPECT_EQ(sim::Validate(s.scene), "");
}

TEST(ScenarioYaml, ErrorsNameFileLineAndKey) {
    EXPECT_EQ(ErrorOf("duration_s: 4\nrig: {widht: 3}\n")
                  .rfind("s.yaml:2: key 'rig.widht': unknown key", 0),
              0u)
        << ErrorOf("rig: {widht: 3}\n");
    const std::string wrong_type = ErrorOf("duration_s: 4\nrig:\n  width: abc\n");
    EXPECT_NE(wrong_type.find("s.yaml:3: key 'rig.width': must be an integer"), std::string::npos)
        << wrong_type;
    const std::string bad_value =
        ErrorOf("agents:\n  - path: {waypoints: [[0, 0]], speed_mps: -1}\n");
    EXPECT_NE(bad_value.find("s.yaml:2: key 'agents[0].path'"), std::string::npos) << bad_value;
    EXPECT_NE(bad_value.find("speed_mps must be positive"), std::string::npos) << bad_value;
    const std::string bad_type = ErrorOf("world:\n  - {type: sofa}\n");
    EXPECT_NE(bad_type.find("s.yaml:2: key 'world[0].type': 'sofa'"), std::string::npos)
        << bad_type;
    EXPECT_NE(ErrorOf("world: {type: box}\n").find("key 'world': must be a list"),
              std::string::npos);
    EXPECT_NE(ErrorOf("camera: {path: {waypoints: [[0, 0, 1]]}}\n").find("list of 2 numbers"),
              std::string::npos);
    EXPECT_NE(ErrorOf("world:\n  - {type: wall, from: [0, 0], to: [1, 1]}\n").find("parallel"),
              std::string::npos);
    EXPECT_NE(ErrorOf("render: {motion_blur_samples: 2}\n").find("odd"), std::string::npos);
    EXPECT_NE(ErrorOf("a: [1, 2\n").find("s.yaml:"), std::string::npos);
    EXPECT_NE(ErrorOf("").find("empty"), std::string::npos);
    EXPECT_THROW(LoadScenario("/nonexistent/x.yaml"), InputError);
}

TEST(ScenarioYaml, AHugeUnknownKeyIsQuotedCut) {
    // An explicit key has no length limit in YAML; the message once quoted all of it.
    const std::string m = ErrorOf("? rig_" + std::string(100000, 'x') + "\n: 1\n");
    EXPECT_EQ(m.rfind("s.yaml:1: key 'rig_xxx", 0), 0u) << m.substr(0, 200);
    EXPECT_LT(m.size(), 1000u);
}

TEST(ScenarioYaml, EndlessOrHugeScenariosAreErrorsNamingTheFieldAndRange) {
    const std::string long_run = ErrorOf("duration_s: 1e6\n");
    EXPECT_NE(long_run.find("s.yaml:"), std::string::npos) << long_run;
    EXPECT_NE(long_run.find("duration_s must be in (0, 5000] s"), std::string::npos) << long_run;
    EXPECT_NE(ErrorOf("duration_s: 1e300\n").find("at most 100000 frames"), std::string::npos);
    EXPECT_NE(ErrorOf("rig: {frame_rate_hz: 1e9}\n")
                  .find("key 'rig': frame_rate_hz must be in (0, 1000]"),
              std::string::npos);
    const std::string wide = ErrorOf("rig: {width: 2000000000}\n");
    EXPECT_NE(wide.find("key 'rig': width must be in [16, 8192] pixels"), std::string::npos)
        << wide;
}

TEST(ScenarioYaml, DuplicateKeyIsAnErrorNamingFileKeyAndLine) {
    EXPECT_EQ(ErrorOf("duration_s: 4\nrig: {width: 640}\nduration_s: 8\n"),
              "s.yaml:3: duplicate key 'duration_s' (first at line 1)");
    EXPECT_EQ(ErrorOf("agents:\n  - path: {waypoints: [[0, 0]]}\n    path: {speed_mps: 1}\n"),
              "s.yaml:3: duplicate key 'agents[0].path' (first at line 2)");
}

TEST(ScenarioYaml, DetectorSectionOverridesTheSimulatedDetector) {
    const Scenario s = ParseScenario(
        "writer: {write_detections: false}\n"
        "detector: {miss_rate: 0.2, false_positive_rate: 0.5, box_noise_px: 1.5,\n"
        "           min_height_px: 60, min_visible_fraction: 0.5}\n",
        "s.yaml");
    EXPECT_FALSE(s.writer.write_detections);
    EXPECT_DOUBLE_EQ(s.writer.detector.miss_rate, 0.2);
    EXPECT_DOUBLE_EQ(s.writer.detector.false_positive_rate, 0.5);
    EXPECT_DOUBLE_EQ(s.writer.detector.box_noise_px, 1.5);
    EXPECT_EQ(s.writer.detector.min_height_px, 60);
    EXPECT_DOUBLE_EQ(s.writer.detector.min_visible_fraction, 0.5);
    EXPECT_TRUE(ParseScenario("duration_s: 4\n", "s.yaml").writer.write_detections);
    const std::string unknown = ErrorOf("duration_s: 4\ndetector: {mis_rate: 0.2}\n");
    EXPECT_EQ(unknown.rfind("s.yaml:2: key 'detector.mis_rate': unknown key", 0), 0u) << unknown;
    const std::string bad = ErrorOf("detector:\n  miss_rate: 1.5\n");
    EXPECT_NE(bad.find("s.yaml:2: key 'detector': miss_rate must be in [0, 1]"), std::string::npos)
        << bad;
    EXPECT_NE(ErrorOf("detector: {min_height_px: tall}\n").find("must be an integer"),
              std::string::npos);
}

TEST(ScenarioYaml, EverySuiteScenarioLoadsAndLastsTenToFortySeconds) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(ScenarioDir())) {
        if (entry.path().extension() != ".yaml") continue;
        const Scenario s = LoadScenario(entry.path().string());
        EXPECT_EQ(s.name, entry.path().stem().string());
        EXPECT_GE(s.scene.duration_s, 10.0) << s.name;
        EXPECT_LE(s.scene.duration_s, 40.0) << s.name;
        EXPECT_EQ(sim::Validate(s.scene), "") << s.name;
        ++count;
    }
    EXPECT_GE(count, 20);  // issue 16: at least 20 scenarios
}

TEST(ScenarioYaml, SuiteGroundTruthPositionsProjectIntoTheirInstanceMasks) {
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(ScenarioDir())) {
        if (entry.path().extension() != ".yaml") continue;
        Scenario s = LoadScenario(entry.path().string());
        s.scene.rig.width /= 2;  // the same field of view at a quarter of the pixels
        s.scene.rig.height /= 2;
        s.render.motion_blur_samples = 1;
        const sim::Simulator sim(s.scene, s.seed, s.render);
        const PinholeCamera cam = sim.camera();
        for (const double t : {0.3, 0.6, 0.9}) {
            const sim::RenderedFrame f = sim.Render(int(t * (sim.num_frames() - 1)));
            for (const sim::AgentState& a : f.agents) {
                const auto uv =
                    cam.Project((f.T_world_camera.inverse() * a.position).cast<float>());
                EXPECT_EQ(a.in_fov, uv && cam.Contains(*uv)) << s.name;
                if (!a.in_fov || a.visible_fraction < 0.7) continue;
                const int u = int(std::lround(uv->x())), v = int(std::lround(uv->y()));
                EXPECT_EQ(f.instance.at<std::uint16_t>(v, u), a.id + 1)
                    << s.name << " agent " << a.id << " at t " << f.time_s;
                ++checked;
            }
        }
    }
    EXPECT_GE(checked, 30);
}

/// Shares of SGBM disparities that are valid, and within 1 px of the rendered depth, over the
/// pixels with depth (not sky) at u >= 64 (the search range).
struct SgbmAgreement {
    double valid{0.0}, good{0.0};
};
SgbmAgreement MatchFrame(const std::string& name, int frame) {
    const Scenario s = LoadScenario((ScenarioDir() / (name + ".yaml")).string());
    const sim::Simulator sim(s.scene, s.seed, s.render);
    const PinholeCamera cam = sim.camera();
    const sim::RenderedFrame f = sim.Render(frame);
    const auto sgbm = cv::StereoSGBM::create(0, 64, 5, 8 * 25, 32 * 25, 1, 0, 10, 100, 2);
    cv::Mat disp16;
    sgbm->compute(f.left, f.right, disp16);
    int textured = 0, valid = 0, good = 0;
    for (int v = 0; v < cam.height; ++v)
        for (int u = 64; u < cam.width; ++u) {
            const float z = f.depth.at<float>(v, u);
            if (z <= 0.f) continue;
            ++textured;
            const float d = disp16.at<std::int16_t>(v, u) / 16.f;
            if (d <= 0.f) continue;
            ++valid;
            good += std::abs(d - cam.fx * cam.baseline_m / z) <= 1.0;
        }
    std::printf("%s frame %d: %.3f valid, %.3f of them within 1 px\n", name.c_str(), frame,
                double(valid) / textured, double(good) / valid);
    return {double(valid) / textured, double(good) / valid};
}

TEST(ScenarioYaml, SgbmAgreesWithDepthOnASuiteSceneButNotOnTheShinyLowTextureOne) {
    const SgbmAgreement textured = MatchFrame("01_standing_two_crossing", 100);
    EXPECT_GT(textured.valid, 0.8);
    EXPECT_GE(textured.good, 0.95);
    const SgbmAgreement shiny = MatchFrame("09_low_texture_shiny_floor", 100);
    EXPECT_LT(shiny.valid * shiny.good, 0.6 * textured.valid * textured.good);
}

}  // namespace
}  // namespace dynobs
