/// `dynobs sim --bag` and `dynobs run` on bags as a user runs them (docs/ros.md, "Bags"): a
/// rendered scenario played from its folder and from its bag gives the same tracks.csv byte for
/// byte; a bag without the world frame runs on the stereo odometry; --out-bag holds the results.
#include <dynobs_msgs/TrackedObjectArray.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <signal.h>
#include <tf2_msgs/TFMessage.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "crossing_scenario.hpp"
#include "dynobs_ros/bag_file.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::ReadFile;
using test::RunCli;
using test::TempDir;

constexpr int kFrames = test::kCrossingFrames;
using test::PersonTrack;

/// The scenario rendered into DIR/data and DIR/NAME (--bag) with `flags`; DIR/NAME.
fs::path Render(const TempDir& dir, const std::string& name, const std::string& flags = "") {
    return test::RenderCrossing(dir, "--bag", name, flags);
}

/// `dynobs run INPUT --out DIR/OUT` with `flags`; the run folder.
fs::path RunInto(const TempDir& dir, const std::string& input, const std::string& out,
                 const std::string& flags = "") {
    const CliResult r =
        RunCli("run " + input + " --out " + dir.dir() + "/" + out + " --pictures-every 0 " + flags);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir.path / out;
}

int Lines(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(CliBags, RoundTripGivesTheFolderRunsTracksByteForByte) {
    const TempDir dir("cli_bags");
    const fs::path bag = Render(dir, "crossing.bag");
    const std::string data = dir.dir() + "/data";
    const std::string folder_tracks = ReadFile(RunInto(dir, data, "folder") / "tracks.csv");
    ASSERT_GT(Lines(folder_tracks), kFrames) << folder_tracks;  // a moving person and the walls
    EXPECT_NE(folder_tracks.find(",dynamic,"), std::string::npos) << folder_tracks;
    const fs::path from_bag = RunInto(dir, bag.string(), "bag");
    EXPECT_EQ(ReadFile(from_bag / "tracks.csv"), folder_tracks);
    EXPECT_EQ(ReadFile(from_bag / "poses_estimated.txt"),
              ReadFile(dir.path / "folder" / "poses_estimated.txt"));
    // --loop plays the bag again (Rewind).
    const std::string looped =
        ReadFile(RunInto(dir, bag.string(), "loop", "--loop 2") / "summary.json");
    EXPECT_NE(looped.find("\"num_frames\": 60"), std::string::npos) << looped;
}

TEST(CliBags, CompressedRoundTripIsByteIdenticalToo) {  // PNG is lossless
    const TempDir dir("cli_bags");
    const fs::path bag = Render(dir, "png.bag", "--compressed");
    const std::string folder_tracks =
        ReadFile(RunInto(dir, dir.dir() + "/data", "folder") / "tracks.csv");
    const fs::path from_bag =
        RunInto(dir, bag.string(), "bag",
                "--left-topic /stereo/left/image_rect/compressed --right-topic "
                "/stereo/right/image_rect/compressed");
    EXPECT_EQ(ReadFile(from_bag / "tracks.csv"), folder_tracks);
}

TEST(CliBags, PeopleTopicGivesTheBoxesOfTheFoldersDetectionsCsv) {
    const TempDir dir("cli_bags");
    const fs::path bag = Render(dir, "people.bag");
    const std::string config = test::FileDetectorConfig(dir);
    const std::string folder_tracks =
        ReadFile(RunInto(dir, dir.dir() + "/data", "folder", "--config " + config) / "tracks.csv");
    EXPECT_NE(folder_tracks.find(",person,"), std::string::npos) << folder_tracks;
    const fs::path from_bag =
        RunInto(dir, bag.string(), "bag", "--people-topic /stereo/left/people");
    EXPECT_EQ(ReadFile(from_bag / "tracks.csv"), folder_tracks);
}

TEST(CliBags, WithoutTheWorldFrameInTfTheStereoOdometryMakesThePoses) {
    const TempDir dir("cli_bags");
    const fs::path bag = Render(dir, "crossing.bag");
    const CliResult r = RunCli("run " + bag.string() + " --world-frame map --out " + dir.dir() +
                               "/own --pictures-every 0");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("no transform 'map' -> 'stereo_left_optical' in /tf, /tf_static: the "
                            "poses come from the stereo odometry"),
              std::string::npos)
        << r.output;
    EXPECT_TRUE(fs::exists(dir.path / "own" / "odometry.csv"));
    EXPECT_NE(ReadFile(dir.path / "own" / "summary.json").find("\"source\": \"stereo\""),
              std::string::npos);
}


TEST(CliBags, OutBagHoldsEveryTopicPerFrameAndTheMovingPersonNearTheGroundTruth) {
    const TempDir dir("cli_bags");
    Render(dir, "crossing.bag");
    const fs::path results = dir.path / "results.bag";
    RunInto(dir, dir.dir() + "/data", "run", "--out-bag " + results.string());
    rosbag::Bag bag(results.string());
    std::map<std::string, int> counts;
    rosbag::View all(bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections())
        EXPECT_EQ(c->header->at("callerid"), ros1::kBagWriterCallerId) << c->topic;
    for (const rosbag::MessageInstance& m : all) ++counts[m.getTopic()];
    for (const char* topic :
         {"/dynobs/tracks", "/dynobs/markers", "/dynobs/costmap/static", "/dynobs/costmap/dynamic",
          "/dynobs/costmap/uncertain", "/dynobs/costmap/aggregated", "/dynobs/cloud",
          "/dynobs/overlay", "/tf"})
        EXPECT_EQ(counts[topic], kFrames) << topic;
    const std::map<long, Eigen::Vector2d> person = PersonTrack(dir.path / "data/gt/objects.csv");
    int near = 0;
    double previous = -1.0;
    for (const rosbag::MessageInstance& m :
         rosbag::View(bag, rosbag::TopicQuery("/dynobs/tracks"))) {
        const auto tracks = m.instantiate<dynobs_msgs::TrackedObjectArray>();
        ASSERT_TRUE(tracks);
        EXPECT_EQ(tracks->header.frame_id, "world");
        const double t = tracks->header.stamp.toSec();
        EXPECT_GT(t, previous);  // one message per frame, at the image time
        previous = t;
        const Eigen::Vector2d gt = person.at(std::lround(t * 1000));
        for (const dynobs_msgs::TrackedObject& o : tracks->objects)
            near += (o.object_class == dynobs_msgs::TrackedObject::DYNAMIC ||
                     o.object_class == dynobs_msgs::TrackedObject::PERSON) &&
                    (Eigen::Vector2d(o.position.x, o.position.y) - gt).norm() < 0.5;
    }
    EXPECT_GE(near, kFrames / 3) << "frames with a moving object within 0.5 m of the person";
    for (const rosbag::MessageInstance& m :
         rosbag::View(bag, rosbag::TopicQuery(std::vector<std::string>{
                               "/dynobs/costmap/static", "/dynobs/costmap/aggregated"}))) {
        const auto grid = m.instantiate<nav_msgs::OccupancyGrid>();
        ASSERT_TRUE(grid);
        ASSERT_EQ(grid->data.size(), size_t{grid->info.width} * grid->info.height);
        for (const std::int8_t v : grid->data)
            ASSERT_TRUE(v == -1 || (v >= 0 && v <= 100)) << int(v);
    }
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("/tf"))) {
        const auto tf = m.instantiate<tf2_msgs::TFMessage>();
        ASSERT_EQ(tf->transforms.size(), 1u);
        EXPECT_EQ(tf->transforms[0].header.frame_id, "world");
        EXPECT_EQ(tf->transforms[0].child_frame_id, "dynobs_camera");
    }
}

TEST(CliBags, OutBagRefusesAFileDynobsDidNotWriteAndReplacesItsOwnOnlyWithForce) {
    const TempDir dir("cli_bags");
    Render(dir, "crossing.bag");
    const std::string data = dir.dir() + "/data", results = dir.dir() + "/results.bag";
    const std::string notes = dir.Write("notes.bag", "my notes\n");
    CliResult r = RunCli("run " + data + " --max-frames 3 --force --out " + dir.dir() +
                         "/run --out-bag " + notes);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(notes + ": exists and is not a bag that dynobs wrote"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(ReadFile(notes), "my notes\n");
    // A bag that rosbag wrote, not dynobs: refused as well.
    {
        rosbag::Bag other(dir.dir() + "/other.bag", rosbag::bagmode::Write);
        other.write("/x", ros::Time(1.0), sensor_msgs::Image());
    }
    r = RunCli("run " + data + " --max-frames 3 --force --out " + dir.dir() + "/run --out-bag " +
               dir.dir() + "/other.bag");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    const std::string run =
        "run " + data + " --max-frames 3 --out " + dir.dir() + "/run --out-bag " + results;
    ASSERT_EQ(RunCli(run).exit_code, 0);
    r = RunCli(run);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(results + ": exists (a bag that dynobs wrote); pass --force"),
              std::string::npos)
        << r.output;
    r = RunCli(run + " --force");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    for (const fs::directory_entry& e : fs::directory_iterator(dir.path))
        EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
}

/// Waits up to 20 s for `path` to exist.
bool AppearsSoon(const fs::path& path) {
    for (int i = 0; i < 400 && !fs::exists(path); ++i) usleep(50000);
    return fs::exists(path);
}

TEST(CliBags, AKilledRunLeavesNoHalfBagAndAStoppedOneAComplete) {
    const TempDir dir("cli_bags");
    const fs::path bag = Render(dir, "crossing.bag");
    const fs::path results = dir.path / "results.bag", partial = dir.path / ".results.bag.partial";
    const std::string run = "run " + bag.string() + " --loop 100 --pictures-every 0 --out-bag " +
                            results.string() + " --force --out " + dir.dir() + "/run";
    pid_t pid = test::StartCli(run, dir.path / "log1");
    ASSERT_TRUE(AppearsSoon(partial));
    kill(pid, SIGKILL);
    test::WaitCli(pid);
    EXPECT_FALSE(fs::exists(results)) << "a killed run leaves the partial bag only";
    // Removed here, so that the next run's partial file is its own: waiting on the stale one, a
    // loaded machine signalled the next run before it had started (it died of the SIGINT).
    EXPECT_TRUE(fs::remove(partial));
    // SIGINT: the run finishes the frame at hand and completes the bag of the frames so far.
    pid = test::StartCli(run, dir.path / "log2");
    ASSERT_TRUE(AppearsSoon(partial));
    usleep(500000);
    kill(pid, SIGINT);
    EXPECT_EQ(test::WaitCli(pid), 130) << ReadFile(dir.path / "log2");
    ASSERT_TRUE(fs::exists(results)) << ReadFile(dir.path / "log2");
    EXPECT_FALSE(fs::exists(partial));
    rosbag::Bag done(results.string());
    rosbag::View tracks(done, rosbag::TopicQuery("/dynobs/tracks"));
    EXPECT_GT(tracks.size(), 0u);
    EXPECT_LT(tracks.size(), 100u * kFrames);
}

}  // namespace
}  // namespace dynobs
