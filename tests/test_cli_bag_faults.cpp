/// `dynobs run` on bad bags as a user meets them (docs/ros.md, "Bags"): each is exit status 1
/// (2 for a usage error) with a message naming the file and the topic, never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "bag_fixtures.hpp"
#include "cli_runner.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::RunCli;
using test::SyntheticBag;
using test::TempDir;

/// `dynobs run BAG --out DIR/run` with the synthetic bag's topics and `flags`.
CliResult RunBag(const TempDir& dir, const std::string& bag, const std::string& flags = "") {
    return RunCli("run " + bag + " " + test::kSyntheticTopics + " --out " + dir.dir() +
                  "/run --pictures-every 0 " + flags);
}

bool Has(const CliResult& r, const std::string& text) {
    return r.output.find(text) != std::string::npos;
}

TEST(CliBagFaults, TheSyntheticBagItselfRuns) {  // the faults below break one thing each
    const TempDir dir("bag_faults");
    const std::string bag = dir.dir() + "/ok.bag";
    SyntheticBag{}.Write(bag);
    const CliResult r = RunBag(dir, bag);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(Has(r, "10 frames; 0 left and 0 right images without a partner")) << r.output;
}

TEST(CliBagFaults, MissingTopicListsTheBagsImageTopics) {
    const TempDir dir("bag_faults");
    const std::string bag = dir.dir() + "/ok.bag";
    SyntheticBag{}.Write(bag);
    const CliResult r = RunCli("run " + bag + " --out " + dir.dir() + "/run");  // default topics
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, bag + ": topic '/stereo/left/image_rect' (--left-topic) is not in the bag"))
        << r.output;
    EXPECT_TRUE(Has(r, "'/cam/left/image_rect', '/cam/right/image_rect'")) << r.output;
    EXPECT_FALSE(fs::exists(dir.path / "run")) << "nothing is written for a bag that cannot play";
}

TEST(CliBagFaults, NoCameraInfoNamesTheInfoTopicAndItsOption) {
    const TempDir dir("bag_faults");
    const std::string bag = dir.dir() + "/no_info.bag";
    SyntheticBag b;
    b.camera_info = false;
    b.Write(bag);
    const CliResult r = RunBag(dir, bag);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, bag + ": topic '/cam/left/camera_info' (the camera_info of "
                             "/cam/left/image_rect; --left-info-topic names another)"))
        << r.output;
    EXPECT_TRUE(Has(r, "sensor_msgs/CameraInfo topics: none")) << r.output;
}

TEST(CliBagFaults, UnsynchronisableStampsTellTheNearestDifferenceAndTheFlag) {
    const TempDir dir("bag_faults");
    const std::string bag = dir.dir() + "/offset.bag";
    SyntheticBag b;
    b.right_offset_s = 0.012;
    b.Write(bag);
    CliResult r = RunBag(dir, bag);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, bag + ": /cam/left/image_rect and /cam/right/image_rect: unsynchronisable "
                             "stamps"))
        << r.output;
    EXPECT_TRUE(Has(r, "the nearest left/right stamp difference is 0.012 s")) << r.output;
    EXPECT_TRUE(Has(r, "--max-stereo-dt")) << r.output;
    // Too small a window says so too; a large enough one pairs every frame.
    r = RunBag(dir, bag, "--max-stereo-dt 0.005");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, "no left image has a right image within 0.005 s")) << r.output;
    r = RunBag(dir, bag, "--max-stereo-dt 0.02");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(Has(r, "10 frames; 0 left and 0 right images without a partner")) << r.output;
}

TEST(CliBagFaults, TruncatedBagIsAnErrorNamingTheFile) {
    const TempDir dir("bag_faults");
    const std::string whole = dir.dir() + "/whole.bag", half = dir.dir() + "/half.bag";
    SyntheticBag{}.Write(whole);
    std::ifstream in(whole, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const size_t size : {bytes.size() / 2, size_t{13}, size_t{200}}) {
        std::ofstream(half, std::ios::binary | std::ios::trunc)
            .write(bytes.data(), static_cast<long>(size));
        const CliResult r = RunBag(dir, half);
        EXPECT_EQ(r.exit_code, 1) << size << " bytes: " << r.output;
        EXPECT_TRUE(Has(r, "error: " + half + ": ")) << size << " bytes: " << r.output;
        EXPECT_TRUE(Has(r, "truncated or corrupt")) << size << " bytes: " << r.output;
    }
}

TEST(CliBagFaults, ABagWithoutItsIndexSaysHowToRepairIt) {
    // A recorder killed before it closed the bag leaves index_pos 0 in the file header.
    const TempDir dir("bag_faults");
    const std::string bag = dir.dir() + "/killed.bag";
    SyntheticBag{}.Write(bag);
    std::fstream file(bag, std::ios::in | std::ios::out | std::ios::binary);
    std::string head(4096, '\0');
    file.read(head.data(), static_cast<std::streamsize>(head.size()));
    const size_t at = head.find("index_pos=");
    ASSERT_NE(at, std::string::npos);
    file.clear();
    file.seekp(static_cast<std::streamoff>(at + 10));
    file.write("\0\0\0\0\0\0\0\0", 8);
    file.close();
    const CliResult r = RunBag(dir, bag);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, bag + ": the bag has no index (a recording that did not end cleanly?); "
                             "`rosbag reindex` repairs it"))
        << r.output;
}

TEST(CliBagFaults, AFileThatIsNotABagOrIsMissing) {
    const TempDir dir("bag_faults");
    const std::string text = dir.Write("notes.bag", "some notes, not a bag\n");
    CliResult r = RunBag(dir, text);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, text + ": not a ROS 1 bag (it does not start with '#ROSBAG V2.0'"))
        << r.output;
    r = RunBag(dir, dir.dir() + "/missing.bag");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, dir.dir() + "/missing.bag: file not found")) << r.output;
}

TEST(CliBagFaults, WrongTypeOnATopicNamesTheTopicAndBothTypes) {
    const TempDir dir("bag_faults");
    const std::string bag = dir.dir() + "/string.bag";
    SyntheticBag b;
    b.right_image_as_string = true;
    b.Write(bag);
    CliResult r = RunBag(dir, bag);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, bag + ": topic '/cam/right/image_rect' (--right-topic) has type "
                             "'std_msgs/String', expected sensor_msgs/Image or "
                             "sensor_msgs/CompressedImage"))
        << r.output;
    // A topic of another type named as the people topic, or a camera_info as an image topic.
    const std::string ok = dir.dir() + "/ok.bag";
    SyntheticBag{}.Write(ok);
    r = RunBag(dir, ok, "--people-topic /tf");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, ok + ": topic '/tf' (--people-topic) has type 'tf2_msgs/TFMessage', "
                            "expected dynobs_msgs/ImageBoxArray"))
        << r.output;
    r = RunBag(dir, ok, "--right-topic /cam/left/camera_info");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, "'/cam/left/camera_info' (--right-topic) has type 'sensor_msgs/CameraInfo'"))
        << r.output;
}

TEST(CliBagFaults, ImageSizeDifferentFromCameraInfo) {
    const TempDir dir("bag_faults");
    const std::string bag = dir.dir() + "/size.bag";
    SyntheticBag b;
    b.info_width = 300;
    b.Write(bag);
    const CliResult r = RunBag(dir, bag);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, bag + ": /cam/left/image_rect: image of 320x240 at stamp 100.000000000, but "
                             "its camera_info (/cam/left/camera_info) says 300x240"))
        << r.output;
}

TEST(CliBagFaults, FramesWithoutAPoseAreAnErrorOrSkipped) {
    const TempDir dir("bag_faults");
    const std::string bag = dir.dir() + "/gap.bag";
    SyntheticBag b;
    b.tf_from_s = 100.0;
    b.tf_to_s = 100.32;  // frames at 100.35 .. 100.45 s have no pose (beyond the tolerance)
    b.Write(bag);
    CliResult r = RunBag(dir, bag);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(Has(r, bag + ": no pose for the frame at t = 100.35 s (/cam/left/image_rect): tf "
                             "'world' -> 'cam'"))
        << r.output;
    EXPECT_TRUE(Has(r, "--skip-missing-poses")) << r.output;
    r = RunBag(dir, bag, "--skip-missing-poses");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(Has(r,
                    "7 frames; 0 left and 0 right images without a partner; 3 frames without "
                    "a pose skipped"))
        << r.output;
}

TEST(CliBagFaults, BagOptionsOnAFolderAndBagInputsAreUsageErrors) {
    const TempDir dir("bag_faults");
    for (const char* flag : {"--left-topic /a", "--world-frame map", "--rectify",
                             "--max-stereo-dt 0.01", "--people-topic /p"}) {
        const CliResult r = RunCli("run " + dir.dir() + " " + flag + " --out " + dir.dir() + "/r");
        EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.output;
        EXPECT_TRUE(
            Has(r, "is an option of a bag input, and " + dir.dir() + " is a dataset folder"))
            << r.output;
    }
    const std::string bag = dir.dir() + "/ok.bag";
    SyntheticBag{}.Write(bag);
    const CliResult r = RunBag(dir, bag, "--max-stereo-dt 2");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(Has(r, "--max-stereo-dt: max_stereo_dt_s must be in [0, 1] s")) << r.output;
}

}  // namespace
}  // namespace dynobs
