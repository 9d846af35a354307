/// BagStream in-process on small synthetic bags: the options' defaults and checks, the camera_info
/// topic convention, exact stamp times, poses from tf (also at stamp 0, which tf2 reads as "the
/// latest"), the pose tolerance, Rewind and rectification.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "bag_fixtures.hpp"
#include "cli_runner.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs_ros/bag_stream.hpp"
#include "temp_dir.hpp"

namespace dynobs::ros1 {
namespace {

using test::SyntheticBag;
using test::TempDir;

BagOptions SyntheticOptions() {
    BagOptions o;
    o.left_topic = "/cam/left/image_rect";
    o.right_topic = "/cam/right/image_rect";
    return o;
}

std::vector<StereoFrame> ReadAll(BagStream& stream) {
    std::vector<StereoFrame> frames;
    while (auto f = stream.Next()) frames.push_back(std::move(*f));
    return frames;
}

TEST(BagStream, DefaultsAreTheSimulatedRecordingsTopicsAndExactStamps) {
    const BagOptions d;
    EXPECT_EQ(d.left_topic, "/stereo/left/image_rect");
    EXPECT_EQ(d.right_topic, "/stereo/right/image_rect");
    EXPECT_EQ(d.left_info(), "/stereo/left/camera_info");
    EXPECT_EQ(d.right_info(), "/stereo/right/camera_info");
    EXPECT_EQ(d.world_frame, "world");
    EXPECT_TRUE(d.people_topic.empty());
    EXPECT_FALSE(d.rectify);
    EXPECT_EQ(d.max_stereo_dt_s, 0.0);
    EXPECT_EQ(d.pose_tolerance_s, DatasetOptions{}.pose_tolerance_s);
    EXPECT_FALSE(d.skip_frames_without_pose);
    EXPECT_EQ(d.queue_size, 30);
    EXPECT_EQ(Validate(d), "");
}

TEST(BagStream, ValidateNamesTheBadField) {
    BagOptions o;
    o.right_topic = o.left_topic;
    EXPECT_NE(Validate(o).find("must differ"), std::string::npos);
    o = {};
    o.max_stereo_dt_s = -0.1;
    EXPECT_NE(Validate(o).find("max_stereo_dt_s"), std::string::npos);
    o = {};
    o.world_frame.clear();
    EXPECT_NE(Validate(o).find("world_frame"), std::string::npos);
    o = {};
    o.queue_size = 0;
    EXPECT_NE(Validate(o).find("queue_size"), std::string::npos);
}

TEST(BagStream, InfoTopicFollowsImageTransport) {
    EXPECT_EQ(InfoTopicOf("/stereo/left/image_rect"), "/stereo/left/camera_info");
    EXPECT_EQ(InfoTopicOf("/x/image_rect/compressed"), "/x/camera_info");
    EXPECT_EQ(InfoTopicOf("/image"), "/camera_info");
    EXPECT_EQ(InfoTopicOf("image"), "camera_info");
}

TEST(BagStream, StampsReadBackAsTheTimesTheyWereMadeOf) {
    // A time written as text and as a stamp must give the same double (ToSeconds).
    for (int i = 0; i < 200000; ++i) {
        const double t = i / 20.0 + 1.7e9 * (i % 2);
        ASSERT_EQ(ToSeconds(ToRosTime(t, "t")), t) << i;
    }
}

TEST(BagStream, PosesComeFromTfAtEachStampAlsoAtStampZero) {
    const TempDir dir("bag_stream");
    SyntheticBag b;
    b.start_s = 0.0;  // as a rendered scenario: tf2 takes time 0 as "the latest"
    b.Write(dir.dir() + "/zero.bag");
    BagStream stream(dir.dir() + "/zero.bag", SyntheticOptions());
    EXPECT_TRUE(stream.has_poses());
    EXPECT_EQ(stream.expected_frames(), 10u);
    const std::vector<StereoFrame> frames = ReadAll(stream);
    ASSERT_EQ(frames.size(), 10u);
    for (size_t i = 0; i < frames.size(); ++i) {
        EXPECT_EQ(frames[i].time_s, i / 20.0);
        EXPECT_TRUE(frames[i].has_pose);
        EXPECT_NEAR(frames[i].T_world_camera.translation().x(), 0.05 * static_cast<double>(i),
                    1e-12)
            << i;
    }
    // Rewind plays the same frames again.
    stream.Rewind();
    const std::vector<StereoFrame> again = ReadAll(stream);
    ASSERT_EQ(again.size(), frames.size());
    EXPECT_EQ(cv::norm(again[3].left, frames[3].left, cv::NORM_INF), 0.0);
}

TEST(BagStream, AFramePastTheLastTransformTakesItWithinTheTolerance) {
    const TempDir dir("bag_stream");
    SyntheticBag b;
    b.tf_to_s = 100.42;  // the last frame, 100.45 s, is 50 ms past the last transform (100.4 s)
    b.Write(dir.dir() + "/late.bag");
    BagOptions o = SyntheticOptions();
    o.pose_tolerance_s = 0.06;
    const std::vector<StereoFrame> frames = [&] {
        BagStream stream(dir.dir() + "/late.bag", o);
        return ReadAll(stream);
    }();
    ASSERT_EQ(frames.size(), 10u);
    EXPECT_NEAR(frames.back().T_world_camera.translation().x(), 0.05 * 8, 1e-12);
    BagStream strict(dir.dir() + "/late.bag", SyntheticOptions());  // 20 ms
    try {
        ReadAll(strict);
        FAIL() << "the last frame has no pose within 20 ms";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no pose for the frame at t = 100.45 s"),
                  std::string::npos)
            << e.what();
    }
}

TEST(BagStream, RawImagesAreRectifiedWithTheirCameraInfo) {
    const TempDir dir("bag_stream");
    SyntheticBag{}.Write(dir.dir() + "/raw.bag");
    BagOptions o = SyntheticOptions();
    o.rectify = true;
    BagStream stream(dir.dir() + "/raw.bag", o);
    bool told = false;
    for (const std::string& m : stream.messages())
        told |=
            m.find("the raw images are rectified with their K, D, R and P") != std::string::npos;
    EXPECT_TRUE(told);
    const auto frame = stream.Next();
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->left.size(), cv::Size(320, 240));
}

TEST(BagStream, ConstructorErrorsNameTheBag) {
    const TempDir dir("bag_stream");
    SyntheticBag{}.Write(dir.dir() + "/ok.bag");
    BagOptions o = SyntheticOptions();
    o.people_topic = "/people";
    try {
        BagStream stream(dir.dir() + "/ok.bag", o);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  dir.dir() +
                      "/ok.bag: topic '/people' (--people-topic) is not in the bag; its "
                      "dynobs_msgs/ImageBoxArray topics: none");
    }
}

TEST(BagStream, CorruptBytesAnywhereAreAnInputErrorNeverACrash) {
    // librosbag trusts the file's lengths and offsets; bag_check.cpp checks them first.
    const TempDir dir("bag_stream");
    SyntheticBag b;
    b.frames = 3;
    b.width = b.info_width = 64;
    b.height = 48;
    b.Write(dir.dir() + "/ok.bag");
    const std::string bytes = test::ReadFile(dir.path / "ok.bag");
    int errors = 0, played = 0;
    for (size_t at = 13; at < bytes.size(); at += 61) {
        for (const char value : {'\xff', '\x00', '\x7f'}) {
            std::string corrupt = bytes;
            corrupt[at] = value;
            std::ofstream(dir.dir() + "/bad.bag", std::ios::binary | std::ios::trunc) << corrupt;
            try {
                BagStream stream(dir.dir() + "/bad.bag", SyntheticOptions());
                ReadAll(stream);
                ++played;
            } catch (const InputError& e) {
                EXPECT_EQ(std::string(e.what()).rfind(dir.dir() + "/bad.bag: ", 0), 0u) << e.what();
                ++errors;
            }
        }
    }
    EXPECT_GT(errors, 0);
    EXPECT_GT(played, 0);  // a byte of an image or of a stamp's fraction breaks nothing
}

}  // namespace
}  // namespace dynobs::ros1
