/// `dynobs sim --mcap` and `dynobs run --out-mcap` as a user runs them (docs/ros2.md, "Writing
/// ROS 2 recordings and results"): read back with dynobs' McapReader, checked by the reference
/// implementation (tools/ros2-reference/check-mcap.mjs: @mcap/core with CRC and index validation,
/// every message decoded by @foxglove/rosmsg2-serialization), compared with the reference
/// writer, and the output policy of a file dynobs did not write.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "crossing_scenario.hpp"
#include "dynobs_ros2/mcap_reader.hpp"
#include "dynobs_ros2/ros2_messages.hpp"
#include "reference_tooling.hpp"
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

/// The scenario rendered into DIR/data and DIR/NAME (--mcap) with `flags`; DIR/NAME.
fs::path Render(const TempDir& dir, const std::string& name, const std::string& flags = "") {
    return test::RenderCrossing(dir, "--mcap", name, flags);
}

/// `dynobs run DIR/data --out DIR/run --out-mcap DIR/NAME` with `flags`; the recording.
fs::path RunInto(const TempDir& dir, const std::string& name, const std::string& flags = "") {
    const CliResult r =
        RunCli("run " + dir.dir() + "/data --out " + dir.dir() +
               "/run --pictures-every 0 --out-mcap " + dir.dir() + "/" + name + " " + flags);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir.path / name;
}

/// Messages per topic, read with dynobs' reader.
std::map<std::string, int> Counts(const fs::path& file) {
    ros2::McapReader reader(file.string());
    std::map<std::string, int> counts;
    while (const auto m = reader.Next()) ++counts[m->channel->topic];
    return counts;
}

/// The decoded messages of one topic, in log-time order.
template <typename M>
std::vector<M> Messages(const fs::path& file, const std::string& topic) {
    ros2::McapReader reader(file.string());
    reader.Select({topic});
    std::vector<M> out;
    while (const auto m = reader.Next())
        out.push_back(
            ros2::Decode<M>(reinterpret_cast<const std::uint8_t*>(m->data.data()), m->data.size()));
    return out;
}

double Seconds(const ros2::Time& t) { return t.sec + 1e-9 * t.nanosec; }

TEST(CliMcapOut, OutMcapHoldsEveryTopicPerFrameAndTheMovingPersonNearTheGroundTruth) {
    const TempDir dir("cli_mcap_out");
    Render(dir, "crossing.mcap");
    const fs::path results = RunInto(dir, "results.mcap");
    std::map<std::string, int> counts = Counts(results);
    for (const char* topic :
         {"/dynobs/tracks", "/dynobs/markers", "/dynobs/costmap/static", "/dynobs/costmap/dynamic",
          "/dynobs/costmap/uncertain", "/dynobs/costmap/aggregated", "/dynobs/cloud",
          "/dynobs/overlay", "/tf"})
        EXPECT_EQ(counts[topic], kFrames) << topic;
    EXPECT_EQ(counts.size(), 9u);
    EXPECT_EQ(ros2::McapReader(results.string()).header().profile, "ros2");

    const std::map<long, Eigen::Vector2d> person = PersonTrack(dir.path / "data/gt/objects.csv");
    int near = 0;
    double previous = -1.0;
    for (const auto& tracks : Messages<ros2::TrackedObjectArray>(results, "/dynobs/tracks")) {
        EXPECT_EQ(tracks.header.frame_id, "world");
        const double t = Seconds(tracks.header.stamp);
        EXPECT_GT(t, previous);  // one message per frame, at the image time
        previous = t;
        const Eigen::Vector2d gt = person.at(std::lround(t * 1000));
        for (const ros2::TrackedObject& o : tracks.objects)
            near += (o.object_class == ros2::TrackedObject::kDynamic ||
                     o.object_class == ros2::TrackedObject::kPerson) &&
                    (Eigen::Vector2d(o.position.x, o.position.y) - gt).norm() < 0.5;
    }
    EXPECT_GE(near, kFrames / 3) << "frames with a moving object within 0.5 m of the person";
    for (const auto& grid : Messages<ros2::OccupancyGrid>(results, "/dynobs/costmap/aggregated")) {
        ASSERT_EQ(grid.data.size(), size_t{grid.info.width} * grid.info.height);
        ASSERT_GT(grid.data.size(), 0u);
        for (const std::int8_t v : grid.data)
            ASSERT_TRUE(v == -1 || (v >= 0 && v <= 100)) << int(v);
    }
    for (const auto& tf : Messages<ros2::TFMessage>(results, "/tf")) {
        ASSERT_EQ(tf.transforms.size(), 1u);
        EXPECT_EQ(tf.transforms[0].header.frame_id, "world");
        EXPECT_EQ(tf.transforms[0].child_frame_id, "dynobs_camera");
    }
    const auto overlays = Messages<ros2::Image>(results, "/dynobs/overlay");
    ASSERT_FALSE(overlays.empty());
    EXPECT_EQ(overlays[0].encoding, "bgr8");
    EXPECT_EQ(overlays[0].width, 376u);
    EXPECT_EQ(overlays[0].header.frame_id, "dynobs_camera");
    const auto markers = Messages<ros2::MarkerArray>(results, "/dynobs/markers");
    ASSERT_FALSE(markers.empty());
    ASSERT_FALSE(markers.back().markers.empty());
    EXPECT_EQ(markers.back().markers[0].action, ros2::Marker::kDeleteAll);
}

TEST(CliMcapOut, PeopleTopicOfSimMcapGivesTheBoxesOfTheFoldersDetectionsCsv) {
    const TempDir dir("cli_mcap_out");
    const fs::path recording = Render(dir, "people.mcap");
    const std::string config = test::FileDetectorConfig(dir);
    const CliResult folder = RunCli("run " + dir.dir() + "/data --out " + dir.dir() +
                                    "/folder --pictures-every 0 --config " + config);
    ASSERT_EQ(folder.exit_code, 0) << folder.output;
    const std::string folder_tracks = ReadFile(dir.path / "folder/tracks.csv");
    EXPECT_NE(folder_tracks.find(",person,"), std::string::npos) << folder_tracks;
    const CliResult mcap = RunCli("run " + recording.string() + " --out " + dir.dir() +
                                  "/mcap --pictures-every 0 --people-topic /stereo/left/people");
    ASSERT_EQ(mcap.exit_code, 0) << mcap.output;
    EXPECT_NE(mcap.output.find("people boxes of /stereo/left/people (30 messages)"),
              std::string::npos)
        << mcap.output;
    EXPECT_EQ(ReadFile(dir.path / "mcap/tracks.csv"), folder_tracks);
}

TEST(CliMcapOut, SimMcapHoldsImagesCameraInfoTfAndPeopleOfEveryFrame) {
    const TempDir dir("cli_mcap_out");
    const fs::path recording = Render(dir, "crossing.mcap");
    std::map<std::string, int> counts = Counts(recording);
    for (const char* topic :
         {"/stereo/left/image_rect", "/stereo/right/image_rect", "/stereo/left/camera_info",
          "/stereo/right/camera_info", "/tf", "/stereo/left/people"})
        EXPECT_EQ(counts[topic], kFrames) << topic;
    EXPECT_EQ(counts["/tf_static"], 1);
    const auto left = Messages<ros2::Image>(recording, "/stereo/left/image_rect");
    ASSERT_EQ(left.size(), size_t{kFrames});
    EXPECT_EQ(left[0].encoding, "mono8");
    EXPECT_EQ(left[0].header.frame_id, "stereo_left_optical");
    EXPECT_EQ(left[0].data.size(), size_t{376} * 240);
    const auto info = Messages<ros2::CameraInfo>(recording, "/stereo/right/camera_info");
    ASSERT_FALSE(info.empty());
    EXPECT_LT(info[0].p[3], 0.0) << "the right camera's -fx * baseline";
    EXPECT_EQ(info[0].header.frame_id, "stereo_right_optical");
    const auto tf = Messages<ros2::TFMessage>(recording, "/tf");
    ASSERT_FALSE(tf.empty());
    EXPECT_EQ(tf[0].transforms[0].header.frame_id, "world");
    EXPECT_EQ(tf[0].transforms[0].child_frame_id, "stereo_left_optical");
    int boxes = 0;
    for (const auto& people : Messages<ros2::ImageBoxArray>(recording, "/stereo/left/people"))
        boxes += static_cast<int>(people.boxes.size());
    EXPECT_GT(boxes, 0) << "the simulated detector boxes the person";
}

/// The output of the shell command `command` (its exit status into `status` when given).
std::string Output(const std::string& command, int* status = nullptr) {
    std::string output;
    FILE* pipe = popen(command.c_str(), "r");
    for (char buffer[4096]; pipe && std::fgets(buffer, sizeof buffer, pipe);) output += buffer;
    const int code = pipe ? pclose(pipe) : -1;
    if (status) *status = code;
    return output;
}

/// check-mcap.mjs --strict on `file`; its JSON summary's path, or empty after a failure.
fs::path CheckMcap(const fs::path& file) {
    const fs::path json = file.string() + ".json";
    const std::string command = "node " + std::string(DYNOBS_SOURCE_DIR) +
                                "/tools/ros2-reference/check-mcap.mjs " + file.string() +
                                " --strict --quiet --json " + json.string() + " 2>&1";
    int status = -1;
    const std::string output = Output(command, &status);
    EXPECT_EQ(status, 0) << command << "\n" << output;
    return status == 0 ? json : fs::path();
}

/// The value of the JavaScript expression `expression` over the check-mcap summary `s` (and `r`,
/// a second summary, when given), as JSON text.
std::string Summary(const fs::path& json, const std::string& expression,
                    const fs::path& second = {}) {
    const std::string script =
        "const fs = require(\"fs\"); const s = JSON.parse(fs.readFileSync(\"" + json.string() +
        "\")); const r = " +
        (second.empty() ? "null" : "JSON.parse(fs.readFileSync(\"" + second.string() + "\"))") +
        "; process.stdout.write(JSON.stringify(" + expression + "));";
    return Output("node -e '" + script + "' 2>&1");
}

TEST(CliMcapOut, TheReferenceImplementationReadsAndDecodesSimMcap) {
    SKIP_WITHOUT_REFERENCE_TOOLING();
    const TempDir dir("cli_mcap_out");
    const fs::path json = CheckMcap(Render(dir, "plain.mcap"));
    ASSERT_FALSE(json.empty());
    EXPECT_EQ(Summary(json,
                      "[s.ok, s.profile, Object.keys(s.chunks), s.crcs.data_section, "
                      "s.crcs.summary, s.crcs.chunks_without_crc, s.statistics !== null]"),
              R"([true,"ros2",["zstd"],true,true,0,true])");
    const std::string left = "s.topics[\"/stereo/left/image_rect\"]";
    EXPECT_EQ(Summary(json, "[" + left + ".schema_name, " + left + ".message_count]"),
              R"(["sensor_msgs/msg/Image",30])");
    EXPECT_EQ(Summary(json, "[" + left + ".first_message.width, " + left +
                                ".first_message.height, " + left + ".first_message.encoding]"),
              R"([376,240,"mono8"])");
    EXPECT_EQ(Summary(json,
                      "s.topics[\"/tf_static\"].channel_metadata.offered_qos_profiles"
                      ".includes(\"durability: 1\")"),
              "true");
    EXPECT_EQ(Summary(json, "s.topics[\"/stereo/left/people\"].message_count"), "30");
}

TEST(CliMcapOut, TheReferenceImplementationReadsAndDecodesCompressedSimMcap) {
    SKIP_WITHOUT_REFERENCE_TOOLING();
    const TempDir dir("cli_mcap_out");
    const fs::path json = CheckMcap(Render(dir, "png.mcap", "--compressed"));
    ASSERT_FALSE(json.empty());
    const std::string left = "s.topics[\"/stereo/left/image_rect/compressed\"]";
    EXPECT_EQ(Summary(json, "[" + left + ".schema_name, " + left + ".message_count, " + left +
                                ".first_message.format]"),
              R"(["sensor_msgs/msg/CompressedImage",30,"mono8; png compressed "])");
    EXPECT_EQ(Summary(json, "s.topics[\"/stereo/left/image_rect\"] === undefined"), "true");
}

TEST(CliMcapOut, TheReferenceImplementationReadsAndDecodesOutMcap) {
    SKIP_WITHOUT_REFERENCE_TOOLING();
    const TempDir dir("cli_mcap_out");
    Render(dir, "crossing.mcap");
    const fs::path json = CheckMcap(RunInto(dir, "results.mcap"));
    ASSERT_FALSE(json.empty());
    EXPECT_EQ(Summary(json, "Object.keys(s.topics).sort()"),
              R"(["/dynobs/cloud","/dynobs/costmap/aggregated","/dynobs/costmap/dynamic",)"
              R"("/dynobs/costmap/static","/dynobs/costmap/uncertain","/dynobs/markers",)"
              R"("/dynobs/overlay","/dynobs/tracks","/tf"])");
    EXPECT_EQ(Summary(json, "Object.values(s.topics).map(t => t.message_count)"),
              "[30,30,30,30,30,30,30,30,30]");
    const std::string grid = "s.topics[\"/dynobs/costmap/static\"].first_message";
    EXPECT_EQ(Summary(json, grid + ".data.length === " + grid + ".info.width * " + grid +
                                ".info.height && " + grid + ".info.width > 0"),
              "true");
    const std::string cloud = "s.topics[\"/dynobs/cloud\"].first_message";
    EXPECT_EQ(
        Summary(json, "[" + cloud + ".point_step, " + cloud +
                          ".fields.map(f => f.name + \":\" + f.offset + \":\" + f.datatype)]"),
        R"([24,["x:0:7","y:4:7","z:8:7","rgb:12:7","track_id:16:5","class:20:2"]])");
    const std::string overlay = "s.topics[\"/dynobs/overlay\"].first_message";
    EXPECT_EQ(
        Summary(json, "[" + overlay + ".width, " + overlay + ".height, " + overlay + ".encoding]"),
        R"([376,240,"bgr8"])");
    EXPECT_EQ(Summary(json, "s.topics[\"/dynobs/tracks\"].schema_name"),
              R"("dynobs_msgs/msg/TrackedObjectArray")");
}

TEST(CliMcapOut, SimMcapAgreesWithTheReferenceWriterOnTheSameDataset) {
    SKIP_WITHOUT_REFERENCE_TOOLING();
    const TempDir dir("cli_mcap_out");
    const fs::path ours = CheckMcap(Render(dir, "ours.mcap"));
    const fs::path reference = dir.path / "reference.mcap";
    const std::string command = "node " + std::string(DYNOBS_SOURCE_DIR) +
                                "/tools/ros2-reference/write-reference.mjs " + dir.dir() +
                                "/data " + reference.string() + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const fs::path theirs = CheckMcap(reference);
    ASSERT_FALSE(ours.empty());
    ASSERT_FALSE(theirs.empty());
    for (const char* topic : {"/stereo/left/image_rect", "/stereo/right/image_rect",
                              "/stereo/left/camera_info", "/stereo/right/camera_info"}) {
        const std::string t = std::string("[\"") + topic + "\"]";
        EXPECT_EQ(
            Summary(ours,
                    "JSON.stringify(s.topics" + t + ".first_message) === JSON.stringify(r.topics" +
                        t + ".first_message) && s.topics" + t + ".schema_name === r.topics" + t +
                        ".schema_name && s.topics" + t + ".message_count === r.topics" + t +
                        ".message_count",
                    theirs),
            "true")
            << topic << ": ours " << Summary(ours, "s.topics" + t + ".first_message")
            << "\nreference " << Summary(theirs, "s.topics" + t + ".first_message");
    }
    // The same first pose, stamp and frames on /tf (the reference writes every line of
    // poses.txt, dynobs one per frame: the first frame's is the first line), the pose to the
    // precision of poses.txt's text (a quaternion or its negative).
    const std::string tf_agrees = R"((() => {
        const a = s.topics["/tf"].first_message.transforms[0];
        const b = r.topics["/tf"].first_message.transforms[0];
        const same = JSON.stringify([a.header, a.child_frame_id]) ===
                     JSON.stringify([b.header, b.child_frame_id]);
        const t = ["x", "y", "z"].every(
            k => Math.abs(a.transform.translation[k] - b.transform.translation[k]) < 1e-6);
        const dot = ["x", "y", "z", "w"].reduce(
            (d, k) => d + a.transform.rotation[k] * b.transform.rotation[k], 0);
        return same && t && Math.abs(dot) > 1 - 1e-9;
    })())";
    EXPECT_EQ(Summary(ours, tf_agrees, theirs), "true") << Summary(
        ours, "[s.topics[\"/tf\"].first_message, r.topics[\"/tf\"].first_message]", theirs);
    // An MCAP recording that dynobs did not write (the reference writer's) is refused, even with
    // --force, and left as it was.
    const std::uintmax_t size = fs::file_size(reference);
    const CliResult r = RunCli("run " + dir.dir() + "/data --max-frames 2 --force --out " +
                               dir.dir() + "/run --out-mcap " + reference.string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("is not an MCAP recording that dynobs wrote"), std::string::npos)
        << r.output;
    EXPECT_EQ(fs::file_size(reference), size);
}

/// Whether the JSON `message` conforms to the JSON Schema `schema` (objects have only the
/// schema's properties, each of its type; arrays' items; oneOf constants), checked by node.
std::string Conforms(const TempDir& dir, const std::string& schema, const std::string& message) {
    std::string script = R"(
const fs = require("fs");
const bad = [];
const check = (v, s, at) => {
  if (s.oneOf) {
    if (!s.oneOf.some(c => c.const === v)) bad.push(at + " is no constant of " + s.title);
    return;
  }
  const ok = {object: typeof v === "object" && v !== null && !Array.isArray(v),
              array: Array.isArray(v), number: typeof v === "number",
              integer: Number.isInteger(v), string: typeof v === "string",
              boolean: typeof v === "boolean"}[s.type];
  if (!ok) return bad.push(at + " is not " + s.type);
  if (s.type === "object")
    for (const k of Object.keys(v))
      s.properties[k] ? check(v[k], s.properties[k], at + "." + k) : bad.push(at + "." + k + " unknown");
  if (s.type === "array") v.forEach((e, i) => check(e, s.items, at + "[" + i + "]"));
};
check(JSON.parse(fs.readFileSync("MESSAGE")), JSON.parse(fs.readFileSync("SCHEMA")), "message");
process.stdout.write(bad.length ? bad.slice(0, 5).join("; ") : "conforms");
)";
    script.replace(script.find("MESSAGE"), 7, dir.Write("message.json", message));
    script.replace(script.find("SCHEMA"), 6, dir.Write("schema.json", schema));
    return Output("node -e '" + script + "' 2>&1");
}

TEST(CliMcapOut, OutFoxgloveHoldsSceneAndGridsThatTheReferenceReadsAndThatFitTheirSchemas) {
    SKIP_WITHOUT_REFERENCE_TOOLING();
    const TempDir dir("cli_mcap_out");
    Render(dir, "crossing.mcap");
    const fs::path scene = dir.path / "scene.mcap";
    const fs::path results = RunInto(dir, "results.mcap", "--out-foxglove " + scene.string());
    const fs::path json = CheckMcap(scene), ros = CheckMcap(results);
    ASSERT_FALSE(json.empty());
    ASSERT_FALSE(ros.empty());
    EXPECT_EQ(
        Summary(json,
                "[s.profile, Object.keys(s.topics).sort(), Object.values(s.topics)"
                ".map(t => [t.schema_name, t.schema_encoding, t.message_encoding, "
                "t.message_count])]"),
        R"(["",["/dynobs/costmap/aggregated","/dynobs/costmap/dynamic",)"
        R"("/dynobs/costmap/static","/dynobs/costmap/uncertain","/dynobs/scene"],)"
        R"([["foxglove.SceneUpdate","jsonschema","json",30],)"
        R"(["foxglove.Grid","jsonschema","json",30],["foxglove.Grid","jsonschema","json",30],)"
        R"(["foxglove.Grid","jsonschema","json",30],["foxglove.Grid","jsonschema","json",30]]])");
    // The grid holds the ROS 2 OccupancyGrid's values, cell for cell (their sums agree).
    const std::string grid = "s.topics[\"/dynobs/costmap/static\"].first_message";
    const std::string occupancy = "r.topics[\"/dynobs/costmap/static\"].first_message";
    EXPECT_EQ(Summary(json,
                      "[new Int8Array(Buffer.from(" + grid +
                          ".data, \"base64\")).reduce((a, b) => "
                          "a + b, 0) === " +
                          occupancy + ".data.sum, " + grid + ".column_count === " + occupancy +
                          ".info.width, " + grid + ".fields[0].type]",
                      ros),
              "[true,true,2]");
    // Every first message fits the schema its channel names.
    ros2::McapReader reader(scene.string());
    std::map<std::string, bool> seen;
    while (const auto m = reader.Next()) {
        if (seen[m->channel->topic]) continue;
        seen[m->channel->topic] = true;
        const std::string& schema = reader.schemas().at(m->channel->schema_id).data;
        EXPECT_EQ(Conforms(dir, schema, m->data), "conforms") << m->channel->topic;
    }
    EXPECT_EQ(seen.size(), 5u);
    // Each scene first deletes the entities of the frame before (the markers' DELETEALL).
    EXPECT_EQ(Summary(json, "s.topics[\"/dynobs/scene\"].first_message.deletions[0].type"), "1");
}

TEST(CliMcapOut, RefusesAFileDynobsDidNotWriteAndReplacesItsOwnOnlyWithForce) {
    const TempDir dir("cli_mcap_out");
    Render(dir, "crossing.mcap");
    const std::string data = dir.dir() + "/data", results = dir.dir() + "/results.mcap";
    const std::string notes = dir.Write("notes.mcap", "my notes\n");
    CliResult r = RunCli("run " + data + " --max-frames 3 --force --out " + dir.dir() +
                         "/run --out-mcap " + notes);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(notes + ": exists and is not an MCAP recording that dynobs wrote"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(ReadFile(notes), "my notes\n");
    // sim --mcap refuses it as well, and leaves it as it was.
    r = RunCli("sim " + dir.dir() + "/scenario.yaml --force --out " + dir.dir() + "/data2 --mcap " +
               notes);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(ReadFile(notes), "my notes\n");
    const std::string run =
        "run " + data + " --max-frames 3 --out " + dir.dir() + "/run --out-mcap " + results;
    ASSERT_EQ(RunCli(run + " --force").exit_code, 0);
    r = RunCli(run);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(
        r.output.find(results + ": exists (an MCAP recording that dynobs wrote); pass --force"),
        std::string::npos)
        << r.output;
    r = RunCli(run + " --force");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(Counts(results)["/dynobs/tracks"], 3);
    for (const fs::directory_entry& e : fs::directory_iterator(dir.path))
        EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
}

TEST(CliMcapOut, CompressedNeedsBagOrMcapAndMcapNeedsOut) {
    const TempDir dir("cli_mcap_out");
    const std::string scenario = dir.Write("scenario.yaml", test::kCrossingScenario);
    CliResult r = RunCli("sim " + scenario + " --out " + dir.dir() + "/data --compressed");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--compressed is an option of --bag FILE and --mcap FILE"),
              std::string::npos)
        << r.output;
    r = RunCli("sim " + scenario + " --preview " + dir.dir() + "/p.png --mcap " + dir.dir() +
               "/x.mcap");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--mcap needs --out DIR too"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dynobs
