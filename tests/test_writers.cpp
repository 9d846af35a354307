#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <tuple>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/writers.hpp"
#include "frame_fixtures.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

/// Each test writes into its own fresh directory under the system temp dir, removed afterwards.
class Writers : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("dynobs_test_writers_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string Path(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

std::string ReadAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    EXPECT_TRUE(in) << path;
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

std::vector<std::string> Split(const std::string& text, char sep) {
    std::vector<std::string> parts;
    std::istringstream in(text);
    for (std::string part; std::getline(in, part, sep);) parts.push_back(part);
    return parts;
}

std::string ErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    ADD_FAILURE() << "no exception";
    return "";
}

#define EXPECT_CONTAINS(text, part)                            \
    EXPECT_NE(std::string(text).find(part), std::string::npos) \
        << "'" << (text) << "' lacks " << (part)

TEST_F(Writers, TracksCsvHasTheHeaderAndOneRowPerObjectAndFrame) {
    const FrameResult frame = test::TwoObjectFrame();
    {
        TracksCsvWriter writer(dir_.string());
        EXPECT_EQ(writer.path(), Path("tracks.csv"));
        writer.Write(3, frame);
        writer.Write(4, FrameResult{});  // no objects: no rows
        writer.Write(5, frame);
    }
    const std::vector<std::string> lines = Split(ReadAll(Path("tracks.csv")), '\n');
    ASSERT_EQ(lines.size(), 5u);
    EXPECT_EQ(lines[0],
              "frame,time,track_id,class,x,y,z,vx,vy,num_points,min_x,min_y,min_z,max_x,max_y,"
              "max_z");
    EXPECT_EQ(lines[1],
              "3,12.2500,7,static,1.1000,2.2000,1.0000,0.0000,0.0000,2,1.0000,2.0000,"
              "0.5000,1.2000,2.4000,1.5000");
    // Moving: Kalman x-y, centroid z, the filter's velocity.
    EXPECT_EQ(lines[2],
              "3,12.2500,12,dynamic,-2.4000,0.6500,1.0000,1.2500,-0.5000,2,-3.0000,"
              "0.5000,0.2000,-2.0000,0.7000,1.8000");
    EXPECT_EQ(lines[3].substr(0, 16), "5,12.2500,7,stat");
    EXPECT_EQ(Split(lines[4], ',').size(), 16u);
}

TEST_F(Writers, TracksCsvNamesTheFileItCannotCreate) {
    const std::string missing = Path("no/such/dir");
    EXPECT_CONTAINS(ErrorOf([&] { TracksCsvWriter writer(missing); }), missing + "/tracks.csv");
    EXPECT_THROW(TracksCsvWriter{missing}, InputError);
}

TEST_F(Writers, WriteFileReplacesTheFileWholeThroughAHiddenPartialFile) {
    EXPECT_EQ(PartialPath(Path("a.json")), Path(".a.json.partial"));
    WriteFile(Path("a.json"), "first");
    WriteFile(Path("a.json"), "second, longer");
    EXPECT_EQ(ReadAll(Path("a.json")), "second, longer");
    EXPECT_FALSE(fs::exists(Path(".a.json.partial")));
    EXPECT_CONTAINS(ErrorOf([&] { WriteFile(Path("nodir/a.json"), "x"); }), Path("nodir/a.json"));
}

TEST_F(Writers, AppendOnlyFileTruncatesWritesItsHeaderAndAppendsChunksAtOnce) {
    std::ofstream(Path("log.csv")) << "an earlier run's rows\n";
    AppendOnlyFile file(Path("log.csv"), "a,b\n");
    file.Append("1,2\n");
    EXPECT_EQ(ReadAll(Path("log.csv")), "a,b\n1,2\n");  // on disk while still open
    file.Append("3,4\n");
    EXPECT_EQ(ReadAll(Path("log.csv")), "a,b\n1,2\n3,4\n");
    EXPECT_CONTAINS(ErrorOf([&] { AppendOnlyFile bad(Path("nodir/x.csv"), ""); }),
                    Path("nodir/x.csv"));
}

TEST_F(Writers, TracksCsvAppendsEachFrameWhole) {
    const FrameResult frame = test::TwoObjectFrame();
    TracksCsvWriter writer(dir_.string());
    writer.Write(0, frame);
    // Read while the writer is open: every frame is on disk as whole lines, nothing buffered.
    const std::string text = ReadAll(Path("tracks.csv"));
    EXPECT_EQ(Split(text, '\n').size(), 3u);
    EXPECT_EQ(text.back(), '\n');
}

GridLayer TestLayer(int width, int height, unsigned seed) {
    GridLayer layer;
    layer.width = width;
    layer.height = height;
    layer.resolution_m = 0.05;
    layer.origin_x_m = -3.25;
    layer.origin_y_m = 1.0 / 3.0;
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> cost(0, 254);
    layer.cost.resize(static_cast<size_t>(width * height));
    for (auto& c : layer.cost) c = static_cast<std::uint8_t>(cost(rng));
    return layer;
}

/// The PGM header and pixel rows of a P5 file written without comments.
struct Pgm {
    int width{0}, height{0}, max_value{0};
    std::string pixels;
};
Pgm ParsePgm(const std::string& bytes) {
    std::istringstream in(bytes);
    std::string magic;
    Pgm pgm;
    in >> magic >> pgm.width >> pgm.height >> pgm.max_value;
    EXPECT_EQ(magic, "P5");
    in.get();  // the single whitespace after the max value
    pgm.pixels = bytes.substr(static_cast<size_t>(in.tellg()));
    return pgm;
}

TEST_F(Writers, GridMapPgmPutsTheHighestYOnTopAndMapsFreeToWhite) {
    GridLayer layer = TestLayer(3, 2, 1);
    layer.cost = {0,   127, 254,  // iy 0: the bottom image row
                  255, 60,  200};
    WriteGridMap(Path("map"), layer);
    const Pgm pgm = ParsePgm(ReadAll(Path("map.pgm")));
    EXPECT_EQ(pgm.width, 3);
    EXPECT_EQ(pgm.height, 2);
    EXPECT_EQ(pgm.max_value, 255);
    ASSERT_EQ(pgm.pixels.size(), 6u);
    const auto pixel = [&](int row, int col) {
        return static_cast<int>(static_cast<unsigned char>(pgm.pixels[row * 3 + col]));
    };
    EXPECT_EQ(pixel(1, 0), 255);  // cost 0 at (0, 0): free, white, bottom-left
    EXPECT_EQ(pixel(1, 2), 0);    // lethal: black
    EXPECT_EQ(pixel(1, 1), 127);
    EXPECT_EQ(pixel(0, 0), 0);  // above lethal is written as lethal
    // map_server reads occupancy (255 - pixel) / 255, which must be cost / 254 to half a level.
    for (int iy = 0; iy < 2; ++iy)
        for (int ix = 0; ix < 3; ++ix) {
            const int cost = std::min<int>(layer.cost[static_cast<size_t>(iy * 3 + ix)], 254);
            EXPECT_NEAR((255 - pixel(1 - iy, ix)) / 255.0, cost / 254.0, 0.5 / 255.0);
        }
}

TEST_F(Writers, GridMapYamlFollowsTheMapServerConvention) {
    const GridLayer layer = TestLayer(40, 30, 2);
    WriteGridMap(Path("costs"), layer);
    const YAML::Node yaml = YAML::LoadFile(Path("costs.yaml"));
    EXPECT_EQ(yaml["image"].as<std::string>(), "costs.pgm");  // relative to the YAML file
    EXPECT_EQ(yaml["resolution"].as<double>(), 0.05);
    ASSERT_EQ(yaml["origin"].size(), 3u);
    EXPECT_EQ(yaml["origin"][0].as<double>(), -3.25);
    EXPECT_EQ(yaml["origin"][1].as<double>(), 1.0 / 3.0);
    EXPECT_EQ(yaml["origin"][2].as<double>(), 0.0);
    EXPECT_EQ(yaml["mode"].as<std::string>(), "trinary");
    EXPECT_EQ(yaml["negate"].as<int>(), 0);
    EXPECT_EQ(yaml["occupied_thresh"].as<double>(), 0.65);
    EXPECT_EQ(yaml["free_thresh"].as<double>(), 0.196);
    // A naive re-rendering of the whole image: row r shows cell row height - 1 - r.
    const Pgm pgm = ParsePgm(ReadAll(Path("costs.pgm")));
    ASSERT_EQ(pgm.pixels.size(), layer.cost.size());
    for (int r = 0; r < 30; ++r)
        for (int ix = 0; ix < 40; ++ix) {
            const int cost = layer.cost[static_cast<size_t>((29 - r) * 40 + ix)];
            const int rounded = static_cast<int>(255 - std::lround(cost * 255.0 / 254.0));
            const int expected = rounded == kUnknownPixel ? kUnknownPixel - 1 : rounded;
            ASSERT_EQ(static_cast<unsigned char>(pgm.pixels[static_cast<size_t>(r * 40 + ix)]),
                      expected);
        }
}

/// map_server's trinary rule on a pixel: +1 occupied, 0 free, -1 unknown.
int MapServerReads(int pixel, const YAML::Node& yaml) {
    const double p = yaml["negate"].as<int>() ? pixel / 255.0 : (255 - pixel) / 255.0;
    if (p > yaml["occupied_thresh"].as<double>()) return 1;
    if (p < yaml["free_thresh"].as<double>()) return 0;
    return -1;
}

TEST_F(Writers, GridMapWritesNeverObservedCellsAsUnknownForMapServer) {
    GridLayer layer = TestLayer(4, 1, 5);
    layer.cost = {0, 0, 254, 30};
    layer.observed = {0, 1, 1, 0};  // unknown, seen free, seen lethal, unseen but with a cost
    WriteGridMap(Path("seen"), layer);
    const YAML::Node yaml = YAML::LoadFile(Path("seen.yaml"));
    const Pgm pgm = ParsePgm(ReadAll(Path("seen.pgm")));
    ASSERT_EQ(pgm.pixels.size(), 4u);
    const auto pixel = [&](size_t i) { return static_cast<unsigned char>(pgm.pixels[i]); };
    EXPECT_EQ(pixel(0), 205);
    EXPECT_EQ(MapServerReads(pixel(0), yaml), -1);
    EXPECT_EQ(MapServerReads(pixel(1), yaml), 0);
    EXPECT_EQ(MapServerReads(pixel(2), yaml), 1);
    EXPECT_EQ(MapServerReads(pixel(3), yaml), 0);  // a predicted cost is written as that cost
    // Known costs keep the classes they had before unknown existed; 205 means unknown only.
    GridLayer ramp = TestLayer(255, 1, 6);
    for (int c = 0; c <= 254; ++c) ramp.cost[static_cast<size_t>(c)] = static_cast<std::uint8_t>(c);
    WriteGridMap(Path("ramp"), ramp);
    const Pgm all = ParsePgm(ReadAll(Path("ramp.pgm")));
    for (int c = 0; c <= 254; ++c) {
        const int v = static_cast<unsigned char>(all.pixels[static_cast<size_t>(c)]);
        EXPECT_NE(v, 205) << "cost " << c;
        EXPECT_EQ(MapServerReads(v, yaml), c < 50 ? 0 : c < 165 ? -1 : 1) << "cost " << c;
    }
}

TEST_F(Writers, GridWritersNameTheFileTheyCannotWriteAndRejectBadLayers) {
    const GridLayer layer = TestLayer(4, 4, 3);
    EXPECT_CONTAINS(ErrorOf([&] { WriteGridMap(Path("nodir/map"), layer); }),
                    Path("nodir/map.pgm"));
    EXPECT_CONTAINS(ErrorOf([&] { WriteGridRaw(Path("nodir/x.grid"), layer); }),
                    Path("nodir/x.grid"));
    GridLayer bad = layer;
    bad.cost.pop_back();
    EXPECT_THROW(WriteGridMap(Path("bad"), bad), std::invalid_argument);
    EXPECT_THROW(WriteGridRaw(Path("bad.grid"), bad), std::invalid_argument);
}

TEST_F(Writers, GridRawRoundTripsAndHasTheDocumentedLayout) {
    const GridLayer layer = TestLayer(37, 23, 4);
    WriteGridRaw(Path("layer.grid"), layer);
    const std::string bytes = ReadAll(Path("layer.grid"));
    ASSERT_EQ(bytes.size(), 40u + 37u * 23u);
    EXPECT_EQ(bytes.substr(0, 4), "DGRD");
    EXPECT_EQ(bytes[4], 1);  // version, little-endian
    EXPECT_EQ(bytes[8], 37);
    EXPECT_EQ(bytes[12], 23);
    double resolution = 0.0;
    std::memcpy(&resolution, bytes.data() + 16, 8);  // this test assumes a little-endian host
    EXPECT_EQ(resolution, 0.05);
    EXPECT_EQ(static_cast<std::uint8_t>(bytes[40 + 5 * 37 + 11]), layer.cost[5 * 37 + 11]);
    const GridLayer back = ReadGridRaw(Path("layer.grid"));
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(back.resolution_m, layer.resolution_m);
    EXPECT_EQ(back.origin_x_m, layer.origin_x_m);
    EXPECT_EQ(back.origin_y_m, layer.origin_y_m);
    EXPECT_EQ(back.cost, layer.cost);
}

TEST_F(Writers, GridRawReaderRejectsBrokenFilesNamingThem) {
    WriteGridRaw(Path("good.grid"), TestLayer(8, 8, 5));
    const std::string good = ReadAll(Path("good.grid"));
    const auto write = [&](const std::string& name, const std::string& bytes) {
        std::ofstream(Path(name), std::ios::binary) << bytes;
        return Path(name);
    };
    std::string wrong_version = good, zero_resolution = good;
    wrong_version[4] = 2;
    std::memset(&zero_resolution[16], 0, 8);
    for (const auto& [name, bytes, message] :
         std::vector<std::tuple<std::string, std::string, std::string>>{
             {"magic.grid", "XXXX" + good.substr(4), "not a raw grid layer"},
             {"short.grid", good.substr(0, 20), "not a raw grid layer"},
             {"truncated.grid", good.substr(0, good.size() - 1), "8 x 8 cells"},
             {"version.grid", wrong_version, "version 2"},
             {"resolution.grid", zero_resolution, "resolution_m"}}) {
        const std::string path = write(name, bytes);
        const std::string error = ErrorOf([&] { ReadGridRaw(path); });
        EXPECT_CONTAINS(error, path);
        EXPECT_CONTAINS(error, message);
    }
    EXPECT_CONTAINS(ErrorOf([&] { ReadGridRaw(Path("missing.grid")); }), Path("missing.grid"));
    EXPECT_THROW(ReadGridRaw(Path("missing.grid")), InputError);
}

/// The header lines of a PLY and the bytes after end_header.
std::pair<std::vector<std::string>, std::string> ParsePly(const std::string& bytes) {
    const size_t end = bytes.find("end_header\n");
    EXPECT_NE(end, std::string::npos);
    return {Split(bytes.substr(0, end + 10), '\n'), bytes.substr(end + 11)};
}

float FloatAt(const std::string& bytes, size_t offset) {
    std::uint32_t bits = 0;
    for (size_t i = 0; i < 4; ++i)
        bits |= std::uint32_t{static_cast<unsigned char>(bytes[offset + i])} << (8 * i);
    float v = 0.f;
    std::memcpy(&v, &bits, 4);
    return v;
}

TEST_F(Writers, PlyHasTheHeaderAndOneLittleEndianVertexPerPoint) {
    const Cloud points{{1.5f, -2.f, 0.25f}, {0.f, 3.f, -1e-3f}, {7.f, 8.f, 9.f}};
    WritePly(Path("c.ply"), points, {{1, 2, 3}, {255, 0, 128}, {9, 9, 9}});
    const auto [header, body] = ParsePly(ReadAll(Path("c.ply")));
    const std::vector<std::string> expected{"ply",
                                            "format binary_little_endian 1.0",
                                            "comment dynobs, world frame [m]",
                                            "element vertex 3",
                                            "property float x",
                                            "property float y",
                                            "property float z",
                                            "property uchar red",
                                            "property uchar green",
                                            "property uchar blue",
                                            "end_header"};
    EXPECT_EQ(header, expected);
    ASSERT_EQ(body.size(), 3u * 15u);
    for (size_t i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(FloatAt(body, i * 15 + 4 * k), points[i][k]);
    EXPECT_EQ(static_cast<unsigned char>(body[15 + 12]), 255);
    EXPECT_EQ(static_cast<unsigned char>(body[15 + 14]), 128);
}

TEST_F(Writers, PlyWithoutColoursIsWhiteAndMismatchedColoursAreRejected) {
    WritePly(Path("white.ply"), {{1.f, 1.f, 1.f}}, {});
    const auto [header, body] = ParsePly(ReadAll(Path("white.ply")));
    ASSERT_EQ(body.size(), 15u);
    EXPECT_EQ(body.substr(12), std::string(3, '\xff'));
    EXPECT_THROW(WritePly(Path("x.ply"), {{1.f, 1.f, 1.f}}, {{1, 2, 3}, {4, 5, 6}}),
                 std::invalid_argument);
    EXPECT_CONTAINS(ErrorOf([&] { WritePly(Path("no/dir.ply"), {}, {}); }), Path("no/dir.ply"));
}

TEST_F(Writers, PlyWithClassesHasAUcharClassAfterTheColours) {
    WritePly(Path("k.ply"), {{1.f, 2.f, 3.f}, {4.f, 5.f, 6.f}}, {{1, 2, 3}, {4, 5, 6}}, {0, 255});
    const auto [header, body] = ParsePly(ReadAll(Path("k.ply")));
    ASSERT_EQ(header.size(), 12u);
    EXPECT_EQ(header[9], "property uchar blue");
    EXPECT_EQ(header[10], "property uchar class");
    ASSERT_EQ(body.size(), 2u * 16u);
    EXPECT_EQ(static_cast<unsigned char>(body[14]), 3);  // blue of the first vertex
    EXPECT_EQ(static_cast<unsigned char>(body[15]), 0);
    EXPECT_EQ(FloatAt(body, 16), 4.f);
    EXPECT_EQ(static_cast<unsigned char>(body[31]), 255);
    EXPECT_CONTAINS(ErrorOf([&] { WritePly(Path("y.ply"), {{1.f, 1.f, 1.f}}, {}, {1, 2}); }),
                    "2 classes for 1 points");
}

}  // namespace
}  // namespace dynobs
