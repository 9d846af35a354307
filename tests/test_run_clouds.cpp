#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include "dynobs/io/ply_reader.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs/report/run_clouds.hpp"
#include "dynobs/viz/palette.hpp"
#include "frame_fixtures.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

TEST(Writers, ClassifiedPlyColoursEachPointByTheClassOfItsObject) {
    const test::TempDir dir("run_clouds");
    FrameResult frame = test::TwoObjectFrame();
    frame.objects[1].object_class = ObjectClass::kPerson;
    const std::string path = (dir.path / "classes.ply").string();
    WriteClassifiedPly(path, frame);
    const PlyCloud ply = ReadPly(path);
    ASSERT_EQ(ply.points.size(), 5u);
    ASSERT_EQ(ply.colours.size(), 5u);
    const std::array<std::uint8_t, 3> expected[] = {
        ClassColour(ObjectClass::kStatic), ClassColour(ObjectClass::kStatic), kNoObjectColour,
        ClassColour(ObjectClass::kPerson), ClassColour(ObjectClass::kPerson)};
    for (size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(ply.points[i], frame.filtered[i]) << i;
        EXPECT_EQ(ply.colours[i], expected[i]) << i;
    }
}

TEST(Writers, ClassifiedPlyRejectsLabelsThatDoNotMatchTheResult) {
    const test::TempDir dir("run_clouds");
    FrameResult frame = test::TwoObjectFrame();
    frame.point_labels.pop_back();
    EXPECT_THROW(WriteClassifiedPly((dir.path / "a.ply").string(), frame), std::invalid_argument);
    frame = test::TwoObjectFrame();
    frame.point_labels[2] = 2;  // only objects 0 and 1 exist
    EXPECT_THROW(WriteClassifiedPly((dir.path / "b.ply").string(), frame), std::invalid_argument);
}

TEST(EvalIo, RunCloudsKeepStaticColouredPoints) {
    const test::TempDir dir("run_clouds");
    const fs::path run = dir.path;
    EXPECT_EQ(LoadRunClouds(run.string()).num_files, 0);
    fs::create_directories(run / "clouds");
    const auto s = ClassColour(ObjectClass::kStatic), d = ClassColour(ObjectClass::kDynamic);
    WritePly((run / "clouds" / "cloud_000000.ply").string(), {{0, 0, 0}, {1, 0, 0}}, {s, d});
    WritePly((run / "clouds" / "cloud_000010.ply").string(), {{2, 0, 0}}, {s});
    const RunClouds c = LoadRunClouds(run.string());
    EXPECT_EQ(c.num_files, 2);
    EXPECT_EQ(c.all.size(), 3u);
    ASSERT_EQ(c.static_points.size(), 2u);
    EXPECT_EQ(c.static_points[1], Eigen::Vector3f(2, 0, 0));
}

}  // namespace
}  // namespace dynobs
