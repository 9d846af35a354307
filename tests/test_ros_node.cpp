/// The ROS node as a robot runs it (issue 14): a roscore of the test's own on a free loopback
/// port, dynobs_node remapped to the topics of a rendered scenario's bag, `rosbag play` of that
/// bag at its real rate, and the node's ~tracks read back and compared with the ground truth and
/// with `dynobs run` on the same scenario's folder. ctest runs it through tests/ros_netns.sh,
/// inside a network namespace of its own where the system allows one.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <atomic>
#include <map>
#include <mutex>

#include "cli_runner.hpp"
#include "dynobs/report/eval_io.hpp"
#include "dynobs_msgs/TrackedObjectArray.h"
#include "ros_processes.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr const char* kScenario = DYNOBS_SOURCE_DIR "/tests/data/ros_person_crossing.yaml";

/// The tracks messages the node published, by stamp.
class TracksListener {
public:
    void OnTracks(const dynobs_msgs::TrackedObjectArray::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(mutex_);
        by_stamp_[msg->header.stamp.toNSec()] = *msg;
    }
    std::map<uint64_t, dynobs_msgs::TrackedObjectArray> Received() {
        std::lock_guard<std::mutex> lock(mutex_);
        return by_stamp_;
    }

private:
    std::mutex mutex_;
    std::map<uint64_t, dynobs_msgs::TrackedObjectArray> by_stamp_;
};

/// Waits up to `timeout` for `ready`; true when it came.
template <typename F>
bool WaitUntil(F&& ready, std::chrono::duration<double> timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!ready()) {
        if (std::chrono::steady_clock::now() > end) return false;
        std::this_thread::sleep_for(50ms);
    }
    return true;
}

/// The first message stamped at time_s - 1 us or later.
template <typename Map>
auto AtTime(const Map& by_stamp, double time_s) {
    const uint64_t ns = ros::Time(time_s).toNSec();
    return by_stamp.lower_bound(ns > 1000 ? ns - 1000 : 0);
}

bool IsMovingClass(uint8_t c) {
    return c == dynobs_msgs::TrackedObject::DYNAMIC || c == dynobs_msgs::TrackedObject::PERSON;
}

TEST(RosNode, PlaysABagAndPublishesThePersonAsADynamicTrackOnItsPath) {
    test::TempDir tmp("ros_node");
    const fs::path sim = tmp.path / "sim", bag = tmp.path / "crossing.bag";
    const test::CliResult rendered =
        test::RunCli("sim " + std::string(kScenario) + " --out " + sim.string() + " --bag " +
                     bag.string() + " --no-gt-images");
    ASSERT_EQ(rendered.exit_code, 0) << rendered.output;
    // The same scenario through the CLI, for the frame-by-frame comparison below.
    const fs::path run = tmp.path / "run";
    const test::CliResult cli = test::RunCli("run " + sim.string() + " --out " + run.string());
    ASSERT_EQ(cli.exit_code, 0) << cli.output;

    const int port = test::FreeLoopbackPort();
    ASSERT_GT(port, 0);
    const std::string master = "http://127.0.0.1:" + std::to_string(port);
    setenv("ROS_MASTER_URI", master.c_str(), 1);
    setenv("ROS_IP", "127.0.0.1", 1);
    setenv("ROS_HOME", tmp.path.c_str(), 1);
    setenv("ROS_LOG_DIR", (tmp.path / "log").c_str(), 1);
    test::ChildProcess core("roscore -p " + std::to_string(port), tmp.path / "roscore.log");

    ros::M_string remappings{{"__master", master}, {"__ip", "127.0.0.1"}};
    ros::init(remappings, "dynobs_node_test", ros::init_options::NoSigintHandler);
    ASSERT_TRUE(WaitUntil([] { return ros::master::check(); }, 30s))
        << "no roscore at " << master << ": " << test::ReadFile(core.log());
    ros::NodeHandle nh;
    TracksListener listener;
    ros::Subscriber sub = nh.subscribe("/dynobs/tracks", 1000, &TracksListener::OnTracks, &listener);
    ros::AsyncSpinner spinner(1);
    spinner.start();

    test::ChildProcess node(std::string(DYNOBS_NODE) +
                                " left/image_rect:=/stereo/left/image_rect"
                                " right/image_rect:=/stereo/right/image_rect"
                                " left/camera_info:=/stereo/left/camera_info"
                                " right/camera_info:=/stereo/right/camera_info"
                                " _world_frame:=world",
                            tmp.path / "node.log");
    ASSERT_TRUE(WaitUntil([&] { return sub.getNumPublishers() > 0 || !node.Running(); }, 30s));
    ASSERT_TRUE(node.Running()) << test::ReadFile(node.log());
    // -d: after advertising, wait for the node's subscribers to connect before the first frame.
    // -r: slower under the sanitizers (scripts/sanitize.sh), whose node is several times slower.
    const char* rate = std::getenv("DYNOBS_ROS_TEST_RATE");
    test::ChildProcess play("rosbag play --quiet -d 2 -r " + std::string(rate ? rate : "1") + " " +
                                bag.string(),
                            tmp.path / "play.log");
    ASSERT_TRUE(play.WaitFor(600s)) << test::ReadFile(play.log());
    EXPECT_EQ(play.exit_code(), 0) << test::ReadFile(play.log());
    // The last frames are still in the pipeline when the player ends.
    size_t count = 0;
    WaitUntil(
        [&] {
            const size_t now = listener.Received().size();
            const bool settled = now == count && now > 0;
            count = now;
            return settled;
        },
        10s);
    std::this_thread::sleep_for(500ms);
    EXPECT_EQ(node.Stop(), 0) << test::ReadFile(node.log());
    spinner.stop();
    ros::shutdown();
    core.Stop();

    const std::map<uint64_t, dynobs_msgs::TrackedObjectArray> tracks = listener.Received();
    const std::vector<GtAgentRow> gt = LoadGtAgents((sim / "gt" / "objects.csv").string());
    const int frames = static_cast<int>(gt.size());  // one agent: a row per frame
    ASSERT_GE(frames, 100);
    EXPECT_GE(static_cast<int>(tracks.size()), frames * 9 / 10)
        << "the node dropped more than a tenth of the frames: " << test::ReadFile(node.log());

    // The person, where it is in view and visible, is a moving track within 0.3 m.
    int counted = 0, found = 0;
    for (const GtAgentRow& row : gt) {
        if (!row.in_fov || row.visible_fraction < 0.5 || row.time_s < 1.5) continue;
        const auto it = AtTime(tracks, row.time_s);
        if (it == tracks.end() || std::abs(ros::Time().fromNSec(it->first).toSec() - row.time_s) > 1e-3)
            continue;  // a frame the node dropped
        ++counted;
        for (const dynobs_msgs::TrackedObject& o : it->second.objects)
            if (IsMovingClass(o.object_class) && !o.lost &&
                std::hypot(o.position.x - row.position.x(), o.position.y - row.position.y()) <= 0.3) {
                ++found;
                break;
            }
    }
    std::printf("the person is a moving track within 0.3 m in %d of %d frames; %zu of %d frames "
                "answered\n", found, counted, tracks.size(), frames);
    ASSERT_GT(counted, 30);
    EXPECT_GE(found, counted * 6 / 10) << found << " of " << counted << " frames";

    // Frames processed in order without a drop give the CLI's tracks exactly.
    const std::vector<TrackRow> cli_tracks = LoadTrackRows((run / "tracks.csv").string());
    if (static_cast<int>(tracks.size()) == frames) {
        size_t rows = 0;
        for (const auto& [stamp, msg] : tracks) rows += msg.objects.size();
        size_t lost = 0;
        for (const auto& [stamp, msg] : tracks)
            for (const auto& o : msg.objects) lost += o.lost;
        EXPECT_EQ(rows - lost, cli_tracks.size());
        for (const TrackRow& row : cli_tracks) {
            const auto it = AtTime(tracks, row.time_s);
            ASSERT_NE(it, tracks.end()) << "no tracks message at " << row.time_s << " (last at " << ros::Time().fromNSec(tracks.rbegin()->first).toSec() << ")";
            const auto same = std::find_if(it->second.objects.begin(), it->second.objects.end(),
                                           [&](const auto& o) { return o.id == row.track_id; });
            ASSERT_NE(same, it->second.objects.end()) << "track " << row.track_id << " at " << row.time_s;
            EXPECT_NEAR(same->position.x, row.position.x(), 1e-3);
            EXPECT_NEAR(same->position.y, row.position.y(), 1e-3);
        }
    } else {
        std::printf("the node dropped %d of %d frames: the CLI comparison is skipped\n",
                    frames - static_cast<int>(tracks.size()), frames);
    }
}

}  // namespace
}  // namespace dynobs
