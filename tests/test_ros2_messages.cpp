// The ROS 2 messages: hand-derived bytes, round trips of every type (seeded), truncated and
// corrupt input, big endian, the ros2msg schemas, and the schema-driven dump against the structs.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>

#include "dynobs_ros2/cdr_dump.hpp"
#include "dynobs_ros2/ros2_messages.hpp"

namespace dynobs::ros2 {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::string ErrorOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const InputError& error) {
        return error.what();
    }
    return "(no InputError)";
}

/// Non-trivial field values: every number random, strings and sequences of random lengths.
class Random {
public:
    explicit Random(unsigned seed) : engine_(seed) {}
    double Real() { return std::uniform_real_distribution<double>(-1e3, 1e3)(engine_); }
    float Float() { return static_cast<float>(Real()); }
    template <typename T>
    T Int() {
        return static_cast<T>(engine_());
    }
    bool Bool() { return engine_() % 2 == 1; }
    std::size_t Count(std::size_t max) { return engine_() % (max + 1); }
    std::string Text() {
        static const char kChars[] = "abcXYZ_/0189 \"\\";
        std::string text(Count(9), 'a');
        for (char& c : text) c = kChars[Count(sizeof(kChars) - 2)];
        return text;
    }
    template <typename T>
    std::vector<T> Numbers(std::size_t max) {
        std::vector<T> values(Count(max));
        for (T& value : values) value = std::is_floating_point_v<T> ? T(Real()) : Int<T>();
        return values;
    }
    template <typename T, std::size_t N>
    std::array<T, N> Array() {
        std::array<T, N> values{};
        for (T& value : values) value = T(Real());
        return values;
    }
    template <typename T>
    std::vector<T> Messages(std::size_t max);

private:
    std::mt19937 engine_;
};

void Fill(Random& r, Time& m) { m = {r.Int<std::int32_t>(), r.Int<std::uint32_t>()}; }
void Fill(Random& r, Duration& m) { m = {r.Int<std::int32_t>(), r.Int<std::uint32_t>()}; }
void Fill(Random& r, Header& m) {
    Fill(r, m.stamp);
    m.frame_id = r.Text();
}
void Fill(Random& r, ColorRGBA& m) { m = {r.Float(), r.Float(), r.Float(), r.Float()}; }
void Fill(Random& r, Point& m) { m = {r.Real(), r.Real(), r.Real()}; }
void Fill(Random& r, Vector3& m) { m = {r.Real(), r.Real(), r.Real()}; }
void Fill(Random& r, Quaternion& m) { m = {r.Real(), r.Real(), r.Real(), r.Real()}; }
void Fill(Random& r, Pose& m) {
    Fill(r, m.position);
    Fill(r, m.orientation);
}
void Fill(Random& r, Transform& m) {
    Fill(r, m.translation);
    Fill(r, m.rotation);
}
void Fill(Random& r, TransformStamped& m) {
    Fill(r, m.header);
    m.child_frame_id = r.Text();
    Fill(r, m.transform);
}
void Fill(Random& r, PoseWithCovariance& m) {
    Fill(r, m.pose);
    m.covariance = r.Array<double, 36>();
}
void Fill(Random& r, Twist& m) {
    Fill(r, m.linear);
    Fill(r, m.angular);
}
void Fill(Random& r, TwistWithCovariance& m) {
    Fill(r, m.twist);
    m.covariance = r.Array<double, 36>();
}
void Fill(Random& r, Image& m) {
    Fill(r, m.header);
    m.height = r.Int<std::uint32_t>();
    m.width = r.Int<std::uint32_t>();
    m.encoding = r.Text();
    m.is_bigendian = r.Int<std::uint8_t>();
    m.step = r.Int<std::uint32_t>();
    m.data = r.Numbers<std::uint8_t>(40);
}
void Fill(Random& r, CompressedImage& m) {
    Fill(r, m.header);
    m.format = r.Text();
    m.data = r.Numbers<std::uint8_t>(40);
}
void Fill(Random& r, RegionOfInterest& m) {
    m = {r.Int<std::uint32_t>(), r.Int<std::uint32_t>(), r.Int<std::uint32_t>(),
         r.Int<std::uint32_t>(), r.Bool()};
}
void Fill(Random& r, CameraInfo& m) {
    Fill(r, m.header);
    m.height = r.Int<std::uint32_t>();
    m.width = r.Int<std::uint32_t>();
    m.distortion_model = r.Text();
    m.d = r.Numbers<double>(8);
    m.k = r.Array<double, 9>();
    m.r = r.Array<double, 9>();
    m.p = r.Array<double, 12>();
    m.binning_x = r.Int<std::uint32_t>();
    m.binning_y = r.Int<std::uint32_t>();
    Fill(r, m.roi);
}
void Fill(Random& r, PointField& m) {
    m = {r.Text(), r.Int<std::uint32_t>(), r.Int<std::uint8_t>(), r.Int<std::uint32_t>()};
}
void Fill(Random& r, PointCloud2& m) {
    Fill(r, m.header);
    m.height = r.Int<std::uint32_t>();
    m.width = r.Int<std::uint32_t>();
    m.fields = r.Messages<PointField>(4);
    m.is_bigendian = r.Bool();
    m.point_step = r.Int<std::uint32_t>();
    m.row_step = r.Int<std::uint32_t>();
    m.data = r.Numbers<std::uint8_t>(40);
    m.is_dense = r.Bool();
}
void Fill(Random& r, TFMessage& m) { m.transforms = r.Messages<TransformStamped>(3); }
void Fill(Random& r, Odometry& m) {
    Fill(r, m.header);
    m.child_frame_id = r.Text();
    Fill(r, m.pose);
    Fill(r, m.twist);
}
void Fill(Random& r, MapMetaData& m) {
    Fill(r, m.map_load_time);
    m.resolution = r.Float();
    m.width = r.Int<std::uint32_t>();
    m.height = r.Int<std::uint32_t>();
    Fill(r, m.origin);
}
void Fill(Random& r, OccupancyGrid& m) {
    Fill(r, m.header);
    Fill(r, m.info);
    m.data = r.Numbers<std::int8_t>(40);
}
void Fill(Random& r, UVCoordinate& m) { m = {r.Float(), r.Float()}; }
void Fill(Random& r, MeshFile& m) { m = {r.Text(), r.Numbers<std::uint8_t>(20)}; }
void Fill(Random& r, Marker& m) {
    Fill(r, m.header);
    m.ns = r.Text();
    m.id = r.Int<std::int32_t>();
    m.type = r.Int<std::int32_t>();
    m.action = r.Int<std::int32_t>();
    Fill(r, m.pose);
    Fill(r, m.scale);
    Fill(r, m.color);
    Fill(r, m.lifetime);
    m.frame_locked = r.Bool();
    m.points = r.Messages<Point>(3);
    m.colors = r.Messages<ColorRGBA>(3);
    m.texture_resource = r.Text();
    Fill(r, m.texture);
    m.uv_coordinates = r.Messages<UVCoordinate>(3);
    m.text = r.Text();
    m.mesh_resource = r.Text();
    Fill(r, m.mesh_file);
    m.mesh_use_embedded_materials = r.Bool();
}
void Fill(Random& r, MarkerArray& m) { m.markers = r.Messages<Marker>(2); }
void Fill(Random& r, TrackedObject& m) {
    m.id = r.Int<std::int32_t>();
    m.object_class = r.Int<std::uint8_t>();
    Fill(r, m.position);
    Fill(r, m.velocity);
    m.covariance = r.Array<double, 16>();
    Fill(r, m.box_min);
    Fill(r, m.box_max);
    m.point_count = r.Int<std::uint32_t>();
    m.lost = r.Bool();
}
void Fill(Random& r, TrackedObjectArray& m) {
    Fill(r, m.header);
    m.objects = r.Messages<TrackedObject>(3);
}
void Fill(Random& r, ImageBox& m) { m = {r.Float(), r.Float(), r.Float(), r.Float(), r.Float()}; }
void Fill(Random& r, ImageBoxArray& m) {
    Fill(r, m.header);
    m.boxes = r.Messages<ImageBox>(3);
}

template <typename T>
std::vector<T> Random::Messages(std::size_t max) {
    std::vector<T> values(Count(max));
    for (T& value : values) Fill(*this, value);
    return values;
}

template <typename T>
T Make(unsigned seed) {
    Random random(seed);
    T msg;
    Fill(random, msg);
    return msg;
}

template <typename T>
class Ros2Message : public ::testing::Test {};
using AllTypes =
    ::testing::Types<Time, Duration, Header, ColorRGBA, Point, Vector3, Quaternion, Pose, Transform,
                     TransformStamped, PoseWithCovariance, Twist, TwistWithCovariance, Image,
                     CompressedImage, RegionOfInterest, CameraInfo, PointField, PointCloud2,
                     TFMessage, Odometry, MapMetaData, OccupancyGrid, UVCoordinate, MeshFile,
                     Marker, MarkerArray, TrackedObject, TrackedObjectArray, ImageBox,
                     ImageBoxArray>;
TYPED_TEST_SUITE(Ros2Message, AllTypes);

TYPED_TEST(Ros2Message, RoundTripsThroughCdrInBothEndiannesses) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const TypeParam msg = Make<TypeParam>(seed);
        const Bytes bytes = Encode(msg);
        EXPECT_EQ(Encode(Decode<TypeParam>(bytes)), bytes) << "seed " << seed;
        const Bytes big = Encode(msg, CdrEndian::kBig);
        ASSERT_EQ(big.size(), bytes.size());
        EXPECT_EQ(Encode(Decode<TypeParam>(big)), bytes) << "seed " << seed;
        EXPECT_EQ(Reencode(TypeParam::kTypeName, bytes.data(), bytes.size()), bytes);
    }
}

TYPED_TEST(Ros2Message, TheSchemaDrivenDumpReadsExactlyTheStructsBytes) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const Bytes bytes = Encode(Make<TypeParam>(seed));
        const CdrDump dump = DumpCdr(TypeParam::kTypeName, bytes.data(), bytes.size());
        EXPECT_EQ(dump.bytes_read, bytes.size()) << "seed " << seed << ": " << dump.json;
        const Bytes big = Encode(Make<TypeParam>(seed), CdrEndian::kBig);
        EXPECT_EQ(DumpCdr(TypeParam::kTypeName, big.data(), big.size()).json, dump.json);
    }
}

TYPED_TEST(Ros2Message, EveryTruncationIsAnInputError) {
    const Bytes bytes = Encode(Make<TypeParam>(7));
    for (std::size_t size = 0; size < bytes.size(); ++size) {
        const Bytes prefix(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(size));
        EXPECT_THROW(Decode<TypeParam>(prefix), InputError) << size << " of " << bytes.size();
        EXPECT_THROW(DumpCdr(TypeParam::kTypeName, prefix.data(), prefix.size()), InputError);
    }
}

TYPED_TEST(Ros2Message, CorruptBytesGiveAMessageOrAnInputErrorNeverACrash) {
    std::mt19937 engine(11);
    const Bytes bytes = Encode(Make<TypeParam>(3));
    for (int trial = 0; trial < 300; ++trial) {
        Bytes corrupt = bytes;
        for (int flips = 0; flips < 3; ++flips) {
            corrupt[engine() % corrupt.size()] = static_cast<std::uint8_t>(engine());
        }
        try {
            Decode<TypeParam>(corrupt);
            DumpCdr(TypeParam::kTypeName, corrupt.data(), corrupt.size());
        } catch (const InputError&) {
        }
    }
}

TYPED_TEST(Ros2Message, HasASchemaWhoseEveryDependencyIsKnown) {
    const std::string schema = Ros2MsgSchema(TypeParam::kTypeName);
    EXPECT_EQ(schema.rfind(*FindMessageDefinition(TypeParam::kTypeName), 0), 0u);
    std::istringstream lines(schema);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("MSG: ", 0) == 0) {
            EXPECT_NE(FindMessageDefinition(line.substr(5)), nullptr) << line;
            EXPECT_EQ(schema.find(line + "\n"), schema.rfind(line + "\n")) << line << " twice";
        }
    }
}

TEST(Ros2Messages, HeaderHasHandDerivedBytes) {
    Header header;
    header.stamp = {1, 2};
    header.frame_id = "map";
    const Bytes expected{0,   1,   0,   0,  // CDR_LE
                         1,   0,   0,   0,  // stamp.sec
                         2,   0,   0,   0,  // stamp.nanosec
                         4,   0,   0,   0,  // frame_id: 3 bytes and the NUL
                         'm', 'a', 'p', 0};
    EXPECT_EQ(Encode(header), expected);
    const Header decoded = Decode<Header>(expected);
    EXPECT_EQ(decoded.stamp.sec, 1);
    EXPECT_EQ(decoded.stamp.nanosec, 2u);
    EXPECT_EQ(decoded.frame_id, "map");
    EXPECT_EQ(DumpCdr("std_msgs/msg/Header", expected.data(), expected.size()).json,
              R"({"stamp":{"sec":1,"nanosec":2},"frame_id":"map"})");
}

Image SmallImage() {
    Image image;
    image.header.stamp = {0x10, 0x20};
    image.header.frame_id = "cam";
    image.height = 2;
    image.width = 3;
    image.encoding = "mono8";
    image.is_bigendian = 1;
    image.step = 3;
    image.data = {1, 2, 3, 4, 5, 6};
    return image;
}

TEST(Ros2Messages, ImageHasHandDerivedBytesWithPaddingBeforeStep) {
    const Bytes expected{0,    1, 0, 0,                                // CDR_LE
                         0x10, 0, 0, 0, 0x20, 0,   0,   0,             // header.stamp (offset 0)
                         4,    0, 0, 0, 'c',  'a', 'm', 0,             // header.frame_id (8)
                         2,    0, 0, 0, 3,    0,   0,   0,             // height, width (16)
                         6,    0, 0, 0, 'm',  'o', 'n', 'o', '8', 0,   // encoding (24)
                         1,    0,                                      // is_bigendian, padding (34)
                         3,    0, 0, 0,                                // step (36)
                         6,    0, 0, 0, 1,    2,   3,   4,   5,   6};  // data (40)
    EXPECT_EQ(Encode(SmallImage()), expected);
    const Image decoded = Decode<Image>(expected);
    EXPECT_EQ(decoded.encoding, "mono8");
    EXPECT_EQ(decoded.step, 3u);
    EXPECT_EQ(decoded.data, SmallImage().data);
}

TEST(Ros2Messages, BigEndianHeaderDecodesFromHandDerivedBytes) {
    const Bytes big{0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 4, 'm', 'a', 'p', 0};
    const Header header = Decode<Header>(big);
    EXPECT_EQ(header.stamp.sec, 1);
    EXPECT_EQ(header.stamp.nanosec, 2u);
    EXPECT_EQ(header.frame_id, "map");
    EXPECT_EQ(Encode(header, CdrEndian::kBig), big);
}

TEST(Ros2Messages, AnAbsurdDataCountNamesTypeFieldAndSizes) {
    Bytes bytes = Encode(SmallImage());
    for (std::size_t i = 44; i < 48; ++i) bytes[i] = 0xff;
    EXPECT_EQ(ErrorOf([&] { Decode<Image>(bytes); }),
              "CDR: sensor_msgs/msg/Image.data: a sequence of 4294967295 bytes in a message of "
              "54 bytes (6 left)");
    const Bytes markers{0, 1, 0, 0, 0xff, 0xff, 0xff, 0xff};
    EXPECT_EQ(ErrorOf([&] { Decode<MarkerArray>(markers); }),
              "CDR: visualization_msgs/msg/MarkerArray.markers: a sequence of 4294967295 "
              "messages in a message of 8 bytes (0 left)");
}

TEST(Ros2Messages, AnErrorInANestedSequenceNamesTheElement) {
    PointCloud2 cloud;
    cloud.fields = {{"x", 0, PointField::kFloat32, 1}, {"y", 4, PointField::kFloat32, 1}};
    Bytes bytes = Encode(cloud);
    const Bytes y_name{2, 0, 0, 0, 'y', 0};
    const auto at = std::search(bytes.begin(), bytes.end(), y_name.begin(), y_name.end());
    ASSERT_NE(at, bytes.end());
    *at = 0xf0;
    const std::string error = ErrorOf([&] { Decode<PointCloud2>(bytes); });
    EXPECT_EQ(error.rfind("CDR: sensor_msgs/msg/PointCloud2.fields[1].name: a sequence of 240 "
                          "bytes in a message of ",
                          0),
              0u)
        << error;
}

TEST(Ros2Messages, TheDumpEscapesStringsAndWritesNonFiniteFloatsAsNull) {
    Marker marker;
    marker.text = "a\"b\\c\n";
    marker.scale.x = std::numeric_limits<double>::quiet_NaN();
    const Bytes bytes = Encode(marker);
    const std::string json = DumpCdr(Marker::kTypeName, bytes.data(), bytes.size()).json;
    EXPECT_NE(json.find(R"("text":"a\"b\\c\u000a")"), std::string::npos) << json;
    EXPECT_NE(json.find(R"("scale":{"x":null,"y":0,"z":0})"), std::string::npos) << json;
}

TEST(Ros2Messages, AnUnknownTypeIsAnInputError) {
    const Bytes bytes = Encode(Header{});
    EXPECT_THROW(Ros2MsgSchema("foo_msgs/msg/Bar"), InputError);
    EXPECT_THROW(Reencode("foo_msgs/msg/Bar", bytes.data(), bytes.size()), InputError);
    EXPECT_THROW(DumpCdr("foo_msgs/msg/Bar", bytes.data(), bytes.size()), InputError);
    EXPECT_FALSE(HasMessageCodec("foo_msgs/msg/Bar"));
    EXPECT_EQ(FindMessageDefinition("foo_msgs/Bar"), nullptr);
}

TEST(Ros2Messages, EveryKnownTypeHasACodecAndTakesEitherNameForm) {
    const std::vector<std::string> types = KnownMessageTypes();
    EXPECT_EQ(types.size(), 31u);
    for (const std::string& type : types) {
        EXPECT_TRUE(HasMessageCodec(type)) << type;
        EXPECT_EQ(FindMessageDefinition(type), FindMessageDefinition(ShortTypeName(type)));
    }
    EXPECT_EQ(ShortTypeName("sensor_msgs/msg/Image"), "sensor_msgs/Image");
    EXPECT_EQ(ShortTypeName("sensor_msgs/Image"), "sensor_msgs/Image");
}

const std::string kRule = std::string(80, '=');

TEST(Ros2Messages, HeaderSchemaIsTheDefinitionThenTimeAsRosbag2WritesIt) {
    EXPECT_EQ(Ros2MsgSchema("std_msgs/msg/Header"),
              "builtin_interfaces/Time stamp\nstring frame_id\n"
              "\n" +
                  kRule + "\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n");
}

/// The "MSG: " names of a schema, in order.
std::vector<std::string> Dependencies(const std::string& schema) {
    std::vector<std::string> names;
    std::istringstream lines(schema);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("MSG: ", 0) == 0) names.push_back(line.substr(5));
    }
    return names;
}

TEST(Ros2Messages, SchemasListDependenciesDepthFirstInSortedOrderOnce) {
    EXPECT_EQ(Dependencies(Ros2MsgSchema("geometry_msgs/msg/TransformStamped")),
              (std::vector<std::string>{"geometry_msgs/Transform", "geometry_msgs/Quaternion",
                                        "geometry_msgs/Vector3", "std_msgs/Header",
                                        "builtin_interfaces/Time"}));
    EXPECT_EQ(
        Dependencies(Ros2MsgSchema("nav_msgs/msg/Odometry")),
        (std::vector<std::string>{
            "geometry_msgs/PoseWithCovariance", "geometry_msgs/Pose", "geometry_msgs/Point",
            "geometry_msgs/Quaternion", "geometry_msgs/TwistWithCovariance", "geometry_msgs/Twist",
            "geometry_msgs/Vector3", "std_msgs/Header", "builtin_interfaces/Time"}));
}

TEST(Ros2Messages, MarkerIsHumblesWithTextureAndMeshFile) {
    const std::vector<std::string> names =
        Dependencies(Ros2MsgSchema("visualization_msgs/msg/Marker"));
    EXPECT_EQ(names, (std::vector<std::string>{
                         "builtin_interfaces/Duration", "geometry_msgs/Point", "geometry_msgs/Pose",
                         "geometry_msgs/Quaternion", "geometry_msgs/Vector3",
                         "sensor_msgs/CompressedImage", "std_msgs/Header",
                         "builtin_interfaces/Time", "std_msgs/ColorRGBA",
                         "visualization_msgs/MeshFile", "visualization_msgs/UVCoordinate"}));
    const std::string& marker = *FindMessageDefinition("visualization_msgs/Marker");
    for (const char* line :
         {"string texture_resource\n", "sensor_msgs/CompressedImage texture\n",
          "UVCoordinate[] uv_coordinates\n", "MeshFile mesh_file\n", "int32 TRIANGLE_LIST=11\n"}) {
        EXPECT_NE(marker.find(line), std::string::npos) << line;
    }
}

TEST(Ros2Messages, CameraInfoUsesTheRos2FieldNames) {
    CameraInfo info;
    info.d = {0.5};
    const Bytes bytes = Encode(info);
    const std::string json = DumpCdr(CameraInfo::kTypeName, bytes.data(), bytes.size()).json;
    for (const char* name : {"\"d\":[0.5]", "\"k\":[", "\"r\":[", "\"p\":[", "\"roi\":{"}) {
        EXPECT_NE(json.find(name), std::string::npos) << name << " in " << json;
    }
}

/// A .msg file's field and constant lines: comments, blank lines and repeated spaces dropped.
std::string FieldLines(const std::string& path) {
    std::ifstream file(path);
    EXPECT_TRUE(file.good()) << path;
    std::string out;
    for (std::string line; std::getline(file, line);) {
        std::istringstream tokens(line.substr(0, line.find('#')));
        std::string token, joined;
        while (tokens >> token) joined += (joined.empty() ? "" : " ") + token;
        if (!joined.empty()) out += joined + "\n";
    }
    return out;
}

TEST(Ros2Messages, DynobsMsgsAreTheFieldsOfTheProjectsMsgFiles) {
    for (const char* name : {"TrackedObject", "TrackedObjectArray", "ImageBox", "ImageBoxArray"}) {
        const std::string path =
            std::string(DYNOBS_SOURCE_DIR) + "/ros/dynobs_msgs/msg/" + name + ".msg";
        const std::string* definition = FindMessageDefinition(std::string("dynobs_msgs/") + name);
        ASSERT_NE(definition, nullptr) << name;
        EXPECT_EQ(*definition, FieldLines(path)) << name;
    }
}

TEST(Ros2Messages, QuaternionDefaultsToTheIdentityAsTheDefinitionSays) {
    EXPECT_EQ(Quaternion{}.w, 1.0);
    EXPECT_NE(FindMessageDefinition("geometry_msgs/Quaternion")->find("float64 w 1\n"),
              std::string::npos);
}

}  // namespace
}  // namespace dynobs::ros2
