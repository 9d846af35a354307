#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "dynobs/io/dataset.hpp"
#include "dynobs/io/errors.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {
namespace fs = std::filesystem;

using test::TempDir;

PinholeCamera SmallCamera() {
    PinholeCamera c;
    c.fx = c.fy = 60.0;
    c.cx = 31.5;
    c.cy = 23.5;
    c.width = 64;
    c.height = 48;
    c.baseline_m = 0.1;
    return c;
}

cv::Mat RandomImage(const cv::Size& size, int type, unsigned seed) {
    cv::Mat image(size, type);
    cv::theRNG().state = seed;
    cv::randu(image, 0, 256);
    return image;
}

Eigen::Isometry3d Pose(double yaw_rad, const Eigen::Vector3d& t) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = t;
    return T;
}

/// n frames at t = 0.1 i of random images of the small camera, written with DatasetWriter.
void WriteSmallDataset(const TempDir& dir, int n, int type = CV_8UC1) {
    DatasetWriter writer(dir.dir(), SmallCamera());
    const cv::Size size(64, 48);
    for (int i = 0; i < n; ++i)
        writer.Add(0.1 * i, RandomImage(size, type, 2u * i + 1u),
                   RandomImage(size, type, 2u * i + 2u), Pose(0.1 * i, {0.5 * i, 0, 1}));
    writer.Finish();
}

std::string Frame(int i) {
    char name[16];
    std::snprintf(name, sizeof(name), "%06d.png", i);
    return name;
}

/// Calls fn() and expects an InputError whose message contains every part.
template <typename Fn>
void ExpectInputError(Fn fn, const std::vector<std::string>& parts) {
    try {
        fn();
        ADD_FAILURE() << "no error, expected " << parts.front();
    } catch (const InputError& e) {
        for (const std::string& part : parts)
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
}

void ExpectOpenError(const TempDir& dir, const std::vector<std::string>& parts,
                     const DatasetOptions& options = {}) {
    ExpectInputError([&] { StereoDataset::Open(dir.dir(), options); }, parts);
}

TEST(Dataset, OptionDefaultsArePaperValuesAndValid) {
    const DatasetOptions options;
    EXPECT_EQ(options.pose_tolerance_s, 0.02);
    EXPECT_EQ(options.max_pose_gap_s, 0.5);
    EXPECT_FALSE(options.skip_frames_without_pose);
    EXPECT_EQ(Validate(options), "");
}

TEST(Dataset, ValidateRejectsEachBadOption) {
    DatasetOptions options;
    options.pose_tolerance_s = -0.01;
    EXPECT_NE(Validate(options).find("pose_tolerance_s"), std::string::npos);
    options.pose_tolerance_s = std::nan("");
    EXPECT_NE(Validate(options).find("pose_tolerance_s"), std::string::npos);
    options = DatasetOptions{};
    options.max_pose_gap_s = 0.0;
    EXPECT_NE(Validate(options).find("max_pose_gap_s"), std::string::npos);
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 2);
    ExpectOpenError(dir, {"max_pose_gap_s"}, options);
}

TEST(Dataset, WriteThenReadGivesTheSameFrames) {
    for (const int type : {CV_8UC1, CV_8UC3}) {
        const TempDir dir("dataset");
        WriteSmallDataset(dir, 3, type);
        const StereoDataset data = StereoDataset::Open(dir.dir());
        ASSERT_EQ(data.size(), 3u);
        EXPECT_FALSE(data.rectifies());
        EXPECT_EQ(data.skipped_frames(), 0u);
        const PinholeCamera expected = SmallCamera();
        for (size_t i = 0; i < 3; ++i) {
            const StereoFrame f = data.Frame(i);
            EXPECT_EQ(f.time_s, 0.1 * static_cast<double>(i));
            EXPECT_TRUE(f.T_world_camera.isApprox(Pose(0.1 * i, {0.5 * i, 0, 1}), 1e-12));
            EXPECT_EQ(f.camera.fx, expected.fx);
            EXPECT_EQ(f.camera.cx, expected.cx);
            EXPECT_EQ(f.camera.cy, expected.cy);
            EXPECT_EQ(f.camera.width, expected.width);
            EXPECT_EQ(f.camera.height, expected.height);
            EXPECT_EQ(f.camera.baseline_m, expected.baseline_m);
            const cv::Size size(64, 48);
            const unsigned k = 2u * static_cast<unsigned>(i);
            ASSERT_EQ(f.left.type(), type);
            EXPECT_EQ(cv::norm(f.left, RandomImage(size, type, k + 1u), cv::NORM_INF), 0.0);
            EXPECT_EQ(cv::norm(f.right, RandomImage(size, type, k + 2u), cv::NORM_INF), 0.0);
        }
        EXPECT_THROW(data.Frame(3), std::out_of_range);
    }
}

TEST(Dataset, WriterRejectsBadInput) {
    const TempDir dir("dataset");
    PinholeCamera no_baseline = SmallCamera();
    no_baseline.baseline_m = 0.0;
    ExpectInputError([&] { DatasetWriter(dir.dir(), no_baseline); }, {"baseline_m"});
    DatasetWriter writer(dir.dir(), SmallCamera());
    const cv::Mat image = RandomImage({64, 48}, CV_8UC1, 1);
    ExpectInputError(
        [&] {
            writer.Add(0.0, image, RandomImage({64, 40}, CV_8UC1, 1), {});
        },
        {"64x48", "64x40"});
    ExpectInputError([&] { writer.Add(0.0, image, cv::Mat(48, 64, CV_16UC1), {}); }, {"CV_8UC1"});
    writer.Add(1.0, image, image, Eigen::Isometry3d::Identity());
    ExpectInputError([&] { writer.Add(1.0, image, image, {}); }, {"does not strictly increase"});
    writer.Finish();
    ExpectInputError([&] { DatasetWriter(dir.dir(), SmallCamera()); }, {"already holds PNG"});
}

TEST(Dataset, MissingFoldersAndFilesAreNamed) {
    {
        const TempDir dir("dataset");
        ExpectInputError([&] { StereoDataset::Open(dir.dir() + "/nope"); },
                         {"/nope: dataset folder not found"});
        ExpectOpenError(dir, {"left: folder not found"});
        fs::create_directories(dir.path / "left");
        fs::create_directories(dir.path / "right");
        ExpectOpenError(dir, {"left: no PNG images"});
    }
    for (const char* file : {"times.txt", "calib.yaml"}) {
        const TempDir dir("dataset");
        WriteSmallDataset(dir, 2);
        fs::remove(dir.path / file);
        ExpectOpenError(dir, {dir.dir() + "/" + file});
    }
}

TEST(Dataset, WithoutPosesTxtItsFramesHaveNoPoseAndItSaysSo) {
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 3);
    EXPECT_TRUE(StereoDataset::Open(dir.dir()).has_poses());
    EXPECT_TRUE(StereoDataset::Open(dir.dir()).Frame(0).has_pose);
    fs::remove(dir.path / "poses.txt");
    const StereoDataset data = StereoDataset::Open(dir.dir());
    EXPECT_FALSE(data.has_poses());
    ASSERT_EQ(data.size(), 3u);
    for (size_t i = 0; i < data.size(); ++i) EXPECT_FALSE(data.Frame(i).has_pose);
    ASSERT_EQ(data.messages().size(), 1u);
    EXPECT_NE(data.messages()[0].find("poses.txt: the poses come from the stereo odometry"),
              std::string::npos)
        << data.messages()[0];
    // A poses.txt that is there but not a file is still an error, not "no poses".
    fs::create_directories(dir.path / "poses.txt");
    ExpectOpenError(dir, {dir.dir() + "/poses.txt"});
}

TEST(Dataset, ALeftImageWithoutItsRightOneIsNamed) {
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 3);
    fs::remove(dir.path / "right" / Frame(2));
    ExpectOpenError(dir, {(dir.path / "left" / Frame(2)).string() + ": has no right image",
                          "paired by file name"});
}

TEST(Dataset, PairsAreMatchedByFileNameNotBySortedPosition) {
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 3);
    // One right image missing, one extra right file: the counts agree, the positions would not.
    fs::remove(dir.path / "right" / Frame(1));
    fs::copy_file(dir.path / "right" / Frame(2), dir.path / "right" / "000002b.png");
    ExpectOpenError(dir, {(dir.path / "left" / Frame(1)).string() + ": has no right image"});
    fs::copy_file(dir.path / "right" / Frame(0), dir.path / "right" / Frame(1));
    ExpectOpenError(dir, {(dir.path / "right" / "000002b.png").string() + ": has no left image"});
}

TEST(Dataset, CameraTaggedNamesPairTheLeftTagWithTheRightOne) {
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 2);
    for (const char* side : {"left", "right"})
        for (int i = 0; i < 2; ++i)
            fs::rename(dir.path / side / Frame(i),
                       dir.path / side /
                           ("image_" + std::to_string(i) + (side[0] == 'l' ? "_0" : "_1") + ".png"));
    const StereoDataset data = StereoDataset::Open(dir.dir());
    ASSERT_EQ(data.size(), 2u);
    EXPECT_EQ(data.Frame(1).image_name, "image_1_0.png");
    fs::remove(dir.path / "right" / "image_1_1.png");
    ExpectOpenError(dir, {"image_1_0.png: has no right image"});
}

TEST(Dataset, TimesMustMatchTheImagesAndIncrease) {
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 3);
    dir.Write("times.txt", "0\n0.1\n");
    ExpectOpenError(dir, {"times.txt: 2 timestamps but 3 image pairs"});
    dir.Write("times.txt", "0\n0.2\n0.1\n");
    ExpectOpenError(dir, {"times.txt:3: time 0.1"});
}

TEST(Dataset, CalibrationSizeMustMatchTheImages) {
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 2);
    dir.Write("calib.yaml",
              "fx: 60\nfy: 60\ncx: 31.5\ncy: 23.5\nbaseline_m: 0.1\nwidth: 640\nheight: 48\n");
    ExpectOpenError(dir, {"calib.yaml: fields 'width', 'height' (640x48)", "is 64x48"});
    // Without a size in calib.yaml the images give it.
    dir.Write("calib.yaml", "fx: 60\nfy: 60\ncx: 31.5\ncy: 23.5\nbaseline_m: 0.1\n");
    const StereoDataset data = StereoDataset::Open(dir.dir());
    EXPECT_EQ(data.camera().width, 64);
    EXPECT_EQ(data.camera().height, 48);
}

TEST(Dataset, FrameWithoutPoseIsAnErrorNamingFrameAndTime) {
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 4);
    dir.Write("poses.txt", "0 0 0 0 0 0 0 1\n0.1 0 0 0 0 0 0 1\n");
    ExpectOpenError(dir, {"poses.txt: no pose for frame", "left/000002.png", "t = 0.2",
                          "run with --skip-missing-poses"});  // the flag a user types
}

TEST(Dataset, FramesWithoutPoseCanBeSkipped) {
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 4);
    dir.Write("poses.txt", "0.09 0 0 0 0 0 0 1\n0.21 1 0 0 0 0 0 1\n");
    DatasetOptions options;
    options.skip_frames_without_pose = true;
    const StereoDataset data = StereoDataset::Open(dir.dir(), options);
    ASSERT_EQ(data.size(), 2u);
    EXPECT_EQ(data.skipped_frames(), 2u);
    ASSERT_EQ(data.messages().size(), 1u);
    EXPECT_NE(data.messages()[0].find("skipped 2 of 4 frames"), std::string::npos);
    EXPECT_DOUBLE_EQ(data.Frame(0).time_s, 0.1);
    EXPECT_NEAR(data.Frame(0).T_world_camera.translation().x(), 1.0 / 12.0, 1e-12);
    EXPECT_DOUBLE_EQ(data.Frame(1).time_s, 0.2);
    dir.Write("poses.txt", "5 0 0 0 0 0 0 1\n");
    ExpectOpenError(dir, {"poses.txt: no frame has a pose"}, options);
}

/// The first bytes of a PNG that declares width x height 8-bit grey pixels: the signature and
/// an IHDR chunk with its CRC, enough for a decoder to read the size (and no pixel data).
std::string PngHeader(std::uint32_t width, std::uint32_t height) {
    const auto be32 = [](std::uint32_t v) {
        return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                           static_cast<char>(v >> 8), static_cast<char>(v)};
    };
    const std::string ihdr = "IHDR" + be32(width) + be32(height) + std::string("\x08\x00\x00\x00\x00", 5);
    std::uint32_t crc = 0xFFFFFFFFu;  // CRC-32 of the PNG specification, bit by bit
    for (const char c : ihdr) {
        crc ^= static_cast<unsigned char>(c);
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(~crc);
}

TEST(Dataset, AnImageDeclaringMorePixelsThanOpenCvDecodesIsNamed) {
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 2);
    const StereoDataset data = StereoDataset::Open(dir.dir());
    dir.Write("right/" + Frame(1), PngHeader(100000, 100000));
    ExpectInputError([&] { data.Frame(1); }, {"right/" + Frame(1), "cannot read the image"});
}

TEST(Dataset, BadImagesAreNamedWhenTheFrameIsRead) {
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 5);
    const StereoDataset data = StereoDataset::Open(dir.dir());
    dir.Write("left/" + Frame(1), "not a png");
    {  // truncate right/000002.png to half its bytes
        const fs::path p = dir.path / "right" / Frame(2);
        fs::resize_file(p, fs::file_size(p) / 2);
    }
    cv::imwrite((dir.path / "right" / Frame(3)).string(), RandomImage({32, 48}, CV_8UC1, 9));
    cv::imwrite((dir.path / "left" / Frame(4)).string(), RandomImage({32, 24}, CV_8UC1, 9));
    cv::imwrite((dir.path / "right" / Frame(4)).string(), RandomImage({32, 24}, CV_8UC1, 9));
    EXPECT_NO_THROW(data.Frame(0));
    ExpectInputError([&] { data.Frame(1); }, {"left/" + Frame(1), "cannot read the image"});
    ExpectInputError([&] { data.Frame(2); }, {"right/" + Frame(2), "cannot read the image"});
    ExpectInputError([&] { data.Frame(3); }, {"right/" + Frame(3), "32x48 differs", "64x48"});
    ExpectInputError([&] { data.Frame(4); },
                     {"left/" + Frame(4), "does not match the camera size"});
    cv::imwrite((dir.path / "right" / Frame(0)).string(), RandomImage({64, 48}, CV_8UC3, 9));
    ExpectInputError([&] { data.Frame(0); }, {"right/" + Frame(0), "3 channels"});
}

TEST(Dataset, BodyPosesAreComposedWithBodyToCamera) {
    const TempDir dir("dataset");
    WriteSmallDataset(dir, 3);
    // Camera 0.3 m ahead of the body (body x), looking forward (camera z = body x).
    dir.Write("calib.yaml",
              "fx: 60\nfy: 60\ncx: 31.5\ncy: 23.5\nbaseline_m: 0.1\n"
              "T_body_camera: [0, 0, 1, 0.3,  -1, 0, 0, 0,  0, -1, 0, 0.8,  0, 0, 0, 1]\n");
    // Body turns from yaw 0 to yaw 90 degrees while moving 1 m along world x.
    dir.Write("poses.txt",
              "0 0 0 0 0 0 0 1\n0.2 1 0 0 0 0 0.7071067811865476 0.7071067811865476\n");
    const StereoDataset data = StereoDataset::Open(dir.dir());
    Eigen::Isometry3d T_body_camera = Eigen::Isometry3d::Identity();
    T_body_camera.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    T_body_camera.translation() = Eigen::Vector3d(0.3, 0, 0.8);
    EXPECT_TRUE(data.Frame(0).T_world_camera.isApprox(T_body_camera, 1e-12));
    // Halfway: body at x = 0.5 with yaw 45 degrees; the camera is 0.3 m along the body's x.
    const Eigen::Isometry3d mid = data.Frame(1).T_world_camera;
    const double c = std::sqrt(0.5);
    EXPECT_TRUE(mid.translation().isApprox(Eigen::Vector3d(0.5 + 0.3 * c, 0.3 * c, 0.8), 1e-9));
    EXPECT_TRUE((mid.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(c, c, 0), 1e-9));
    EXPECT_TRUE(
        data.Frame(2).T_world_camera.isApprox(Pose(M_PI / 2, {1, 0, 0}) * T_body_camera, 1e-9));
}

/// A smooth analytic texture, defined on the whole plane [grey levels].
double Texture(double u, double v) {
    return 128.0 + 22.0 * std::sin(0.31 * u + 0.11 * v) +
           22.0 * std::sin(0.07 * u - 0.37 * v + 1.0) + 22.0 * std::sin(0.23 * u + 0.29 * v + 2.0) +
           22.0 * std::sin(-0.17 * u + 0.05 * v + 3.0);
}

/// The raw image of a camera whose rectified view (R_rect, P_rect) sees Texture(u + shift, v).
cv::Mat RenderRaw(const cv::Mat& K, const cv::Mat& D, const Eigen::Matrix3d& R_rect,
                  const Eigen::Matrix<double, 3, 4>& P_rect, const cv::Size& size, double shift) {
    std::vector<cv::Point2d> raw, rect;
    for (int v = 0; v < size.height; ++v)
        for (int u = 0; u < size.width; ++u) raw.emplace_back(u, v);
    cv::Mat R, P;
    cv::eigen2cv(R_rect, R);
    cv::eigen2cv(Eigen::Matrix3d(P_rect.leftCols<3>()), P);
    cv::undistortPoints(raw, rect, K, D, R, P, cv::TermCriteria(cv::TermCriteria::COUNT, 50, 0));
    cv::Mat image(size, CV_8UC1);
    for (size_t i = 0; i < rect.size(); ++i)
        image.at<uint8_t>(static_cast<int>(i) / size.width, static_cast<int>(i) % size.width) =
            cv::saturate_cast<uint8_t>(Texture(rect[i].x + shift, rect[i].y));
    return image;
}

/// Mean |image - Texture(u + shift, v)| over the central 80 % of the image.
double TextureError(const cv::Mat& image, double shift) {
    double sum = 0.0;
    int n = 0;
    for (int v = image.rows / 10; v < image.rows * 9 / 10; ++v)
        for (int u = image.cols / 10; u < image.cols * 9 / 10; ++u, ++n)
            sum += std::abs(image.at<uint8_t>(v, u) - Texture(u + shift, v));
    return sum / n;
}

TEST(Dataset, UnrectifiedRigIsRectifiedSoRowsAlign) {
    StereoRig rig;
    rig.K1 << 300, 0, 162, 0, 300, 118, 0, 0, 1;
    rig.K2 << 305, 0, 158, 0, 304, 123, 0, 0, 1;
    rig.D1 = {-0.05, 0.01, 0.0, 0.0};
    rig.D2 = {-0.04, 0.0, 0.001, 0.0, 0.0};
    rig.R = (Eigen::AngleAxisd(0.026, Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(0.009, Eigen::Vector3d::UnitX()) *
             Eigen::AngleAxisd(0.005, Eigen::Vector3d::UnitZ()))
                .toRotationMatrix();
    rig.T = Eigen::Vector3d(-0.1, 0.003, 0.002);
    rig.width = 320;
    rig.height = 240;
    const Rectification rect = RectifyRig(rig);
    const double disparity = rect.camera.fx * rect.camera.baseline_m / 3.0;  // plane at Z = 3 m
    cv::Mat K1, K2;
    cv::eigen2cv(rig.K1, K1);
    cv::eigen2cv(rig.K2, K2);
    const cv::Size size(rig.width, rig.height);
    const cv::Mat raw_left = RenderRaw(K1, cv::Mat(rig.D1), rect.R1, rect.P1, size, 0.0);
    const cv::Mat raw_right = RenderRaw(K2, cv::Mat(rig.D2), rect.R2, rect.P2, size, disparity);

    const TempDir dir("dataset");
    fs::create_directories(dir.path / "left");
    fs::create_directories(dir.path / "right");
    cv::imwrite((dir.path / "left" / Frame(0)).string(), raw_left);
    cv::imwrite((dir.path / "right" / Frame(0)).string(), raw_right);
    dir.Write("times.txt", "10.0\n");
    dir.Write("poses.txt", "10.0 1 2 3 0 0 0 1\n");
    std::ostringstream calib;
    calib.precision(17);
    const auto list = [&](const double* v, int n) {
        calib << "[";
        for (int i = 0; i < n; ++i) calib << (i ? ", " : "") << v[i];
        calib << "]\n";
    };
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> K1r = rig.K1, K2r = rig.K2, Rr = rig.R;
    calib << "K1: ";
    list(K1r.data(), 9);
    calib << "D1: ";
    list(rig.D1.data(), 4);
    calib << "K2: ";
    list(K2r.data(), 9);
    calib << "D2: ";
    list(rig.D2.data(), 5);
    calib << "R: ";
    list(Rr.data(), 9);
    calib << "T: ";
    list(rig.T.data(), 3);
    calib << "width: 320\nheight: 240\n";
    dir.Write("calib.yaml", calib.str());

    const StereoDataset data = StereoDataset::Open(dir.dir());
    ASSERT_TRUE(data.rectifies());
    ASSERT_EQ(data.messages().size(), 1u);
    EXPECT_NE(data.messages()[0].find("cv::stereoRectify"), std::string::npos);
    EXPECT_NEAR(data.camera().baseline_m, rig.T.norm(), 1e-12);
    const StereoFrame frame = data.Frame(0);
    // Raw images are far from the rectified views; the reader's output matches them.
    EXPECT_GT(TextureError(raw_right, disparity), 10.0);
    EXPECT_LT(TextureError(frame.left, 0.0), 1.5);
    EXPECT_LT(TextureError(frame.right, disparity), 1.5);
    // The rectified camera is the raw one rotated by R1: T_world_rect = T_world_camera * R1^T.
    EXPECT_TRUE(frame.T_world_camera.linear().isApprox(rect.R1.transpose(), 1e-12));
    EXPECT_TRUE(frame.T_world_camera.translation().isApprox(Eigen::Vector3d(1, 2, 3)));

    // Control: the transposed rotation convention does not rectify these images.
    StereoRig wrong = rig;
    wrong.R.transposeInPlace();
    const RectifyMaps maps = MakeRectifyMaps(wrong);
    cv::Mat right_wrong;
    cv::remap(raw_right, right_wrong, maps.right1, maps.right2, cv::INTER_LINEAR);
    EXPECT_GT(TextureError(right_wrong, disparity), 10.0);
}

/// Median |row offset| of textured left patches found in the right image by normalised
/// cross-correlation (search +-20 rows, disparities 0..120 px).
double MedianRowOffset(const cv::Mat& left_bgr, const cv::Mat& right_bgr, int* samples) {
    cv::Mat left, right;
    cv::cvtColor(left_bgr, left, cv::COLOR_BGR2GRAY);
    cv::cvtColor(right_bgr, right, cv::COLOR_BGR2GRAY);
    std::vector<double> dy;
    const int r = 10, search = 20;
    for (int v = 60; v < left.rows - 60; v += 30) {
        for (int u = 160; u < left.cols - 60; u += 30) {
            const cv::Mat patch = left(cv::Rect(u - r, v - r, 2 * r + 1, 2 * r + 1));
            cv::Scalar mean, stddev;
            cv::meanStdDev(patch, mean, stddev);
            if (stddev[0] < 15.0) continue;
            const cv::Rect area(u - r - 120, v - r - search, 2 * r + 1 + 120,
                                2 * r + 1 + 2 * search);
            cv::Mat score;
            cv::matchTemplate(right(area), patch, score, cv::TM_CCOEFF_NORMED);
            double best = 0.0;
            cv::Point at;
            cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
            if (best > 0.9) dy.push_back(std::abs(at.y - search));
        }
    }
    *samples = static_cast<int>(dy.size());
    if (dy.empty()) return 1e9;
    std::nth_element(dy.begin(), dy.begin() + dy.size() / 2, dy.end());
    return dy[dy.size() / 2];
}

TEST(Dataset, RealBahnhofPairsAreRowAlignedAfterRectification) {
    const fs::path source = fs::path(DYNOBS_SHARED_DIR) / "data" / "eth-bahnhof-stereo";
    if (!fs::is_directory(source)) GTEST_SKIP() << "no " << source;
    const TempDir dir("dataset");
    fs::create_directories(dir.path / "left");
    fs::create_directories(dir.path / "right");
    for (int i = 0; i < 2; ++i) {
        const std::string n = "image_0000000" + std::to_string(i);
        fs::copy_file(source / "left" / (n + "_0.png"), dir.path / "left" / (n + "_0.png"));
        fs::copy_file(source / "right" / (n + "_1.png"), dir.path / "right" / (n + "_1.png"));
    }
    dir.Write("times.txt", "0.0\n0.07\n");
    dir.Write("poses.txt", "0 0 0 0 0 0 0 1\n0.07 0 0 0.1 0 0 0 1\n");
    dir.Write("calib.yaml",
              "K1: [500.68330, 0, 318.57250, 0, 500.25257, 247.11452, 0, 0, 1]\n"
              "D1: [-0.22225, 0.10381, 0, 0]\n"
              "K2: [500.80696, 0, 307.20573, 0, 500.39406, 233.52064, 0, 0, 1]\n"
              "D2: [-0.22738, 0.11823, 0, 0]\n"
              "R: [0.994584465, 0.008137584, 0.103612359, -0.008733820, 0.999947803, 0.005302095,"
              " -0.103563804, -0.006178313, 0.994603623]\n"
              "T: [-0.39996195, 0.00066913, 0.02245476]\nwidth: 640\nheight: 480\n");
    const StereoDataset data = StereoDataset::Open(dir.dir());
    ASSERT_EQ(data.size(), 2u);
    const StereoFrame frame = data.Frame(0);
    const auto start = std::chrono::steady_clock::now();
    const StereoFrame second = data.Frame(1);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "Frame() of a 640x480 colour rig pair (2 PNG reads + 2 remaps): " << ms << " ms\n";
    EXPECT_EQ(second.left.type(), CV_8UC3);
    int raw_samples = 0, rect_samples = 0;
    const double raw_dy = MedianRowOffset(
        cv::imread((dir.path / "left/image_00000000_0.png").string()),
        cv::imread((dir.path / "right/image_00000000_1.png").string()), &raw_samples);
    const double rect_dy = MedianRowOffset(frame.left, frame.right, &rect_samples);
    std::cout << "median |dy|: raw " << raw_dy << " px (" << raw_samples << " patches), rectified "
              << rect_dy << " px (" << rect_samples << " patches)\n";
    EXPECT_GE(rect_samples, 15);
    EXPECT_LE(rect_dy, 1.0);
    EXPECT_GE(raw_dy, 4.0);
}

}  // namespace
}  // namespace dynobs
