#include "dynobs_ros2/ros2_schemas.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "dynobs/io/errors.hpp"

namespace dynobs::ros2 {
namespace {

/// Short name -> definition; the field and constant lines of ROS 2 Humble's .msg files.
const std::map<std::string, std::string, std::less<>>& Definitions() {
    static const std::map<std::string, std::string, std::less<>> definitions{
        {"builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"},
        {"builtin_interfaces/Duration", "int32 sec\nuint32 nanosec\n"},
        {"std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"},
        {"std_msgs/ColorRGBA", "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n"},
        {"geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"},
        {"geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"},
        {"geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"},
        {"geometry_msgs/Pose", "Point position\nQuaternion orientation\n"},
        {"geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n"},
        {"geometry_msgs/TransformStamped",
         "std_msgs/Header header\nstring child_frame_id\nTransform transform\n"},
        {"geometry_msgs/PoseWithCovariance", "Pose pose\nfloat64[36] covariance\n"},
        {"geometry_msgs/Twist", "Vector3 linear\nVector3 angular\n"},
        {"geometry_msgs/TwistWithCovariance", "Twist twist\nfloat64[36] covariance\n"},
        {"sensor_msgs/Image",
         "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\n"
         "uint8 is_bigendian\nuint32 step\nuint8[] data\n"},
        {"sensor_msgs/CompressedImage", "std_msgs/Header header\nstring format\nuint8[] data\n"},
        {"sensor_msgs/RegionOfInterest",
         "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n"},
        {"sensor_msgs/CameraInfo",
         "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\n"
         "float64[] d\nfloat64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\n"
         "uint32 binning_y\nRegionOfInterest roi\n"},
        {"sensor_msgs/PointField",
         "uint8 INT8=1\nuint8 UINT8=2\nuint8 INT16=3\nuint8 UINT16=4\nuint8 INT32=5\n"
         "uint8 UINT32=6\nuint8 FLOAT32=7\nuint8 FLOAT64=8\n"
         "string name\nuint32 offset\nuint8 datatype\nuint32 count\n"},
        {"sensor_msgs/PointCloud2",
         "std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\n"
         "bool is_bigendian\nuint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n"},
        {"tf2_msgs/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"},
        {"nav_msgs/Odometry",
         "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
         "geometry_msgs/TwistWithCovariance twist\n"},
        {"nav_msgs/MapMetaData",
         "builtin_interfaces/Time map_load_time\nfloat32 resolution\nuint32 width\n"
         "uint32 height\ngeometry_msgs/Pose origin\n"},
        {"nav_msgs/OccupancyGrid", "std_msgs/Header header\nMapMetaData info\nint8[] data\n"},
        {"visualization_msgs/UVCoordinate", "float32 u\nfloat32 v\n"},
        {"visualization_msgs/MeshFile", "string filename\nuint8[] data\n"},
        {"visualization_msgs/Marker",
         "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\n"
         "int32 LINE_LIST=5\nint32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\n"
         "int32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\n"
         "int32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n"
         "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\n"
         "geometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\n"
         "builtin_interfaces/Duration lifetime\nbool frame_locked\n"
         "geometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\n"
         "string texture_resource\nsensor_msgs/CompressedImage texture\n"
         "UVCoordinate[] uv_coordinates\nstring text\nstring mesh_resource\n"
         "MeshFile mesh_file\nbool mesh_use_embedded_materials\n"},
        {"visualization_msgs/MarkerArray", "Marker[] markers\n"},
        {"dynobs_msgs/TrackedObject",
         "uint8 STATIC=0\nuint8 DYNAMIC=1\nuint8 UNCERTAIN=2\nuint8 PERSON=3\n"
         "int32 id\nuint8 object_class\ngeometry_msgs/Point position\n"
         "geometry_msgs/Vector3 velocity\nfloat64[16] covariance\ngeometry_msgs/Point box_min\n"
         "geometry_msgs/Point box_max\nuint32 point_count\nbool lost\n"},
        {"dynobs_msgs/TrackedObjectArray", "std_msgs/Header header\nTrackedObject[] objects\n"},
        {"dynobs_msgs/ImageBox",
         "float32 x\nfloat32 y\nfloat32 width\nfloat32 height\nfloat32 score\n"},
        {"dynobs_msgs/ImageBoxArray", "std_msgs/Header header\nImageBox[] boxes\n"},
    };
    return definitions;
}

const std::set<std::string, std::less<>> kPrimitives{
    "bool",  "byte",   "char",  "float32", "float64", "int8",   "uint8",
    "int16", "uint16", "int32", "uint32",  "int64",   "uint64", "string"};

}  // namespace

std::string ShortTypeName(std::string_view type_name) {
    const std::size_t first = type_name.find('/');
    const std::size_t last = type_name.rfind('/');
    if (first == std::string_view::npos || first == last) return std::string(type_name);
    return std::string(type_name.substr(0, first)) + std::string(type_name.substr(last));
}

std::vector<std::string> KnownMessageTypes() {
    std::vector<std::string> names;
    for (const auto& entry : Definitions()) {
        const std::size_t slash = entry.first.find('/');
        names.push_back(entry.first.substr(0, slash) + "/msg" + entry.first.substr(slash));
    }
    std::sort(names.begin(), names.end());
    return names;
}

const std::string* FindMessageDefinition(std::string_view type_name) {
    const auto found = Definitions().find(ShortTypeName(type_name));
    return found == Definitions().end() ? nullptr : &found->second;
}

std::vector<std::string> DefinitionDependencies(const std::string& definition,
                                                const std::string& package) {
    std::set<std::string> dependencies;
    std::istringstream lines(definition);
    for (std::string line; std::getline(lines, line);) {
        std::istringstream tokens(line.substr(0, line.find('#')));
        std::string type, name;
        if (!(tokens >> type >> name)) continue;
        type = type.substr(0, type.find('['));
        if (kPrimitives.count(type) != 0 || type.rfind("string<=", 0) == 0) continue;
        dependencies.insert(type.find('/') == std::string::npos ? package + "/" + type : type);
    }
    return {dependencies.begin(), dependencies.end()};
}

std::string Ros2MsgSchema(std::string_view type_name) {
    std::set<std::string> written;
    std::function<std::string(const std::string&)> append = [&](const std::string& name) {
        const std::string* definition = FindMessageDefinition(name);
        if (definition == nullptr) {
            throw InputError("ROS 2 message type '" + name + "' is not one dynobs knows");
        }
        std::string text = *definition;
        const std::string package = name.substr(0, name.find('/'));
        for (const std::string& dependency : DefinitionDependencies(*definition, package)) {
            if (!written.insert(dependency).second) continue;
            text += "\n" + std::string(80, '=') + "\nMSG: " + dependency + "\n";
            text += append(dependency);
        }
        return text;
    };
    return append(ShortTypeName(type_name));
}

}  // namespace dynobs::ros2
