/// McapStream on small ROS 2 recordings written in-test with McapWriter: frames with their
/// stamps, images and poses (from /tf, from an odometry topic, or none), rosbag2 folders of
/// several files, and every input error naming the file and the topic or record.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

#include "dynobs/io/errors.hpp"
#include "input_error.hpp"
#include "dynobs_ros2/mcap_recording.hpp"
#include "dynobs_ros2/mcap_stream.hpp"
#include "dynobs_ros2/mcap_writer.hpp"
#include "cli_runner.hpp"
#include "temp_dir.hpp"

namespace dynobs::ros2 {
namespace {

using test::InputErrorOf;

namespace fs = std::filesystem;
using test::TempDir;

constexpr std::int64_t kS = 1000000000, kMs = 1000000;  // ns
constexpr std::int64_t kT0 = 10 * kS;                   // the first frame's stamp
constexpr double kFx = 50.0, kBaseline = 0.1;
const std::string kLeft = "/cam/left/image_rect", kRight = "/cam/right/image_rect";

/// What the recording holds: frame i at kT0 + i * 100 ms.
struct Spec {
    int frames{4};
    std::uint32_t width{64}, height{48};
    std::uint32_t info_width{64};  ///< camera_info's width (the images' differ when not 64)
    bool camera_info{true};
    bool tf{true};                 ///< /tf world -> base at the frames' stamps (x = 0.1 i m)
    int tf_frames{1000};           ///< ... for the first this many frames
    bool odometry{false};          ///< /odom odom -> base instead (x = 0.1 i m)
    bool compressed{false};        ///< PNG CompressedImage on IMAGE/compressed
    std::int64_t right_offset_ns{0};
    std::string message_encoding{"cdr"}, schema_encoding{"ros2msg"};  ///< of the left images
    /// /people: one box at x = 10 i px in every other frame (from frame 0), of this score;
    /// negative: no people topic.
    float people_score{-1.0f};
};

Time StampOf(std::int64_t ns) {
    return {static_cast<std::int32_t>(ns / kS), static_cast<std::uint32_t>(ns % kS)};
}

/// Frame i's left (shift 0) or right (shift 3 px) image, mono8.
cv::Mat Picture(int i, const Spec& s, int shift) {
    cv::Mat m(static_cast<int>(s.height), static_cast<int>(s.width), CV_8UC1);
    for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x) m.at<std::uint8_t>(y, x) = (7 * (x + shift) + 13 * y + 5 * i) % 256;
    return m;
}

class Recording {
public:
    explicit Recording(const std::string& path) : writer_(path) {}
    void Topic(const std::string& topic, const std::string& type, const std::string& encoding = "cdr",
               const std::string& schema_encoding = "ros2msg") {
        ids_[topic] = writer_.AddChannel(
            topic, encoding, writer_.AddSchema(type, schema_encoding, Ros2MsgSchema(type)));
    }
    template <typename T>
    void Put(const std::string& topic, std::int64_t ns, const T& msg) {
        const std::vector<std::uint8_t> bytes = Encode(msg);
        writer_.Write(ids_.at(topic), 0, static_cast<std::uint64_t>(ns),
                      static_cast<std::uint64_t>(ns), std::string(bytes.begin(), bytes.end()));
    }
    void Close() { writer_.Close(); }

private:
    McapWriter writer_;
    std::map<std::string, std::uint16_t> ids_;
};

CameraInfo InfoOf(const Spec& s, bool right) {
    CameraInfo info;
    info.width = s.info_width;
    info.height = s.height;
    info.distortion_model = "plumb_bob";
    info.d.assign(5, 0.0);
    info.k = {kFx, 0, 32, 0, kFx, 24, 0, 0, 1};
    info.r = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    info.p = {kFx, 0, 32, right ? -kFx * kBaseline : 0.0, 0, kFx, 24, 0, 0, 0, 1, 0};
    return info;
}

TransformStamped TfOf(const std::string& parent, const std::string& child, std::int64_t ns,
                           double x, double z) {
    TransformStamped t;
    t.header = {StampOf(ns), parent};
    t.child_frame_id = child;
    t.transform.translation = {x, 0.0, z};
    return t;
}

void PutImage(Recording& r, const std::string& topic, std::int64_t ns, const cv::Mat& m,
              const std::string& frame, bool compressed) {
    if (compressed) {
        CompressedImage c{{StampOf(ns), frame}, "png", {}};
        cv::imencode(".png", m, c.data);
        r.Put(topic + "/compressed", ns, c);
        return;
    }
    Image image{{StampOf(ns), frame}, static_cast<std::uint32_t>(m.rows),
                static_cast<std::uint32_t>(m.cols), "mono8", 0,
                static_cast<std::uint32_t>(m.cols), {}};
    image.data.assign(m.data, m.data + m.total());
    r.Put(topic, ns, image);
}

/// Writes frames [begin, end) of `s` to `path` (an .mcap file).
void WriteRecording(const std::string& path, const Spec& s, int begin = 0, int end = -1) {
    Recording r(path);
    const std::string suffix = s.compressed ? "/compressed" : "";
    const char* image_type = s.compressed ? CompressedImage::kTypeName : Image::kTypeName;
    r.Topic(kLeft + suffix, image_type, s.message_encoding, s.schema_encoding);
    r.Topic(kRight + suffix, image_type);
    r.Topic("/cam/left/camera_info", CameraInfo::kTypeName);
    r.Topic("/cam/right/camera_info", CameraInfo::kTypeName);
    r.Topic("/tf", TFMessage::kTypeName);
    r.Topic("/tf_static", TFMessage::kTypeName);
    r.Topic("/odom", Odometry::kTypeName);
    if (s.people_score >= 0.0f) r.Topic("/people", ImageBoxArray::kTypeName);
    r.Put("/tf_static", kT0, TFMessage{{TfOf("base", "cam_left", kT0, 0.0, 0.5)}});
    for (int i = begin; i < (end < 0 ? s.frames : end); ++i) {
        const std::int64_t ns = kT0 + i * 100 * kMs;
        if (s.tf && i < s.tf_frames) r.Put("/tf", ns, TFMessage{{TfOf("world", "base", ns, 0.1 * i, 0)}});
        if (s.odometry) {
            Odometry odom;
            odom.header = {StampOf(ns), "odom"};
            odom.child_frame_id = "base";
            odom.pose.pose.position = {0.1 * i, 0.0, 0.0};
            r.Put("/odom", ns, odom);
        }
        if (s.camera_info) {
            r.Put("/cam/left/camera_info", ns, InfoOf(s, false));
            r.Put("/cam/right/camera_info", ns, InfoOf(s, true));
        }
        if (s.people_score >= 0.0f && i % 2 == 0)
            r.Put("/people", ns,
                  ImageBoxArray{{StampOf(ns), "cam_left"},
                                {{10.0f * i, 2.0f, 12.0f, 30.0f, s.people_score}}});
        PutImage(r, kLeft, ns, Picture(i, s, 0), "cam_left", s.compressed);
        PutImage(r, kRight, ns + s.right_offset_ns, Picture(i, s, 3), "cam_right", s.compressed);
    }
    r.Close();
}

McapOptions Options(const Spec& s = {}) {
    McapOptions o;
    o.left_topic = kLeft + (s.compressed ? "/compressed" : "");
    o.right_topic = kRight + (s.compressed ? "/compressed" : "");
    return o;
}

std::vector<StereoFrame> ReadAll(McapStream& stream) {
    std::vector<StereoFrame> frames;
    while (auto f = stream.Next()) frames.push_back(std::move(*f));
    return frames;
}


/// The InputError of opening `path` with `o`.
std::string OpenError(const std::string& path, const McapOptions& o) {
    return InputErrorOf([&] { McapStream stream(path, o); });
}

bool Has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

bool AnyHas(const std::vector<std::string>& lines, const std::string& part) {
    for (const std::string& l : lines)
        if (Has(l, part)) return true;
    return false;
}

TEST(McapStream, DefaultsAreTheBagsPlusNoOdometryTopic) {
    const McapOptions d;
    const RecordingOptions bag;
    EXPECT_EQ(d.left_topic, bag.left_topic);
    EXPECT_EQ(d.right_info(), "/stereo/right/camera_info");
    EXPECT_EQ(d.world_frame, "world");
    EXPECT_EQ(d.pose_tolerance_s, bag.pose_tolerance_s);
    EXPECT_EQ(d.queue_size, 30);
    EXPECT_TRUE(d.odom_topic.empty());
    EXPECT_EQ(Validate(d), "");
}

TEST(McapStream, ValidateNamesTheBadField) {
    McapOptions o;
    o.people_topic = o.left_topic;
    EXPECT_TRUE(Has(Validate(o), "people_topic")) << Validate(o);
    o = {};
    o.right_info_topic = o.left_info();
    EXPECT_TRUE(Has(Validate(o), "info_topic")) << Validate(o);
    o = {};
    o.odom_topic = o.left_topic;
    EXPECT_TRUE(Has(Validate(o), "odom_topic")) << Validate(o);
    o = {};
    o.queue_size = 0;
    EXPECT_TRUE(Has(Validate(o), "queue_size")) << Validate(o);
}

TEST(McapStream, PlaysEveryFrameWithItsStampImagesAndTfPose) {
    const TempDir dir("mcap_stream");
    const std::string path = dir.dir() + "/x.mcap";
    const Spec s;
    WriteRecording(path, s);
    McapStream stream(path, Options());
    EXPECT_TRUE(stream.has_poses());
    EXPECT_EQ(stream.expected_frames(), 4u);
    EXPECT_DOUBLE_EQ(stream.camera().baseline_m, kBaseline);
    EXPECT_TRUE(AnyHas(stream.messages(), "poses from tf 'world' -> 'cam_left'"));
    const std::vector<StereoFrame> frames = ReadAll(stream);
    ASSERT_EQ(frames.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        const StereoFrame& f = frames[static_cast<size_t>(i)];
        EXPECT_EQ(f.time_s, StampSeconds(10, static_cast<std::uint32_t>(i) * 100000000u));
        EXPECT_EQ(cv::norm(f.left, Picture(i, s, 0), cv::NORM_INF), 0.0) << i;
        EXPECT_EQ(cv::norm(f.right, Picture(i, s, 3), cv::NORM_INF), 0.0) << i;
        EXPECT_NEAR((f.T_world_camera.translation() - Eigen::Vector3d(0.1 * i, 0, 0.5)).norm(), 0,
                    1e-12);
    }
    EXPECT_EQ(frames[1].time_s, 10.1);  // the double of the text "10.1", as times.txt gives it
    stream.Rewind();  // --loop
    EXPECT_EQ(ReadAll(stream).size(), 4u);
    EXPECT_TRUE(Has(stream.PassSummary(), "4 frames; 0 left and 0 right")) << stream.PassSummary();
}

/// DIR/people.mcap: the frames of Spec with people boxes of `score` on /people; its path.
std::string WritePeopleRecording(const TempDir& dir, float score) {
    const std::string path = dir.dir() + "/people.mcap";
    Spec s;
    s.people_score = score;
    WriteRecording(path, s);
    return path;
}

McapOptions PeopleOptions() {
    McapOptions o = Options();
    o.people_topic = "/people";
    return o;
}

TEST(McapStream, PeopleTopicGivesEachFrameTheBoxesOfItsStamp) {
    const TempDir dir("mcap_stream");
    McapStream stream(WritePeopleRecording(dir, 0.75f), PeopleOptions());
    EXPECT_TRUE(AnyHas(stream.messages(), "people boxes of /people (2 messages)"));
    const std::vector<StereoFrame> frames = ReadAll(stream);
    ASSERT_EQ(frames.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        const std::vector<Box2D>& people = frames[static_cast<size_t>(i)].people;
        if (i % 2 == 1) {
            EXPECT_TRUE(people.empty()) << i;  // no message at its stamp
            continue;
        }
        ASSERT_EQ(people.size(), 1u) << i;
        EXPECT_EQ(people[0].x, 10.0f * i);
        EXPECT_EQ(people[0].h, 30.0f);
        EXPECT_EQ(people[0].score, 0.75f);
    }
}

TEST(McapStream, BadPeopleBoxesAndAMissingPeopleTopicAreNamed) {
    const TempDir dir("mcap_stream");
    const std::string path = WritePeopleRecording(dir, 2.0f);
    McapOptions o = PeopleOptions();
    const std::string bad = OpenError(path, o);
    EXPECT_TRUE(Has(bad, "/people") && Has(bad, "box 0: score must be in [0, 1]")) << bad;
    o.people_topic = "/detections";
    const std::string missing = OpenError(path, o);
    EXPECT_TRUE(Has(missing, "/detections")) << missing;
}

TEST(McapStream, CompressedPngImagesGiveTheSamePixels) {
    const TempDir dir("mcap_stream");
    Spec s;
    s.compressed = true;
    WriteRecording(dir.dir() + "/png.mcap", s);
    McapStream stream(dir.dir() + "/png.mcap", Options(s));
    const std::vector<StereoFrame> frames = ReadAll(stream);
    ASSERT_EQ(frames.size(), 4u);
    EXPECT_EQ(cv::norm(frames[2].left, Picture(2, s, 0), cv::NORM_INF), 0.0);
}

TEST(McapStream, OdometryTopicGivesThePosesWhereTfHasNoWorldFrame) {
    const TempDir dir("mcap_stream");
    Spec s;
    s.tf = false;
    s.odometry = true;
    WriteRecording(dir.dir() + "/odom.mcap", s);
    McapOptions o = Options();
    o.odom_topic = "/odom";
    McapStream stream(dir.dir() + "/odom.mcap", o);
    EXPECT_TRUE(stream.has_poses());
    EXPECT_TRUE(AnyHas(stream.messages(), "poses from /odom ('odom' -> 'base'"));
    const std::vector<StereoFrame> frames = ReadAll(stream);
    ASSERT_EQ(frames.size(), 4u);
    EXPECT_NEAR((frames[3].T_world_camera.translation() - Eigen::Vector3d(0.3, 0, 0.5)).norm(), 0,
                1e-12);
}

TEST(McapStream, WithoutTfOrOdometryTheStereoOdometryMakesThePoses) {
    const TempDir dir("mcap_stream");
    Spec s;
    s.tf = false;
    WriteRecording(dir.dir() + "/x.mcap", s);
    McapStream stream(dir.dir() + "/x.mcap", Options());
    EXPECT_FALSE(stream.has_poses());
    EXPECT_TRUE(AnyHas(stream.messages(), "the poses come from the stereo odometry"));
    EXPECT_EQ(ReadAll(stream).size(), 4u);
}

TEST(McapStream, FrameWithoutAPoseIsAnErrorUnlessSkipped) {
    const TempDir dir("mcap_stream");
    Spec s;
    s.tf_frames = 2;  // frames 2 and 3 are 100 and 200 ms past the last /tf
    const std::string path = dir.dir() + "/x.mcap";
    WriteRecording(path, s);
    McapStream strict(path, Options());
    const std::string error = InputErrorOf([&] { ReadAll(strict); });
    EXPECT_TRUE(Has(error, path + ": no pose for the frame at t = 10.2 s")) << error;
    EXPECT_TRUE(Has(error, "--skip-missing-poses")) << error;
    McapOptions o = Options();
    o.skip_frames_without_pose = true;
    McapStream skipping(path, o);
    EXPECT_EQ(ReadAll(skipping).size(), 2u);
    EXPECT_TRUE(Has(skipping.PassSummary(), "2 frames without a pose skipped"));
}

TEST(McapStream, Rosbag2FolderPlaysItsFilesInOrder) {
    const TempDir dir("mcap_stream");
    const fs::path folder = dir.path / "rec";
    fs::create_directories(folder);
    const Spec s;
    WriteRecording((folder / "rec_0.mcap").string(), s, 0, 2);
    WriteRecording((folder / "rec_1.mcap").string(), s, 2, 4);
    std::ofstream(folder / "metadata.yaml")
        << "rosbag2_bagfile_information:\n  version: 8\n  storage_identifier: mcap\n"
           "  relative_file_paths:\n    - rec_0.mcap\n    - rec_1.mcap\n"
           "  compression_format: \"\"\n";
    EXPECT_TRUE(IsMcapRecordingPath(folder.string()));
    McapStream stream(folder.string(), Options());
    const std::vector<StereoFrame> frames = ReadAll(stream);
    ASSERT_EQ(frames.size(), 4u);
    EXPECT_EQ(stream.expected_frames(), 4u);
    EXPECT_LT(frames[1].time_s, frames[2].time_s);
    EXPECT_EQ(cv::norm(frames[3].left, Picture(3, s, 0), cv::NORM_INF), 0.0);
}

TEST(McapStream, MetadataOfAnotherStorageOrAMissingFileIsNamed) {
    const TempDir dir("mcap_stream");
    const std::string metadata = dir.Write(
        "metadata.yaml",
        "rosbag2_bagfile_information:\n  storage_identifier: sqlite3\n"
        "  relative_file_paths: [x_0.db3]\n");
    std::string error = OpenError(dir.dir(), Options());
    EXPECT_TRUE(Has(error, metadata + ": field 'storage_identifier': 'sqlite3'")) << error;
    dir.Write("metadata.yaml", "rosbag2_bagfile_information:\n  storage_identifier: mcap\n"
                               "  relative_file_paths: [gone_0.mcap]\n");
    error = OpenError(dir.dir(), Options());
    EXPECT_TRUE(Has(error, "gone_0.mcap is not a file")) << error;
}

TEST(McapStream, MissingTopicListsTheRecordingsImageTopics) {
    const TempDir dir("mcap_stream");
    const std::string path = dir.dir() + "/x.mcap";
    WriteRecording(path, {});
    McapOptions o = Options();
    o.left_topic = "/nope/image";
    const std::string error = OpenError(path, o);
    EXPECT_TRUE(Has(error, path + ": topic '/nope/image' (--left-topic) is not in the recording"))
        << error;
    EXPECT_TRUE(Has(error, "'" + kLeft + "', '" + kRight + "'")) << error;
}

TEST(McapStream, WrongTypeAndEncodingsAreNamedWithTheTopic) {
    const TempDir dir("mcap_stream");
    const std::string path = dir.dir() + "/x.mcap";
    WriteRecording(path, {});
    McapOptions o = Options();
    o.left_topic = "/odom";
    o.left_info_topic = "/cam/left/camera_info";
    EXPECT_TRUE(Has(OpenError(path, o), "topic '/odom' (--left-topic) has type "
                                        "'nav_msgs/msg/Odometry'"));
    Spec s;
    s.message_encoding = "json";
    WriteRecording(dir.dir() + "/json.mcap", s);
    const std::string json = OpenError(dir.dir() + "/json.mcap", Options());
    EXPECT_TRUE(Has(json, "json.mcap: topic '" + kLeft + "': message encoding 'json'")) << json;
    s = {};
    s.schema_encoding = "ros2idl";
    WriteRecording(dir.dir() + "/idl.mcap", s);
    const std::string idl = OpenError(dir.dir() + "/idl.mcap", Options());
    EXPECT_TRUE(Has(idl, "idl.mcap: topic '" + kLeft + "': schema encoding 'ros2idl'")) << idl;
}

TEST(McapStream, TopicWithoutCameraInfoIsNamed) {
    const TempDir dir("mcap_stream");
    Spec s;
    s.camera_info = false;
    const std::string path = dir.dir() + "/x.mcap";
    WriteRecording(path, s);
    const std::string error = OpenError(path, Options());
    EXPECT_TRUE(Has(error, path + ": topic '/cam/left/camera_info' (the camera_info of " + kLeft))
        << error;
    EXPECT_TRUE(Has(error, "has no messages")) << error;
}

TEST(McapStream, ImageOfAnotherSizeThanItsCameraInfoIsNamed) {
    const TempDir dir("mcap_stream");
    Spec s;
    s.width = 60;
    const std::string path = dir.dir() + "/x.mcap";
    WriteRecording(path, s);
    const std::string error = OpenError(path, Options());
    EXPECT_TRUE(Has(error, path + ": " + kLeft + ": image of 60x48 at stamp 10.000000000")) << error;
    EXPECT_TRUE(Has(error, "camera_info (/cam/left/camera_info) says 64x48")) << error;
}

TEST(McapStream, UnsynchronisableStampsSayHowFarApartAndPairWithinMaxStereoDt) {
    const TempDir dir("mcap_stream");
    Spec s;
    s.right_offset_ns = 3 * kMs;
    const std::string path = dir.dir() + "/x.mcap";
    WriteRecording(path, s);
    const std::string error = OpenError(path, Options());
    EXPECT_TRUE(Has(error, path + ": " + kLeft + " and " + kRight + ": unsynchronisable stamps"))
        << error;
    EXPECT_TRUE(Has(error, "--max-stereo-dt S pairs the nearest stamps within S >= 0.003 s"))
        << error;
    McapOptions o = Options();
    o.max_stereo_dt_s = 0.005;
    McapStream stream(path, o);
    EXPECT_EQ(ReadAll(stream).size(), 4u);
}

TEST(McapStream, TruncatedFileAndBadCrcAreNamed) {
    const TempDir dir("mcap_stream");
    const std::string path = dir.dir() + "/x.mcap";
    WriteRecording(path, {});
    const std::string bytes = test::ReadFile(path);
    std::ofstream(dir.dir() + "/cut.mcap", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    const std::string cut = OpenError(dir.dir() + "/cut.mcap", Options());
    EXPECT_TRUE(Has(cut, dir.dir() + "/cut.mcap: truncated")) << cut;
    std::string flipped = bytes;
    flipped[bytes.size() / 3] = static_cast<char>(flipped[bytes.size() / 3] ^ 0x40);
    std::ofstream(dir.dir() + "/crc.mcap", std::ios::binary) << flipped;
    const std::string crc = OpenError(dir.dir() + "/crc.mcap", Options());
    EXPECT_TRUE(Has(crc, dir.dir() + "/crc.mcap: ")) << crc;
    EXPECT_TRUE(Has(crc, "CRC")) << crc;
}

TEST(McapStream, CorruptBytesAnywhereAreAnInputErrorNeverACrash) {
    const TempDir dir("mcap_stream");
    const std::string path = dir.dir() + "/x.mcap";
    WriteRecording(path, {});
    const std::string bytes = test::ReadFile(path);
    std::mt19937 rng(7);
    const std::string bad = dir.dir() + "/bad.mcap";
    for (int trial = 0; trial < 40; ++trial) {
        std::string b = bytes;
        const size_t at = std::uniform_int_distribution<size_t>(0, b.size() - 1)(rng);
        b[at] = static_cast<char>(b[at] ^ (1 + trial % 255));
        std::ofstream(bad, std::ios::binary) << b;
        try {
            McapStream stream(bad, Options());
            ReadAll(stream);
        } catch (const InputError& e) {
            EXPECT_TRUE(Has(e.what(), bad)) << e.what();
        }
    }
}

}  // namespace
}  // namespace dynobs::ros2
