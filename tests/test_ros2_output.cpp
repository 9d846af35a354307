/// ros2/src/dynobs_ros2: the ROS 2 recordings that dynobs writes (Ros2Recording, StereoMcapWriter,
/// ResultsMcap) and their conversions, read back with McapReader and decoded with the structs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "dynobs/io/errors.hpp"
#include "dynobs_ros2/foxglove_json.hpp"
#include "dynobs_ros2/mcap_reader.hpp"
#include "dynobs_ros2/results_mcap.hpp"
#include "dynobs_ros2/ros2_conversions.hpp"
#include "dynobs_ros2/stereo_mcap.hpp"
#include "result_fixtures.hpp"
#include "temp_dir.hpp"

namespace dynobs::ros2 {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

using test::TestCamera;
using test::TwoObjectResult;

/// The fixture's frame at `time_s`.
FrameResult ResultAt(double time_s) {
    FrameResult r = TwoObjectResult();
    r.time_s = time_s;
    return r;
}

/// An empty 20 x 20 cost grid.
CostGrid SmallGrid() {
    CostGridConfig config;
    config.width_cells = config.height_cells = 20;
    return CostGrid(config);
}

/// Every message of `file` per topic, its bytes; and each channel's schema name by topic.
struct Contents {
    std::map<std::string, std::vector<std::string>> messages;
    std::map<std::string, std::string> types;
    std::map<std::string, std::string> qos;
};
Contents Read(const fs::path& file) {
    McapReader reader(file.string());
    Contents c;
    for (const auto& [id, channel] : reader.channels()) {
        c.types[channel.topic] = reader.schemas().at(channel.schema_id).name;
        c.qos[channel.topic] = channel.metadata.at("offered_qos_profiles");
    }
    while (const auto m = reader.Next()) c.messages[m->channel->topic].push_back(m->data);
    return c;
}
template <typename M>
M DecodeBytes(const std::string& bytes) {
    return Decode<M>(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

TEST(Ros2Conversions, NanosecondsAreTheDecimalTextsNotTheProduct) {
    EXPECT_EQ(ToNanoseconds(1.05, "t"), 1'050'000'000u);
    EXPECT_EQ(ToNanoseconds(0.1, "t"), 100'000'000u);
    EXPECT_EQ(ToNanoseconds(1700000000.25, "t"), 1'700'000'000'250'000'000u);
    EXPECT_EQ(ToTime(1'050'000'000).sec, 1);
    EXPECT_EQ(ToTime(1'050'000'000).nanosec, 50'000'000u);
    EXPECT_THROW(ToNanoseconds(-0.5, "t"), InputError);
    EXPECT_THROW(ToNanoseconds(std::nan(""), "t"), InputError);
    EXPECT_THROW(ToNanoseconds(3e9, "t"), InputError);  // past int32 seconds
}

TEST(Ros2Conversions, ImagesAreMono8OrBgr8RowsWithoutPaddingAndOthersAreRefused) {
    cv::Mat wide(4, 6, CV_8UC1, cv::Scalar(5));
    const cv::Mat view = wide(cv::Rect(1, 0, 3, 4));  // rows with a stride of 6
    const Image image = ToImage(view, MakeHeader(0, "f"), "t");
    EXPECT_EQ(image.encoding, "mono8");
    EXPECT_EQ(image.step, 3u);
    EXPECT_EQ(image.data, std::vector<std::uint8_t>(12, 5));
    EXPECT_EQ(ToImage(cv::Mat(2, 2, CV_8UC3), MakeHeader(0, "f"), "t").step, 6u);
    EXPECT_THROW(ToImage(cv::Mat(2, 2, CV_32FC1), MakeHeader(0, "f"), "t"), InputError);
    const CompressedImage png = ToPngImage(wide, MakeHeader(0, "f"), "t");
    EXPECT_EQ(png.data[1], 'P');
}

TEST(StereoMcapWriter, WritesTheReferenceTopicsWithTfStaticLatchedOnce) {
    const TempDir dir("ros2_output");
    const fs::path file = dir.path / "stereo.mcap";
    StereoMcapWriter writer(file.string(), TestCamera(), StereoMcapOptions{}, false);
    const cv::Mat grey(240, 320, CV_8UC1, cv::Scalar(100));
    const std::vector<Box2D> people{Box2D{1.f, 2.f, 3.f, 4.f, 0.5f, -1}};
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
    for (int i = 0; i < 3; ++i) writer.Add(0.05 * i, grey, grey, T, &people);
    writer.Close();
    const Contents c = Read(file);
    EXPECT_EQ(c.messages.at("/tf_static").size(), 1u);
    EXPECT_NE(c.qos.at("/tf_static").find("durability: 1"), std::string::npos);
    EXPECT_NE(c.qos.at("/tf").find("durability: 2"), std::string::npos);
    for (const char* topic :
         {"/tf", "/stereo/left/image_rect", "/stereo/right/image_rect", "/stereo/left/camera_info",
          "/stereo/right/camera_info", "/stereo/left/people"})
        EXPECT_EQ(c.messages.at(topic).size(), 3u) << topic;
    EXPECT_EQ(c.types.at("/stereo/left/people"), "dynobs_msgs/msg/ImageBoxArray");
    const auto info = DecodeBytes<CameraInfo>(c.messages.at("/stereo/right/camera_info")[1]);
    EXPECT_DOUBLE_EQ(info.p[3], -36.0);
    EXPECT_EQ(info.header.stamp.nanosec, 50'000'000u);
    EXPECT_EQ(info.width, 320u);
    const auto tf = DecodeBytes<TFMessage>(c.messages.at("/tf")[0]);
    EXPECT_DOUBLE_EQ(tf.transforms[0].transform.translation.y, 2.0);
    EXPECT_DOUBLE_EQ(tf.transforms[0].transform.rotation.w, 1.0);
    const auto boxes = DecodeBytes<ImageBoxArray>(c.messages.at("/stereo/left/people")[2]);
    ASSERT_EQ(boxes.boxes.size(), 1u);
    EXPECT_FLOAT_EQ(boxes.boxes[0].height, 4.f);
    EXPECT_EQ(boxes.header.frame_id, "stereo_left_optical");
}

TEST(StereoMcapWriter, CompressedWritesPngOnImageCompressedOnly) {
    const TempDir dir("ros2_output");
    const fs::path file = dir.path / "png.mcap";
    StereoMcapOptions options;
    options.compressed = true;
    StereoMcapWriter writer(file.string(), TestCamera(), options, false);
    const cv::Mat grey(240, 320, CV_8UC1, cv::Scalar(100));
    writer.Add(1.0, grey, grey, Eigen::Isometry3d::Identity(), nullptr);
    writer.Close();
    const Contents c = Read(file);
    EXPECT_EQ(c.messages.count("/stereo/left/image_rect"), 0u);
    EXPECT_EQ(c.messages.count("/stereo/left/people"), 0u);
    const auto png =
        DecodeBytes<CompressedImage>(c.messages.at("/stereo/right/image_rect/compressed")[0]);
    EXPECT_EQ(png.format, "mono8; png compressed ");
}

TEST(ResultsMcap, EveryTopicOncePerFrameInTheWorldFrameWithTheSharedContent) {
    const TempDir dir("ros2_output");
    const fs::path file = dir.path / "results.mcap";
    const CostGrid grid = SmallGrid();
    StereoFrame frame;
    frame.left = cv::Mat(240, 320, CV_8UC1, cv::Scalar(80));
    frame.camera = TestCamera();
    ResultsMcap results(file.string(), ResultFrames{}, false);
    for (int i = 0; i < 2; ++i) results.Add(frame, ResultAt(1.0 + 0.1 * i), grid);
    results.Close();
    EXPECT_EQ(results.frames(), 2u);
    const Contents c = Read(file);
    ASSERT_EQ(c.messages.size(), ResultTopics().size());
    for (const std::string& topic : ResultTopics())
        EXPECT_EQ(c.messages.at(topic).size(), 2u) << topic;
    EXPECT_EQ(c.types.at("/dynobs/costmap/dynamic"), "nav_msgs/msg/OccupancyGrid");
    const auto tracks = DecodeBytes<TrackedObjectArray>(c.messages.at("/dynobs/tracks")[1]);
    EXPECT_EQ(tracks.header.frame_id, "world");
    EXPECT_EQ(tracks.header.stamp.nanosec, 100'000'000u);
    ASSERT_EQ(tracks.objects.size(), 2u);
    EXPECT_EQ(tracks.objects[0].id, 7);
    EXPECT_TRUE(tracks.objects[1].lost);
    const auto markers = DecodeBytes<MarkerArray>(c.messages.at("/dynobs/markers")[1]);
    EXPECT_EQ(markers.markers[0].action, Marker::kDeleteAll);
    EXPECT_EQ(markers.markers[1].type, Marker::kCube);
    EXPECT_DOUBLE_EQ(markers.markers[1].pose.orientation.w, 1.0);
    const auto occupancy = DecodeBytes<OccupancyGrid>(c.messages.at("/dynobs/costmap/static")[0]);
    EXPECT_EQ(occupancy.info.width, 20u);
    EXPECT_EQ(occupancy.data, OccupancyValues(grid.static_layer()));
    const auto cloud = DecodeBytes<PointCloud2>(c.messages.at("/dynobs/cloud")[0]);
    EXPECT_EQ(cloud.data, ClassifiedCloudPoints(ResultAt(1.0)).data);
    EXPECT_EQ(cloud.row_step, 3u * 24u);
    ASSERT_EQ(cloud.fields.size(), 6u);
    EXPECT_EQ(cloud.fields[4].name, "track_id");
    const auto overlay = DecodeBytes<Image>(c.messages.at("/dynobs/overlay")[0]);
    EXPECT_EQ(overlay.encoding, "bgr8");
    EXPECT_EQ(overlay.header.frame_id, "dynobs_camera");
    EXPECT_EQ(overlay.width, 320u);
}

TEST(FoxgloveJson, Base64IsRfc4648WithPadding) {
    const std::string text = "Man";
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
    EXPECT_EQ(Base64(bytes, 3), "TWFu");
    EXPECT_EQ(Base64(bytes, 2), "TWE=");
    EXPECT_EQ(Base64(bytes, 1), "TQ==");
    EXPECT_EQ(Base64(bytes, 0), "");
}

TEST(FoxgloveJson, GridIsTheOccupancyValuesAndSceneStartsByDeletingEverything) {
    GridLayer layer;
    layer.width = 3;
    layer.height = 1;
    layer.resolution_m = 0.5;
    layer.origin_x_m = -1.0;
    layer.cost = {0, 254, 253};  // occupancy 0, 100, 99: bytes 0x00 0x64 0x63
    const std::string grid = FoxgloveGridJson(layer, 1'500'000'000, "world");
    EXPECT_NE(grid.find("\"timestamp\":{\"sec\":1,\"nsec\":500000000}"), std::string::npos) << grid;
    EXPECT_NE(grid.find("\"column_count\":3,\"cell_size\":{\"x\":0.5,\"y\":0.5}"),
              std::string::npos)
        << grid;
    EXPECT_NE(grid.find("\"position\":{\"x\":-1,"), std::string::npos) << grid;
    EXPECT_NE(grid.find("\"type\":2}],\"data\":\"AGRj\"}"), std::string::npos) << grid;
    ResultMarkers builder;
    const std::string scene = FoxgloveSceneJson(builder.Build(ResultAt(1.0)), 7, "world");
    EXPECT_EQ(scene.rfind("{\"deletions\":[{\"timestamp\":{\"sec\":0,\"nsec\":7},\"type\":1", 0),
              0u)
        << scene;
    for (const char* part : {"\"id\":\"boxes/7\"", "\"cubes\":[", "\"texts\":[",
                             "\"text\":\"7 person\"", "\"arrows\":[", "\"cylinders\":["})
        EXPECT_NE(scene.find(part), std::string::npos) << part << " in " << scene;
    EXPECT_NE(FoxgloveGridSchema().find("\"title\":\"foxglove.Grid\""), std::string::npos);
    EXPECT_NE(FoxgloveSceneUpdateSchema().find("\"title\":\"foxglove.CubePrimitive\""),
              std::string::npos);
}

TEST(ResultsMcap, FoxgloveSchemasAreFiveJsonTopicsPerFrameInAFileOfNoProfile) {
    const TempDir dir("ros2_output");
    const fs::path file = dir.path / "scene.mcap";
    const CostGrid grid = SmallGrid();
    ResultsMcap scene(file.string(), ResultFrames{}, false, ResultSchemas::kFoxglove);
    for (int i = 0; i < 2; ++i) scene.Add(StereoFrame{}, ResultAt(1.0 + 0.1 * i), grid);
    scene.Close();
    McapReader reader(file.string());
    EXPECT_EQ(reader.header().profile, "");
    std::map<std::string, int> counts;
    while (const auto m = reader.Next()) {
        ++counts[m->channel->topic];
        EXPECT_EQ(m->channel->message_encoding, "json");
        EXPECT_EQ(reader.schemas().at(m->channel->schema_id).encoding, "jsonschema");
    }
    ASSERT_EQ(counts.size(), FoxgloveResultTopics().size());
    for (const std::string& topic : FoxgloveResultTopics()) EXPECT_EQ(counts[topic], 2) << topic;
}

TEST(Ros2Recording, RefusesAFileItDidNotWriteAndReplacesItsOwnOnlyWhenTold) {
    const TempDir dir("ros2_output");
    const std::string notes = dir.Write("notes.mcap", "my notes\n");
    EXPECT_THROW(Ros2Recording(notes, true), InputError);
    EXPECT_FALSE(IsDynobsMcap(notes));
    EXPECT_THROW(Ros2Recording(dir.dir(), true), InputError);  // a folder
    const std::string own = (dir.path / "own.mcap").string();
    {
        Ros2Recording recording(own, false);
        recording.Write("/tf", 5, TFMessage{});
        recording.Close();
        EXPECT_EQ(recording.counts().at("/tf"), 1u);
    }
    EXPECT_TRUE(IsDynobsMcap(own));
    try {
        Ros2Recording again(own, false);
        ADD_FAILURE() << "replaced without --force";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("pass --force"), std::string::npos) << e.what();
    }
    Ros2Recording replaced(own, true);
    replaced.Close();
    EXPECT_TRUE(IsDynobsMcap(own));
    {
        Ros2Recording unfinished((dir.path / "gone.mcap").string(), false);
        unfinished.Write("/tf", 5, TFMessage{});
    }  // no Close: nothing under the name, no partial file
    EXPECT_FALSE(fs::exists(dir.path / "gone.mcap"));
    for (const fs::directory_entry& e : fs::directory_iterator(dir.path))
        EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace dynobs::ros2
