#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/input_limits.hpp"
#include "dynobs/io/poses.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {
namespace fs = std::filesystem;

using test::TempDir;

Eigen::Isometry3d Pose(double yaw_rad, const Eigen::Vector3d& t) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = t;
    return T;
}

/// Expects LoadPoses(file with `text`) to throw an InputError whose message contains `part`.
void ExpectPoseError(const std::string& text, const std::string& part) {
    const TempDir dir("poses");
    const std::string path = dir.Write("poses.txt", text);
    try {
        LoadPoses(path);
        ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find(part), std::string::npos) << message;
    }
}

double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    return Eigen::AngleAxisd(a.transpose() * b).angle();
}

/// Naive reference: rotation a * exp(alpha * log(a^T b)), translation lerp.
Eigen::Isometry3d ReferenceInterpolation(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                         double alpha) {
    const Eigen::AngleAxisd delta(a.linear().transpose() * b.linear());
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = a.linear() * Eigen::AngleAxisd(alpha * delta.angle(), delta.axis()).matrix();
    out.translation() = a.translation() + alpha * (b.translation() - a.translation());
    return out;
}

TEST(Poses, ReadsTumLinesWithCommentsBlankLinesAndCrLf) {
    const TempDir dir("poses");
    const std::string path = dir.Write("poses.txt",
                                       "# time tx ty tz qx qy qz qw\n\n"
                                       "1.0 1 2 3 0 0 0 1\r\n"
                                       "  2.5 -1 0.5 0 0 0 0.7071067811865476 0.7071067811865476"
                                       "  # quarter turn\n");
    const PoseTrack track = LoadPoses(path);
    ASSERT_EQ(track.poses.size(), 2u);
    EXPECT_DOUBLE_EQ(track.poses[0].time_s, 1.0);
    EXPECT_TRUE(track.poses[0].pose.isApprox(Pose(0.0, {1, 2, 3})));
    EXPECT_DOUBLE_EQ(track.poses[1].time_s, 2.5);
    EXPECT_TRUE(track.poses[1].pose.isApprox(Pose(M_PI / 2, {-1, 0.5, 0}), 1e-12));
}

TEST(Poses, ReadsStreamsAndNamesTheGivenNameInErrors) {
    std::istringstream poses("0 1 2 3 0 0 0 1\n1 1 2 3 0 0 0 1\n");
    EXPECT_EQ(ReadPoses(poses, "mem.txt").poses.size(), 2u);
    std::istringstream times("0\n0\n");
    try {
        ReadTimes(times, "mem.txt");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("mem.txt:2: time 0 s does not", 0), 0u) << e.what();
    }
}

TEST(Poses, DocumentedForwardLookingExampleLooksAlongWorldX) {
    const TempDir dir("poses");
    const PoseTrack track =
        LoadPoses(dir.Write("poses.txt", "0.000 0.0 0.0 1.2 -0.5 0.5 -0.5 0.5\n"));
    ASSERT_EQ(track.poses.size(), 1u);
    const Eigen::Matrix3d R = track.poses[0].pose.linear();
    EXPECT_TRUE((R * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));   // forward
    EXPECT_TRUE((R * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));  // right
    EXPECT_TRUE((R * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));  // down
}

TEST(Poses, NormalisesQuaternionsWithNormNearOne) {
    const TempDir dir("poses");
    const PoseTrack track = LoadPoses(dir.Write("poses.txt", "0 0 0 0 0 0 0 1.05\n"));
    ASSERT_EQ(track.poses.size(), 1u);
    EXPECT_TRUE(track.poses[0].pose.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(Poses, WrongFieldCountNamesTheLine) {
    ExpectPoseError("# header\n0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n", "poses.txt:3: expected 8 fields");
}

TEST(Poses, NonNumericFieldIsNamed) {
    ExpectPoseError("0 0 abc 0 0 0 0 1\n", ":1: field 'ty' is not a number: 'abc'");
    ExpectPoseError("0 0 1.5x 0 0 0 0 1\n", "field 'ty' is not a number");
}

TEST(Poses, NanAndInfAreRejected) {
    ExpectPoseError("0 nan 0 0 0 0 0 1\n", "field 'tx' is not finite");
    ExpectPoseError("0 0 0 inf 0 0 0 1\n", "field 'tz' is not finite");
    ExpectPoseError("0 0 0 0 0 0 0 nan\n", "field 'qw' is not finite");
}

TEST(Poses, TranslationBeyondAThousandKilometresIsRejected) {
    ExpectPoseError("0 1e30 0 0 0 0 0 1\n",
                    ":1: field 'tx' must be in [-1e6, 1e6] metres, got 1e+30");
    ExpectPoseError("0 0 0 0 0 0 0 1\n1 0 0 -2e6 0 0 0 1\n", ":2: field 'tz' must be in");
}

TEST(Poses, AHugeTokenIsQuotedCutToEightyCharacters) {
    const test::TempDir dir("poses_long");
    const std::string path =
        dir.Write("poses.txt", "0 " + std::string(1 << 20, '7') + "x 0 0 0 0 0 1\n");
    try {
        LoadPoses(path);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(
            message.find(":1: field 'tx' is not a number: '" + std::string(80, '7') + "\u2026'"),
            std::string::npos)
            << message.substr(0, 300);
        EXPECT_LT(message.size(), path.size() + 150);
    }
}

TEST(Poses, FilesOverTheTextCapAreRefusedNamingTheirSize) {
    const TempDir dir("poses_big");
    for (const char* name : {"poses.txt", "times.txt"}) {
        const std::string path = dir.Write(name, "0 0 0 0 0 0 0 1\n");
        fs::resize_file(path, kMaxTextBytes + 1);  // sparse: refused before a byte is read
        try {
            name == std::string("poses.txt") ? (void)LoadPoses(path) : (void)LoadTimes(path);
            ADD_FAILURE() << "no error for " << name;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()), path +
                                                 ": 104857601 bytes (100.0 MiB) is more than the "
                                                 "104857600 bytes (100.0 MiB) this file may have");
        }
    }
}

TEST(Poses, QuaternionNormFarFromOneIsRejected) {
    ExpectPoseError("0 0 0 0 0 0 0 0\n", "quaternion");
    ExpectPoseError("0 0 0 0 0 0 0 1.2\n", "has norm 1.2");
    ExpectPoseError("0 0 0 0 0 0 0 0.85\n", "has norm 0.85");
}

TEST(Poses, TimesGoingBackwardsOrRepeatingAreRejected) {
    ExpectPoseError("1 0 0 0 0 0 0 1\n0.5 0 0 0 0 0 0 1\n", ":2: time 0.5 s does not strictly");
    ExpectPoseError("1 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n", ":2: time 1 s does not strictly");
}

TEST(Poses, MissingFileIsNamed) {
    try {
        LoadPoses("/tmp/dynobs_no_such_dir/poses.txt");
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/tmp/dynobs_no_such_dir/poses.txt"),
                  std::string::npos);
    }
}

TEST(Poses, WriteThenLoadGivesTheSameTrack) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    PoseTrack track;
    for (int i = 0; i < 20; ++i) {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().matrix();
        T.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
        track.poses.push_back({1000.0 + 0.1 * i + 1e-7 * u(rng), T});
    }
    const TempDir dir("poses");
    const std::string path = (dir.path / "poses.txt").string();
    WritePoses(path, track);
    const PoseTrack read = LoadPoses(path);
    ASSERT_EQ(read.poses.size(), track.poses.size());
    for (size_t i = 0; i < read.poses.size(); ++i) {
        EXPECT_EQ(read.poses[i].time_s, track.poses[i].time_s);  // exact: max_digits10
        EXPECT_TRUE(read.poses[i].pose.isApprox(track.poses[i].pose, 1e-12)) << i;
    }
}

TEST(Poses, SlerpHalfwayBetweenTwoYawAngles) {
    PoseTrack track;
    track.poses.push_back({0.0, Pose(0.2, {0, 0, 0})});
    track.poses.push_back({0.1, Pose(1.0, {1, -2, 4})});
    const auto mid = PoseAt(track, 0.05, 0.0);
    ASSERT_TRUE(mid);
    EXPECT_NEAR(AngleBetween(mid->linear(), Pose(0.6, {0, 0, 0}).linear()), 0.0, 1e-12);
    EXPECT_TRUE(mid->translation().isApprox(Eigen::Vector3d(0.5, -1, 2), 1e-12));
    const auto quarter = PoseAt(track, 0.025, 0.0);
    ASSERT_TRUE(quarter);
    EXPECT_NEAR(AngleBetween(quarter->linear(), Pose(0.4, {0, 0, 0}).linear()), 0.0, 1e-12);
}

TEST(Poses, InterpolationMatchesNaiveReference) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    PoseTrack track;
    for (int i = 0; i < 30; ++i) {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = Eigen::Quaterniond(1.0, u(rng), u(rng), u(rng)).normalized().matrix();
        T.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
        track.poses.push_back({0.05 * i, T});
    }
    std::uniform_real_distribution<double> time(0.0, 0.05 * 29);
    for (int k = 0; k < 200; ++k) {
        const double t = time(rng);
        const size_t i = static_cast<size_t>(std::floor(t / 0.05));
        const auto& a = track.poses[i];
        const auto& b = track.poses[i + 1];
        const auto reference = ReferenceInterpolation(a.pose, b.pose, (t - a.time_s) / 0.05);
        const auto pose = PoseAt(track, t, 0.0);
        ASSERT_TRUE(pose) << t;
        EXPECT_LT(AngleBetween(pose->linear(), reference.linear()), 1e-9) << t;
        EXPECT_LT((pose->translation() - reference.translation()).norm(), 1e-9) << t;
    }
}

TEST(Poses, ExactTimeMatchReturnsThatPose) {
    PoseTrack track;
    for (int i = 0; i < 3; ++i) track.poses.push_back({1.0 * i, Pose(0.3 * i, {1.0 * i, 0, 0})});
    for (int i = 0; i < 3; ++i) {
        const auto pose = PoseAt(track, 1.0 * i, 0.0);
        ASSERT_TRUE(pose);
        EXPECT_TRUE(pose->isApprox(track.poses[static_cast<size_t>(i)].pose, 1e-15)) << i;
    }
}

TEST(Poses, OutsideRangeUsesTheEndPoseOnlyWithinTolerance) {
    PoseTrack track;
    track.poses.push_back({1.0, Pose(0.0, {1, 0, 0})});
    track.poses.push_back({1.2, Pose(0.5, {2, 0, 0})});
    ASSERT_TRUE(PoseAt(track, 0.99, 0.02));
    EXPECT_TRUE(PoseAt(track, 0.99, 0.02)->isApprox(track.poses[0].pose));
    EXPECT_TRUE(PoseAt(track, 1.215, 0.02)->isApprox(track.poses[1].pose));
    EXPECT_FALSE(PoseAt(track, 0.97, 0.02));
    EXPECT_FALSE(PoseAt(track, 1.23, 0.02));
    EXPECT_FALSE(PoseAt(PoseTrack{}, 1.0, 10.0));
    EXPECT_FALSE(PoseAt(track, std::nan(""), 10.0));
}

TEST(Poses, NoInterpolationAcrossALargeGap) {
    PoseTrack track;
    track.poses.push_back({0.0, Pose(0.0, {0, 0, 0})});
    track.poses.push_back({2.0, Pose(1.0, {2, 0, 0})});
    EXPECT_FALSE(PoseAt(track, 1.0, 0.02, 0.5));
    EXPECT_TRUE(PoseAt(track, 1.0, 0.02, 2.5));  // the gap is allowed then
    // Close to one of the bracketing poses: that pose.
    EXPECT_TRUE(PoseAt(track, 0.01, 0.02, 0.5)->isApprox(track.poses[0].pose));
    EXPECT_TRUE(PoseAt(track, 1.99, 0.02, 0.5)->isApprox(track.poses[1].pose));
}

TEST(Poses, ComposeTrackAppliesBodyToCamera) {
    PoseTrack body;
    body.poses.push_back({0.0, Pose(M_PI / 2, {1, 0, 0})});
    Eigen::Isometry3d T_body_camera = Pose(0.0, {0.5, 0, 0.2});
    const PoseTrack camera = ComposeTrack(body, T_body_camera);
    ASSERT_EQ(camera.poses.size(), 1u);
    // The camera sits 0.5 m along the body's x axis, which points along world y after the turn.
    EXPECT_TRUE(camera.poses[0].pose.translation().isApprox(Eigen::Vector3d(1, 0.5, 0.2), 1e-12));
}

TEST(Poses, LoadTimesReadsAndChecksTimestamps) {
    const TempDir dir("poses");
    const auto times = LoadTimes(dir.Write("times.txt", "# t\n0.5\n\n0.75\n1e3\n"));
    EXPECT_EQ(times, (std::vector<double>{0.5, 0.75, 1000.0}));
    EXPECT_THROW(LoadTimes(dir.Write("a.txt", "0.5\n0.5\n")), InputError);
    try {
        LoadTimes(dir.Write("b.txt", "0.5\n0.6 0.7\n"));
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("b.txt:2: expected 1 timestamp"), std::string::npos);
    }
    try {
        LoadTimes(dir.Write("c.txt", "0.5\n0.4\n"));
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("c.txt:2: time 0.4"), std::string::npos);
    }
    try {
        LoadTimes(dir.Write("d.txt", "x\n"));
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("d.txt:1: field 'time' is not a number"),
                  std::string::npos);
    }
}

}  // namespace
}  // namespace dynobs
