#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "dynobs/io/dataset.hpp"
#include "dynobs/io/detections_csv.hpp"
#include "dynobs/io/ground_truth.hpp"
#include "dynobs/io/poses.hpp"
#include "dynobs/sim_io/pose_noise.hpp"
#include "dynobs/sim_io/sim_writer.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

/// 0.5 s at 188x120: a standing camera, a back wall, one walking person.
sim::Scene TinyScene() {
    sim::Scene s;
    s.rig.width = 188;
    s.rig.height = 120;
    s.duration_s = 0.5;
    s.boxes.push_back({{5.0, -3.0, 0.0}, {5.2, 3.0, 2.5}, sim::Texture{}});
    sim::Agent a;
    a.path = sim::Path{{{2.5, -1.0}, {2.5, 1.0}}, 1.2, 0.0};
    s.agents.push_back(a);
    return s;
}

std::vector<std::string> Lines(const fs::path& path) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string Bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(SimWriter, OptionDefaultsAreValid) {
    const SimWriterOptions o;
    EXPECT_DOUBLE_EQ(o.pose_noise_m, 0.0);
    EXPECT_DOUBLE_EQ(o.pose_noise_deg, 0.0);
    EXPECT_DOUBLE_EQ(o.static_map_spacing_m, 0.02);
    EXPECT_TRUE(o.write_gt_images);
    EXPECT_TRUE(o.write_detections);
    EXPECT_EQ(Validate(o), "");
    SimWriterOptions bad_detector;
    bad_detector.detector.miss_rate = 2.0;
    EXPECT_NE(Validate(bad_detector).find("detector.miss_rate"), std::string::npos);
    SimWriterOptions bad;
    bad.pose_noise_m = -1.0;
    EXPECT_NE(Validate(bad).find("pose_noise_m"), std::string::npos);
    EXPECT_DOUBLE_EQ(o.pose_drift_m_per_sqrt_s, 0.0);
    EXPECT_DOUBLE_EQ(o.pose_drift_deg_per_sqrt_s, 0.0);
    SimWriterOptions drift;
    drift.pose_drift_m_per_sqrt_s = NAN;
    EXPECT_EQ(Validate(drift), "pose_drift_m_per_sqrt_s must be in [0, 10)");
    drift.pose_drift_m_per_sqrt_s = 0.0, drift.pose_drift_deg_per_sqrt_s = -1.0;
    EXPECT_EQ(Validate(drift), "pose_drift_deg_per_sqrt_s must be in [0, 90)");
}

/// A true pose per 0.05 s frame: driving along +x at 1 m/s, turning at 10 deg/s.
Eigen::Isometry3d TruePose(int frame) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(0.1 * 0.05 * frame, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.05 * frame, 0.0, 0.6);
    return T;
}

/// The written poses of frames 0 .. n - 1 (at 20 Hz) under `options`.
std::vector<Eigen::Isometry3d> Written(const SimWriterOptions& options, int n) {
    PoseNoise noise(options);
    std::vector<Eigen::Isometry3d> poses;
    for (int i = 0; i < n; ++i) poses.push_back(noise.Apply(TruePose(i), 0.05 * i));
    return poses;
}

TEST(SimWriter, PoseDriftIsARandomWalkSpreadingWithTheSquareRootOfTime) {
    SimWriterOptions o;
    o.pose_drift_m_per_sqrt_s = 0.03;
    o.pose_drift_deg_per_sqrt_s = 0.5;
    // Over 300 seeds x 3 axes, the spread per axis at 1 s and at 4 s: sigma sqrt(t).
    double sq_1s = 0.0, sq_4s = 0.0, sq_rot_4s = 0.0;
    const int seeds = 300;
    for (int seed = 1; seed <= seeds; ++seed) {
        o.noise_seed = static_cast<std::uint64_t>(seed);
        const std::vector<Eigen::Isometry3d> w = Written(o, 81);
        EXPECT_TRUE(w[0].isApprox(TruePose(0), 1e-15));  // no drift at the first frame
        sq_1s += (w[20].translation() - TruePose(20).translation()).squaredNorm();
        sq_4s += (w[80].translation() - TruePose(80).translation()).squaredNorm();
        const Eigen::AngleAxisd error(w[80].linear() * TruePose(80).linear().transpose());
        sq_rot_4s += std::pow(error.angle(), 2);
    }
    EXPECT_NEAR(std::sqrt(sq_1s / (3 * seeds)), 0.03 * 1.0, 0.003);
    EXPECT_NEAR(std::sqrt(sq_4s / (3 * seeds)), 0.03 * 2.0, 0.006);
    EXPECT_NEAR(std::sqrt(sq_rot_4s / (3 * seeds)) * 180.0 / 3.14159265358979, 0.5 * 2.0, 0.1);
    // A walk, not white noise: consecutive frames differ by sigma sqrt(0.05 s) per axis only.
    o.noise_seed = 7;
    const std::vector<Eigen::Isometry3d> w = Written(o, 81);
    double sq_step = 0.0;
    for (int i = 1; i < 81; ++i)
        sq_step += ((w[i].translation() - TruePose(i).translation()) -
                    (w[i - 1].translation() - TruePose(i - 1).translation()))
                       .squaredNorm();
    EXPECT_NEAR(std::sqrt(sq_step / (3 * 80)), 0.03 * std::sqrt(0.05), 0.0015);
}

TEST(SimWriter, WhiteNoiseAndDriftDrawFromStreamsOfTheirOwn) {
    SimWriterOptions white, drift, both;
    white.pose_noise_m = both.pose_noise_m = 0.01;
    white.pose_noise_deg = both.pose_noise_deg = 0.3;
    drift.pose_drift_m_per_sqrt_s = both.pose_drift_m_per_sqrt_s = 0.05;
    const std::vector<Eigen::Isometry3d> w = Written(white, 40), d = Written(drift, 40),
                                         b = Written(both, 40);
    for (int i = 0; i < 40; ++i) {
        const Eigen::Vector3d t = TruePose(i).translation();
        const Eigen::Vector3d sum = (w[i].translation() - t) + (d[i].translation() - t);
        EXPECT_NEAR((b[i].translation() - t - sum).norm(), 0.0, 1e-12) << i;
        EXPECT_TRUE(b[i].linear().isApprox(w[i].linear(), 1e-12)) << i;  // no rotation drift
    }
    EXPECT_GT((d[39].translation() - TruePose(39).translation()).norm(), 1e-3);
    SimWriterOptions other_seed = drift;
    other_seed.noise_seed = 2;
    EXPECT_FALSE(Written(other_seed, 40)[39].isApprox(d[39], 1e-9));
}

TEST(SimWriter, WritesTheDatasetAndEveryGroundTruthFile) {
    const test::TempDir tmp("sim_writer");
    const sim::Simulator sim(TinyScene(), 3);
    WriteSimulation(sim, tmp.dir());
    const fs::path gt = tmp.path / "gt";
    const auto rows = Lines(gt / "objects.csv");
    ASSERT_EQ(rows.size(), 1u + 10u);  // header + 10 frames x 1 agent
    EXPECT_EQ(rows[0], "frame,time,id,class,x,y,z,vx,vy,visible_fraction,in_fov");
    EXPECT_EQ(rows[1].rfind("0,0.000000,0,person,2.5000,-1.0000,", 0), 0u) << rows[1];
    const PoseTrack truth = LoadPoses((gt / "poses_gt.txt").string());
    const PoseTrack written = LoadPoses((tmp.path / "poses.txt").string());
    ASSERT_EQ(truth.poses.size(), 10u);
    EXPECT_TRUE(truth.poses[4].pose.isApprox(written.poses[4].pose, 1e-9));  // no noise by default
    const StereoDataset dataset = StereoDataset::Open(tmp.dir());
    EXPECT_EQ(dataset.size(), 10u);
    // Depth in millimetres and instance ids, the same as the render.
    const sim::RenderedFrame f = sim.Render(7);
    const cv::Mat depth = cv::imread((gt / "depth" / "000007.png").string(), cv::IMREAD_UNCHANGED);
    const cv::Mat instance =
        cv::imread((gt / "instance" / "000007.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(depth.type(), CV_16UC1);
    ASSERT_EQ(instance.type(), CV_16UC1);
    EXPECT_EQ(cv::norm(instance, f.instance, cv::NORM_INF), 0.0);
    cv::Mat metres;
    depth.convertTo(metres, CV_32F, 1.0 / kDepthPngScale);
    const cv::Mat in_range = f.depth < 65.0;  // beyond 65.535 m the PNG saturates
    EXPECT_LE(cv::norm(metres, f.depth, cv::NORM_INF, in_range), 0.0005 + 1e-6);
    EXPECT_EQ(cv::countNonZero((f.depth > 66.0) & (depth != 65535)), 0);
    EXPECT_GT(cv::countNonZero(instance == 1), 50);
}

TEST(SimWriter, DetectionsCsvHoldsTheSimulatedBoxesOfEveryFrame) {
    const test::TempDir tmp("sim_writer_dets");
    const sim::Simulator sim(TinyScene(), 3);
    SimWriterOptions o;
    o.static_map_spacing_m = 0.0;
    o.write_gt_images = false;
    o.detector.miss_rate = 0.0, o.detector.false_positive_rate = 0.0;
    o.detector.min_height_px = 10;
    WriteSimulation(sim, tmp.dir(), o);
    const std::vector<ImageBox> rows = LoadDetections((tmp.path / "detections.csv").string());
    std::vector<ImageBox> expected;
    for (int i = 0; i < sim.num_frames(); ++i) {
        char name[16];
        std::snprintf(name, sizeof name, "%06d.png", i);
        EXPECT_TRUE(fs::exists(tmp.path / "left" / name)) << name;
        for (const Box2D& b : sim::SimulateDetections(sim.Render(i), o.detector, o.noise_seed, i))
            expected.push_back({name, b});
    }
    EXPECT_GE(expected.size(), 8u);  // the person is visible in most of the 10 frames
    ASSERT_EQ(rows.size(), expected.size());
    for (size_t k = 0; k < rows.size(); ++k) {
        EXPECT_EQ(rows[k].image, expected[k].image);
        EXPECT_FLOAT_EQ(rows[k].box.x, expected[k].box.x);
        EXPECT_FLOAT_EQ(rows[k].box.h, expected[k].box.h);
        EXPECT_FLOAT_EQ(rows[k].box.score, expected[k].box.score);
    }
    const test::TempDir off("sim_writer_no_dets");
    o.write_detections = false;
    WriteSimulation(sim, off.dir(), o);
    EXPECT_FALSE(fs::exists(off.path / "detections.csv"));
}

TEST(SimWriter, StaticMapPlySamplesTheWallAndTheFloor) {
    const test::TempDir tmp("sim_writer_ply");
    WriteSimulation(sim::Simulator(TinyScene(), 3), tmp.dir());
    const std::string ply = Bytes(tmp.path / "gt" / "static_map.ply");
    const size_t header_end = ply.find("end_header\n") + 11;
    const size_t n = std::stoul(ply.substr(ply.find("element vertex ") + 15));
    ASSERT_EQ(ply.size(), header_end + 12 * n);
    // Wall faces: 2 x (6 x 2.5) + 2 x (0.2 x 2.5) + 6 x 0.2 m^2 at 2 cm spacing; floor 0.2 x 6 m.
    EXPECT_GT(n, 60000u);
    int floor = 0, wall = 0;
    for (size_t i = 0; i < n; ++i) {
        float p[3];
        std::memcpy(p, ply.data() + header_end + 12 * i, sizeof p);
        floor += p[2] == 0.f, wall += p[0] >= 4.999f && p[0] <= 5.201f && p[2] > 0.f;
    }
    EXPECT_EQ(floor + wall, int(n));
}

TEST(SimWriter, OutputIsDeterministicForASeedAndPoseNoiseStaysOutOfTheTruth) {
    const test::TempDir a("sim_writer_a"), b("sim_writer_b");
    SimWriterOptions noisy;
    noisy.pose_noise_m = 0.05;
    noisy.pose_noise_deg = 1.0;
    noisy.static_map_spacing_m = 0.0;
    WriteSimulation(sim::Simulator(TinyScene(), 9), a.dir(), noisy);
    WriteSimulation(sim::Simulator(TinyScene(), 9), b.dir(), noisy);
    for (const char* file : {"left/000005.png", "right/000005.png", "poses.txt", "gt/objects.csv",
                             "gt/depth/000005.png", "detections.csv"})
        EXPECT_EQ(Bytes(a.path / file), Bytes(b.path / file)) << file;
    EXPECT_FALSE(fs::exists(a.path / "gt" / "static_map.ply"));
    const PoseTrack truth = LoadPoses((a.path / "gt" / "poses_gt.txt").string());
    const PoseTrack written = LoadPoses((a.path / "poses.txt").string());
    double sum_sq = 0.0;
    for (size_t i = 0; i < truth.poses.size(); ++i)
        sum_sq +=
            (truth.poses[i].pose.translation() - written.poses[i].pose.translation()).squaredNorm();
    const double rms_per_axis = std::sqrt(sum_sq / (3.0 * truth.poses.size()));
    EXPECT_GT(rms_per_axis, 0.02);
    EXPECT_LT(rms_per_axis, 0.1);
    EXPECT_TRUE(truth.poses[0].pose.translation().isApprox(Eigen::Vector3d(0.0, 0.0, 0.6)));
}

TEST(SimWriter, PoseDriftReachesPosesTxtAndLeavesTheTruthExact) {
    const test::TempDir tmp("sim_writer_drift");
    SimWriterOptions o;
    o.pose_drift_m_per_sqrt_s = 0.05;
    o.static_map_spacing_m = 0.0;
    o.write_gt_images = false;
    WriteSimulation(sim::Simulator(TinyScene(), 9), tmp.dir(), o);
    const PoseTrack truth = LoadPoses((tmp.path / "gt" / "poses_gt.txt").string());
    const PoseTrack written = LoadPoses((tmp.path / "poses.txt").string());
    ASSERT_EQ(written.poses.size(), 10u);
    EXPECT_TRUE(written.poses[0].pose.isApprox(truth.poses[0].pose, 1e-9));
    EXPECT_TRUE(truth.poses[9].pose.translation().isApprox(Eigen::Vector3d(0.0, 0.0, 0.6)));
    EXPECT_GT((written.poses[9].pose.translation() - truth.poses[9].pose.translation()).norm(),
              1e-4);
    PoseNoise model(o);  // poses.txt is the model applied to the true poses at the frame times
    for (size_t i = 0; i < truth.poses.size(); ++i) {
        const Eigen::Isometry3d expected = model.Apply(truth.poses[i].pose, truth.poses[i].time_s);
        EXPECT_NEAR((written.poses[i].pose.translation() - expected.translation()).norm(), 0.0,
                    1e-9)
            << i;
        EXPECT_TRUE(written.poses[i].pose.linear().isApprox(expected.linear(), 1e-9)) << i;
    }
}

}  // namespace
}  // namespace dynobs
