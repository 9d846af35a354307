/// `dynobs run` on ROS 2 recordings as a user runs it (docs/ros2.md, "Reading a ROS 2
/// recording"), the acceptance check of issue 15: a rendered scenario written as a ROS 2 MCAP
/// recording by the reference tooling (tools/ros2-reference: @mcap/core and
/// @foxglove/rosmsg2-serialization, as Foxglove writes them), played as a bare .mcap file, as a
/// rosbag2 folder and with PNG CompressedImage, gives the dataset folder's tracks.csv byte for
/// byte. Without node or the tooling's node_modules those tests skip, saying why.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "cli_runner.hpp"
#include "crossing_scenario.hpp"
#include "reference_tooling.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::ReadFile;
using test::RunCli;
using test::RunShell;
using test::TempDir;

const fs::path kTooling = test::ReferenceTooling();

/// The scenario rendered once into DIR/data, written by write-reference.mjs as DIR/rec.mcap,
/// the rosbag2 folder DIR/rosbag and, with PNG images too, DIR/png.mcap; the folder's run in
/// DIR/folder.
class CliMcap : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!test::ReferenceToolingMissing().empty()) return;
        dir_ = std::make_unique<TempDir>("cli_mcap");
        const std::string scenario = dir_->Write("scenario.yaml", test::kCrossingScenario);
        const CliResult sim =
            RunCli("sim " + scenario + " --out " + dir_->dir() + "/data --no-gt-images");
        ASSERT_EQ(sim.exit_code, 0) << sim.output;
        for (const std::string flags : {"rec.mcap", "rosbag --rosbag2-folder",
                                        "png.mcap --compressed-images --compression lz4"}) {
            const CliResult w = RunShell("node " + (kTooling / "write-reference.mjs").string() +
                                         " " + dir_->dir() + "/data " + dir_->dir() + "/" + flags);
            ASSERT_EQ(w.exit_code, 0) << w.output;
        }
        RunInto(dir_->dir() + "/data", "folder");
    }
    static void TearDownTestSuite() { dir_.reset(); }
    void SetUp() override {
        if (const std::string why = test::ReferenceToolingMissing(); !why.empty())
            GTEST_SKIP() << "SKIPPED (the ROS 2 reference tooling is needed): " << why;
        ASSERT_NE(dir_, nullptr);
    }

    /// `dynobs run INPUT --out DIR/OUT` with `flags`; the run folder.
    static fs::path RunInto(const std::string& input, const std::string& out,
                            const std::string& flags = "", std::string* output = nullptr) {
        const CliResult r = RunCli("run " + input + " --out " + dir_->dir() + "/" + out +
                                   " --pictures-every 0 " + flags);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        if (output) *output = r.output;
        return dir_->path / out;
    }
    static std::string In(const std::string& name) { return dir_->dir() + "/" + name; }
    static std::string FolderTracks() { return ReadFile(dir_->path / "folder" / "tracks.csv"); }

    static std::unique_ptr<TempDir> dir_;
};
std::unique_ptr<TempDir> CliMcap::dir_;

TEST_F(CliMcap, BareMcapGivesTheFolderRunsTracksByteForByte) {
    const std::string folder_tracks = FolderTracks();
    ASSERT_NE(folder_tracks.find(",dynamic,"), std::string::npos) << folder_tracks;
    std::string output;
    const fs::path run = RunInto(In("rec.mcap"), "bare", "", &output);
    EXPECT_NE(output.find("poses from tf 'world' -> 'stereo_left_optical'"), std::string::npos)
        << output;
    EXPECT_EQ(ReadFile(run / "tracks.csv"), folder_tracks);
    EXPECT_EQ(ReadFile(run / "poses_estimated.txt"),
              ReadFile(dir_->path / "folder" / "poses_estimated.txt"));
    const std::string looped = ReadFile(RunInto(In("rec.mcap"), "loop", "--loop 2") / "summary.json");
    EXPECT_NE(looped.find("\"num_frames\": 60"), std::string::npos) << looped;
}

TEST_F(CliMcap, Rosbag2FolderGivesTheSameTracks) {
    ASSERT_TRUE(fs::exists(dir_->path / "rosbag" / "metadata.yaml"));
    EXPECT_EQ(ReadFile(RunInto(In("rosbag"), "from_rosbag") / "tracks.csv"), FolderTracks());
}

TEST_F(CliMcap, CompressedPngImagesGiveTheSameTracks) {  // PNG is lossless
    const fs::path run = RunInto(In("png.mcap"), "png",
                                 "--left-topic /stereo/left/image_rect/compressed "
                                 "--right-topic /stereo/right/image_rect/compressed");
    EXPECT_EQ(ReadFile(run / "tracks.csv"), FolderTracks());
}

TEST_F(CliMcap, WithoutTheWorldFrameInTfTheStereoOdometryMakesThePoses) {
    std::string output;
    const fs::path run = RunInto(In("rec.mcap"), "own", "--world-frame map", &output);
    EXPECT_NE(output.find("no transform 'map' -> 'stereo_left_optical' in /tf, /tf_static: the "
                          "poses come from the stereo odometry"),
              std::string::npos)
        << output;
    EXPECT_NE(ReadFile(run / "summary.json").find("\"source\": \"stereo\""), std::string::npos);
}

TEST_F(CliMcap, MissingTopicIsAnErrorNamingTheFileAndItsImageTopics) {
    const CliResult r = RunCli("run " + In("rec.mcap") + " --left-topic /nope --out " +
                               In("nope") + " --pictures-every 0");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(In("rec.mcap") + ": topic '/nope' (--left-topic) is not in the "
                                              "recording"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("'/stereo/left/image_rect', '/stereo/right/image_rect'"),
              std::string::npos)
        << r.output;
}

TEST(CliMcapOptions, OdomTopicIsRefusedForAnInputThatIsNotARos2Recording) {
    const TempDir dir("cli_mcap_options");
    const CliResult r = RunCli("run " + dir.dir() + " --odom-topic /odom --out " + dir.dir() +
                               "/out");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--odom-topic is an option of a ROS 2 recording"), std::string::npos)
        << r.output;
}

}  // namespace
}  // namespace dynobs
