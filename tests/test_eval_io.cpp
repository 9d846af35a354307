#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/ply_reader.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs/report/eval_io.hpp"

using namespace dynobs;
namespace fs = std::filesystem;

namespace {

/// A fresh temporary folder per test.
fs::path TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir =
        fs::temp_directory_path() / ("dynobs_test_eval_io_" + std::string(info->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string Write(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

/// Runs f and returns the InputError message ("" when it throws none).
template <typename F>
std::string ErrorOf(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(EvalIo, ReadsWhatWritePlyWrites) {
    const std::string path = (TempDir() / "c.ply").string();
    WritePly(path, {{1.f, 2.f, 3.f}, {-0.5f, 0.25f, 7.f}}, {{220, 40, 40}, {1, 2, 3}});
    const PlyCloud c = ReadPly(path);
    ASSERT_EQ(c.points.size(), 2u);
    EXPECT_EQ(c.points[1], Eigen::Vector3f(-0.5f, 0.25f, 7.f));
    ASSERT_EQ(c.colours.size(), 2u);
    EXPECT_EQ(c.colours[0], (std::array<std::uint8_t, 3>{220, 40, 40}));
}

TEST(EvalIo, ReadsTheClassPropertyOfWritePly) {
    const std::string path = (TempDir() / "k.ply").string();
    WritePly(path, {{1.f, 2.f, 3.f}, {4.f, 5.f, 6.f}}, {}, {3, 255});
    const PlyCloud c = ReadPly(path);
    ASSERT_EQ(c.points.size(), 2u);
    EXPECT_EQ(c.classes, (std::vector<std::uint8_t>{3, 255}));
    EXPECT_EQ(c.colours[1], (std::array<std::uint8_t, 3>{255, 255, 255}));
    WritePly(path, {{1.f, 2.f, 3.f}}, {});
    EXPECT_TRUE(ReadPly(path).classes.empty());  // no class property
}

TEST(EvalIo, ReadsTheSimulatorsStaticMapWithoutColours) {
    // The bytes of sim_writer.cpp WritePointsPly: no comment, float x y z only.
    std::string bytes =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n";
    for (int i = 0; i < 9; ++i) {
        const float v = static_cast<float>(i);
        bytes.append(reinterpret_cast<const char*>(&v), sizeof v);  // little-endian host
    }
    const std::string path = Write(TempDir() / "static_map.ply", bytes);
    const PlyCloud c = ReadPly(path);
    ASSERT_EQ(c.points.size(), 3u);
    EXPECT_EQ(c.points[2], Eigen::Vector3f(6.f, 7.f, 8.f));
    EXPECT_TRUE(c.colours.empty());
}

TEST(EvalIo, ReadsAsciiPlyWithDoublesAndExtraElements) {
    const std::string path = Write(TempDir() / "a.ply",
                                   "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\n"
                                   "property double y\nproperty double z\nproperty uchar red\n"
                                   "property uchar green\nproperty uchar blue\nelement face 0\n"
                                   "property list uchar int vertex_indices\nend_header\n"
                                   "0.5 1 2 10 20 30\n3 4 5.25 0 0 255\n");
    const PlyCloud c = ReadPly(path);
    ASSERT_EQ(c.points.size(), 2u);
    EXPECT_EQ(c.points[1], Eigen::Vector3f(3.f, 4.f, 5.25f));
    EXPECT_EQ(c.colours[1], (std::array<std::uint8_t, 3>{0, 0, 255}));
}

TEST(EvalIo, BadPlyNamesFileAndLine) {
    const fs::path dir = TempDir();
    const std::string big =
        Write(dir / "big.ply", "ply\nformat binary_big_endian 1.0\nelement vertex 1\nend_header\n");
    EXPECT_NE(ErrorOf([&] { ReadPly(big); }).find("big.ply:2: unsupported PLY format"),
              std::string::npos);
    const std::string ascii = Write(dir / "t.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n1 2 3\n1 2\n");
    EXPECT_NE(ErrorOf([&] { ReadPly(ascii); }).find("t.ply:9: expected 3 numbers"),
              std::string::npos);
    std::string truncated =
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n";
    truncated += std::string(12, '\0');
    const std::string bin = Write(dir / "b.ply", truncated);
    EXPECT_NE(ErrorOf([&] { ReadPly(bin); }).find("b.ply: vertex 1: truncated"), std::string::npos);
    EXPECT_NE(ErrorOf([&] { ReadPly((dir / "none.ply").string()); }).find("cannot open"),
              std::string::npos);
}

TEST(EvalIo, PfmRoundTripMarksInfiniteAsInvalid) {
    const std::string path = (TempDir() / "d.pfm").string();
    cv::Mat d(2, 3, CV_32FC1, cv::Scalar(4.5f));
    d.at<float>(1, 2) = std::numeric_limits<float>::infinity();
    d.at<float>(0, 1) = 7.f;
    ASSERT_TRUE(cv::imwrite(path, d));
    const DisparityImage image = LoadPfmDisparity(path);
    ASSERT_EQ(image.width, 3);
    ASSERT_EQ(image.height, 2);
    EXPECT_FLOAT_EQ(image.at(1, 0), 7.f);  // orientation kept: row 0 is the top
    EXPECT_FLOAT_EQ(image.at(0, 1), 4.5f);
    EXPECT_FLOAT_EQ(image.at(2, 1), 0.f);
}

TEST(EvalIo, DecodesPfmBytesAsLoadReadsTheFile) {
    const std::string path = (TempDir() / "d.pfm").string();
    ASSERT_TRUE(cv::imwrite(path, cv::Mat(2, 3, CV_32FC1, cv::Scalar(4.5f))));
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(DecodePfmDisparity(bytes, "mem.pfm").values, LoadPfmDisparity(path).values);
    EXPECT_EQ(ErrorOf([] { DecodePfmDisparity("", "mem.pfm"); }),
              "mem.pfm: not a PFM image: it does not start with 'Pf' or 'PF'");
    EXPECT_EQ(ErrorOf([] { DecodePfmDisparity("P5\n1 1\n255\n\x01", "mem.pfm"); }),
              "mem.pfm: not a PFM image: it does not start with 'Pf' or 'PF'");
}

TEST(EvalIo, StreamReadersNameTheGivenName) {
    std::istringstream tracks(std::string(TracksCsvWriter::kHeader) + "\nx\n");
    EXPECT_EQ(ErrorOf([&] { ReadTrackRows(tracks, "mem.csv"); }),
              "mem.csv:2: expected 16 fields, got 1");
    std::istringstream objects("");
    EXPECT_NE(ErrorOf([&] { ReadGtAgents(objects, "mem.csv"); }).find("mem.csv: empty file"),
              std::string::npos);
    std::istringstream calib("baseline=1\n");
    EXPECT_EQ(ErrorOf([&] { ReadMiddleburyCalib(calib, "mem.txt"); }),
              "mem.txt: missing key 'cam0'");
    std::istringstream ply("ply\nformat ascii 1.0\nend_header\n");
    EXPECT_EQ(ErrorOf([&] { ReadPly(ply, "mem.ply"); }),
              "mem.ply: the vertex element has no property 'x'");
}

TEST(EvalIo, PfmWithANegativeWidthIsAnInputErrorNotAnOpenCvException) {
    // fuzz/corpus/pfm/crash-negative-width.pfm: cv::imread threw cv::Exception (size.width > 0).
    const std::string path = Write(TempDir() / "d.pfm", "Pf\n-1.0\n2 2\n1.0\nA(\0\0A");
    EXPECT_EQ(ErrorOf([&] { LoadPfmDisparity(path); }),
              path + ": not a PFM image: width and height must be integers in [1, 999999], got "
                     "'-1.0'");
}

TEST(EvalIo, PfmDeclaringMorePixelsThanItHoldsIsRejectedBeforeDecoding) {
    // fuzz/corpus/pfm/oom-huge-size.pfm: 30 bytes made OpenCV allocate 2.4 GB.
    EXPECT_EQ(ErrorOf([] { DecodePfmDisparity("Pf\n777 777777\n-1\n\x01\x02", "mem.pfm"); }),
              "mem.pfm: not a PFM image: the header declares 777 x 777777 pixels (2417330916 "
              "bytes), the file holds 2");
    EXPECT_EQ(ErrorOf([] { DecodePfmDisparity("Pf\n2 1\n0\n12345678", "mem.pfm"); }),
              "mem.pfm: not a PFM image: the scale is 0");
    EXPECT_EQ(ErrorOf([] { DecodePfmDisparity("Pf\n1 -1\n-1\n1234", "mem.pfm"); }),
              "mem.pfm: not a PFM image: width and height must be integers in [1, 999999], got "
              "'-1'");
}

TEST(EvalIo, MiddleburyCalibInMillimetres) {
    const std::string path = Write(TempDir() / "calib.txt",
                                   "cam0=[542.019 0 541.836; 0 542.019 255.198; 0 0 1]\n"
                                   "cam1=[542.019 0 541.836; 0 542.019 255.198; 0 0 1]\ndoffs=0\n"
                                   "baseline=59.5549\nwidth=941\nheight=490\nndisp=941\n");
    const MiddleburyCalib c = LoadMiddleburyCalib(path);
    EXPECT_DOUBLE_EQ(c.fx, 542.019);
    EXPECT_DOUBLE_EQ(c.cy, 255.198);
    EXPECT_NEAR(c.baseline_m, 0.0595549, 1e-12);
    EXPECT_EQ(c.width, 941);
    EXPECT_EQ(c.ndisp, 941);
    const std::string bad = Write(TempDir() / "bad.txt", "cam0=[1 0 2; 0 1]\nbaseline=1\n");
    EXPECT_NE(ErrorOf([&] { LoadMiddleburyCalib(bad); }).find("bad.txt:1: field 'cam0'"),
              std::string::npos);
}

TEST(EvalIo, TracksAndGroundTruthRows) {
    const fs::path dir = TempDir();
    const std::string tracks = Write(
        dir / "tracks.csv", std::string(TracksCsvWriter::kHeader) +
                                "\n3,0.15,7,person,1.5,-2,0.9,0.5,0.25,120,1,-2.2,0,2,-1.8,1.8\n");
    const std::vector<TrackRow> t = LoadTrackRows(tracks);
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].frame, 3);
    EXPECT_EQ(t[0].track_id, 7);
    EXPECT_EQ(t[0].object_class, "person");
    EXPECT_EQ(t[0].velocity, Eigen::Vector2d(0.5, 0.25));
    const std::string header = "frame,time,id,class,x,y,z,vx,vy,visible_fraction,in_fov\n";
    const std::string gt =
        Write(dir / "objects.csv", header + "0,0.000000,1,person,2,1,0.9,1,0,0.750,1\n");
    const std::vector<GtAgentRow> g = LoadGtAgents(gt);
    ASSERT_EQ(g.size(), 1u);
    EXPECT_EQ(g[0].kind, "person");
    EXPECT_DOUBLE_EQ(g[0].visible_fraction, 0.75);
    EXPECT_TRUE(g[0].in_fov);
    const std::string bad = Write(dir / "bad.csv", header +
                                                       "0,0,1,person,2,1,0.9,1,0,0.5,1\n"
                                                       "1,0,1,person,x,1,0.9,1,0,0.5,1\n");
    EXPECT_NE(ErrorOf([&] { LoadGtAgents(bad); }).find("bad.csv:3: field 'x'"), std::string::npos);
    const std::string wrong = Write(dir / "wrong.csv", "frame,id,x,y\n");
    EXPECT_NE(ErrorOf([&] { LoadGtAgents(wrong); }).find("wrong.csv:1: expected the header"),
              std::string::npos);
}
