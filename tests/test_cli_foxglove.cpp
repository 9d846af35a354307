/// `dynobs run --foxglove` as a user runs it (docs/ros2.md, "Live view in Foxglove"): the
/// reference client of the protocol (@foxglove/ws-protocol's FoxgloveClient, driven by
/// tools/ros2-reference/foxglove-client.mjs) connects to the live view, subscribes and decodes
/// the tracks by the schema the server advertised; they must be the tracks that the run writes
/// into tracks.csv for the same frames. Every server here listens on 127.0.0.1, on a free port.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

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

/// One track as tracks.csv has it (4 decimals) or as the message has it.
struct Track {
    long id;
    int object_class;
    double x, y;
};

/// tracks.csv: the tracks by frame time [ms].
std::map<long, std::vector<Track>> TracksCsv(const fs::path& file) {
    std::map<long, std::vector<Track>> tracks;
    std::istringstream in(ReadFile(file));
    std::string line;
    std::getline(in, line);  // frame,time,track_id,class,x,y,...
    const std::map<std::string, int> classes{
        {"static", 0}, {"dynamic", 1}, {"uncertain", 2}, {"person", 3}};
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::istringstream fields(line);
        for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
        if (f.size() < 6) continue;
        tracks[std::lround(std::stod(f[1]) * 1000)].push_back(
            {std::stol(f[2]), classes.at(f[3]), std::stod(f[4]), std::stod(f[5])});
    }
    return tracks;
}

/// The live view's URL from the run's log, waited for up to 60 s; empty when it never came.
std::string WaitForUrl(const fs::path& log) {
    const std::regex url("Foxglove live view on (ws://127\\.0\\.0\\.1:[0-9]+)");
    for (int i = 0; i < 600; ++i) {
        std::smatch m;
        const std::string text = ReadFile(log);
        if (std::regex_search(text, m, url)) return m[1];
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return "";
}

/// A run with the live view, stopped (SIGINT, as a user stops it) at the end of the scope.
struct LiveRun {
    LiveRun(const TempDir& dir, const std::string& dataset, const std::string& name)
        : log(dir.path / (name + ".log")), out(dir.path / name) {
        // 20 passes of 1.5 s at the recording's rate: time for the client to come.
        pid = test::StartCli("run " + dataset + " --out " + out.string() +
                                 " --pictures-every 0 --foxglove 0 --realtime --loop 20",
                             log);
        url = WaitForUrl(log);
    }
    /// Stops the run; its exit code.
    int Stop() {
        if (pid <= 0) return -1;
        kill(pid, SIGINT);
        const int code = test::WaitCli(pid);
        pid = -1;
        return code;
    }
    ~LiveRun() { Stop(); }

    fs::path log, out;
    pid_t pid{-1};
    std::string url;
};

TEST(CliFoxglove, TheReferenceClientSubscribesAndDecodesTheTracksThatTheRunWrites) {
    SKIP_WITHOUT_REFERENCE_TOOLING();
    const TempDir dir("cli_foxglove");
    LiveRun run(dir, test::RenderCrossing(dir).string(), "run");
    ASSERT_FALSE(run.url.empty()) << ReadFile(run.log);

    const CliResult client =
        RunShell("node " + (test::ReferenceTooling() / "foxglove-client.mjs").string() + " " +
                 run.url + " --topic /dynobs/tracks --count 5 --full --timeout 60");
    ASSERT_EQ(run.Stop(), 130) << ReadFile(run.log);  // 128 + SIGINT: stopped, summary written
    ASSERT_EQ(client.exit_code, 0) << client.output;

    std::vector<nlohmann::json> messages;
    nlohmann::json channels;
    std::istringstream lines(client.output);
    for (std::string line; std::getline(lines, line);) {
        if (line.empty() || line[0] != '{') continue;
        nlohmann::json j = nlohmann::json::parse(line);
        if (j["type"] == "message") messages.push_back(j["message"]);
        if (j["type"] == "channels" && channels.is_null()) channels = j["channels"];
    }
    // Every topic of --out-mcap is advertised, as CDR with its ros2msg schema.
    ASSERT_TRUE(channels.is_array()) << client.output;
    std::map<std::string, std::string> types;
    for (const auto& c : channels) {
        EXPECT_EQ(c["encoding"], "cdr");
        EXPECT_EQ(c["schemaEncoding"], "ros2msg");
        types[c["topic"]] = c["schemaName"];
    }
    EXPECT_EQ(types.size(), 9u);
    EXPECT_EQ(types["/dynobs/tracks"], "dynobs_msgs/msg/TrackedObjectArray");
    EXPECT_EQ(types["/dynobs/costmap/aggregated"], "nav_msgs/msg/OccupancyGrid");
    EXPECT_EQ(types["/tf"], "tf2_msgs/msg/TFMessage");

    // The layout of docs/ros2.md names only topics that the live view advertises.
    const nlohmann::json layout = nlohmann::json::parse(
        ReadFile(fs::path(DYNOBS_SOURCE_DIR) / "docs/foxglove/dynobs-layout.json"));
    std::vector<std::string> named;
    for (const auto& [id, panel] : layout["configById"].items()) {
        if (panel.contains("topics"))
            for (const auto& [topic, settings] : panel["topics"].items()) named.push_back(topic);
        if (panel.contains("imageMode")) named.push_back(panel["imageMode"]["imageTopic"]);
        if (panel.contains("topicPath")) named.push_back(panel["topicPath"]);
    }
    EXPECT_EQ(named.size(), 8u);
    for (const std::string& topic : named) EXPECT_EQ(types.count(topic), 1u) << topic;

    // Five frames' tracks, consecutive frames, each the frame's rows of tracks.csv.
    ASSERT_EQ(messages.size(), 5u) << client.output;
    const std::map<long, std::vector<Track>> csv = TracksCsv(run.out / "tracks.csv");
    long previous_ms = -1;
    int objects = 0;
    for (const nlohmann::json& m : messages) {
        EXPECT_EQ(m["header"]["frame_id"], "world");
        const long ms = std::lround(m["header"]["stamp"]["sec"].get<double>() * 1000 +
                                    m["header"]["stamp"]["nanosec"].get<double>() * 1e-6);
        if (previous_ms >= 0) {
            EXPECT_EQ(ms - previous_ms, 50) << "frames at 20 Hz, none dropped";
        }
        previous_ms = ms;
        ASSERT_TRUE(csv.count(ms) || m["objects"].empty()) << "no frame at " << ms << " ms";
        const std::vector<Track> rows = csv.count(ms) ? csv.at(ms) : std::vector<Track>{};
        ASSERT_EQ(m["objects"].size(), rows.size()) << "at " << ms << " ms";
        for (size_t i = 0; i < rows.size(); ++i) {
            const nlohmann::json& o = m["objects"][i];
            EXPECT_EQ(o["id"].get<long>(), rows[i].id);
            EXPECT_EQ(o["object_class"].get<int>(), rows[i].object_class);
            EXPECT_NEAR(o["position"]["x"].get<double>(), rows[i].x, 6e-5);
            EXPECT_NEAR(o["position"]["y"].get<double>(), rows[i].y, 6e-5);
            ++objects;
        }
    }
    EXPECT_GT(objects, 0) << "the frames the client got hold tracks";
}

TEST(CliFoxglove, ASecondServerOnThePortIsRefusedNamingTheAddressAndPort) {
    const TempDir dir("cli_foxglove");
    const std::string dataset = test::RenderCrossing(dir).string();
    LiveRun run(dir, dataset, "first");
    ASSERT_FALSE(run.url.empty()) << ReadFile(run.log);
    const std::string port = run.url.substr(run.url.rfind(':') + 1);
    const CliResult second = RunCli("run " + dataset + " --out " + dir.dir() +
                                    "/second --foxglove " + port + " --max-frames 1");
    EXPECT_NE(second.exit_code, 0);
    EXPECT_NE(second.output.find("127.0.0.1:" + port), std::string::npos) << second.output;
    EXPECT_NE(second.output.find("cannot listen"), std::string::npos) << second.output;
    EXPECT_EQ(run.Stop(), 130) << ReadFile(run.log);
}

TEST(CliFoxglove, BadAddressesAndPortsAreUsageErrorsNamingTheOption) {
    const TempDir dir("cli_foxglove");
    const std::string dataset = test::RenderCrossing(dir).string();
    const std::string run = "run " + dataset + " --out " + dir.dir() + "/bad --max-frames 1 ";
    for (const auto& [flags, expected] : std::vector<std::pair<std::string, std::string>>{
             {"--foxglove 70000", "port: must be in 0..65535"},
             {"--foxglove 0 --foxglove-address robot.local",
              "'robot.local' is not a numeric IPv4 or IPv6 address"},
             {"--foxglove-address 127.0.0.1", "--foxglove-address is an option of --foxglove"}}) {
        const CliResult r = RunCli(run + flags);
        EXPECT_EQ(r.exit_code, 2) << flags << "\n" << r.output;
        EXPECT_NE(r.output.find(expected), std::string::npos) << flags << "\n" << r.output;
    }
}

}  // namespace
}  // namespace dynobs
