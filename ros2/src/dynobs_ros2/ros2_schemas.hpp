#pragma once
/// The .msg definitions of the ROS 2 types dynobs reads and writes (ROS 2 Humble; Jazzy's are
/// the same fields), and the `ros2msg` schema text an MCAP channel of such a type carries.
///
/// The definitions hold the field and constant lines of the ROS 2 .msg files, with default
/// values (Quaternion's w 1), without their comments: decoders (Foxglove, rosbags, mcap-ros2)
/// read fields, not comments, and `ros2 bag play` uses the installed type support, not the text.
#include <string>
#include <string_view>
#include <vector>

namespace dynobs::ros2 {

/// Every type known, as "pkg/msg/Name", sorted.
std::vector<std::string> KnownMessageTypes();

/// The definition of one type, "pkg/msg/Name" or "pkg/Name"; nullptr if not known.
const std::string* FindMessageDefinition(std::string_view type_name);

/// The complete `ros2msg` definition, as rosbag2 writes it (rosbag2_cpp
/// LocalMessageDefinitionSource): the type's definition, then for each dependency not yet
/// written, depth first and in sorted order of the names as the fields spell them,
/// "\n" + 80 '=' + "\nMSG: pkg/Name\n" + its definition. InputError if a type is not known.
std::string Ros2MsgSchema(std::string_view type_name);

/// "pkg/msg/Name" or "pkg/Name" -> "pkg/Name"; unchanged otherwise.
std::string ShortTypeName(std::string_view type_name);

/// The dependencies of a definition: the field types that are messages, as "pkg/Name", with the
/// package of `package` for a type without one ("Point" in geometry_msgs), sorted.
std::vector<std::string> DefinitionDependencies(const std::string& definition,
                                                const std::string& package);

}  // namespace dynobs::ros2
