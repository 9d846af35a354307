#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynobs/io/errors.hpp"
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
    const std::vector<std::uint8_t> classes{0, 0, kNoObjectCode, 3, 3};
    EXPECT_EQ(ply.classes, classes);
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

TEST(RunClouds, ClassCodesAreTheObjectClassCodes) {
    // Written into every classified cloud: changing them breaks the clouds of earlier runs.
    EXPECT_EQ(ClassCode(ObjectClass::kStatic), 0);
    EXPECT_EQ(ClassCode(ObjectClass::kDynamic), 1);
    EXPECT_EQ(ClassCode(ObjectClass::kUncertain), 2);
    EXPECT_EQ(ClassCode(ObjectClass::kPerson), 3);
    EXPECT_EQ(kNoObjectCode, 255);
}

TEST(RunClouds, KeepThePointsOfClassStatic) {
    const test::TempDir dir("run_clouds");
    const fs::path run = dir.path;
    EXPECT_EQ(LoadRunClouds(run.string()).num_files, 0);
    fs::create_directories(run / "clouds");
    const std::uint8_t s = ClassCode(ObjectClass::kStatic), d = ClassCode(ObjectClass::kDynamic);
    WritePly((run / "clouds" / "cloud_000000.ply").string(), {{0, 0, 0}, {1, 0, 0}}, {}, {s, d});
    WritePly((run / "clouds" / "cloud_000010.ply").string(), {{2, 0, 0}, {3, 0, 0}}, {},
             {s, kNoObjectCode});
    const RunClouds c = LoadRunClouds(run.string());
    EXPECT_EQ(c.num_files, 2);
    EXPECT_EQ(c.all.size(), 4u);
    ASSERT_EQ(c.static_points.size(), 2u);
    EXPECT_EQ(c.static_points[1], Eigen::Vector3f(2, 0, 0));
}

TEST(RunClouds, TheClassIsReadFromItsPropertyNotFromTheColour) {
    // A point of class dynamic in the static colour and one of class static in the dynamic
    // colour: only the class counts, so a change of the palette cannot change the evaluation.
    const test::TempDir dir("run_clouds");
    fs::create_directories(dir.path / "clouds");
    WritePly((dir.path / "clouds" / "cloud_000000.ply").string(), {{0, 0, 0}, {1, 0, 0}},
             {ClassColour(ObjectClass::kStatic), ClassColour(ObjectClass::kDynamic)},
             {ClassCode(ObjectClass::kDynamic), ClassCode(ObjectClass::kStatic)});
    const RunClouds c = LoadRunClouds(dir.dir());
    ASSERT_EQ(c.static_points.size(), 1u);
    EXPECT_EQ(c.static_points[0], Eigen::Vector3f(1, 0, 0));
}

TEST(RunClouds, RoundTripThroughTheRunFolder) {
    const test::TempDir dir("run_clouds");
    fs::create_directories(dir.path / "clouds");
    FrameResult frame = test::TwoObjectFrame();  // points 0, 1 static; 2 none; 3, 4 dynamic
    WriteClassifiedPly((dir.path / "clouds" / "cloud_000000.ply").string(), frame);
    const RunClouds c = LoadRunClouds(dir.dir());
    EXPECT_EQ(c.num_files, 1);
    EXPECT_EQ(c.all, frame.filtered);
    EXPECT_EQ(c.static_points, (Cloud{frame.filtered[0], frame.filtered[1]}));
}

TEST(RunClouds, ACloudWithoutTheClassPropertyIsAnErrorNamingTheFile) {
    const test::TempDir dir("run_clouds");
    fs::create_directories(dir.path / "clouds");
    const std::string path = (dir.path / "clouds" / "cloud_000000.ply").string();
    WritePly(path, {{0, 0, 0}}, {ClassColour(ObjectClass::kStatic)});  // colours only
    try {
        LoadRunClouds(dir.dir());
        ADD_FAILURE() << "no error for a cloud without classes";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path + ": the vertex element has no property 'class'"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace dynobs
