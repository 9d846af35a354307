// The JSON Schemas of foxglove.Grid and foxglove.SceneUpdate (foxglove_json.hpp), built from
// the fields of Foxglove's public message definitions.
#include <string>
#include <utility>
#include <vector>

#include "dynobs_ros2/foxglove_json.hpp"

namespace dynobs::ros2 {
namespace {

using Properties = std::vector<std::pair<std::string, std::string>>;

std::string Quoted(const std::string& s) { return "\"" + s + "\""; }

std::string Object(const std::string& title, const std::string& description,
                   const Properties& properties) {
    std::string text = "{\"title\":" + Quoted(title) + ",\"description\":" + Quoted(description) +
                       ",\"type\":\"object\",\"properties\":{";
    for (size_t i = 0; i < properties.size(); ++i)
        text += (i ? "," : "") + Quoted(properties[i].first) + ":" + properties[i].second;
    return text + "}}";
}
std::string Typed(const std::string& type, const std::string& description,
                  const std::string& extra = "") {
    return "{\"type\":" + Quoted(type) + ",\"description\":" + Quoted(description) + extra + "}";
}
std::string Number(const std::string& d) { return Typed("number", d); }
std::string Count(const std::string& d) { return Typed("integer", d, ",\"minimum\":0"); }
std::string Text(const std::string& d) { return Typed("string", d); }
std::string Flag(const std::string& d) { return Typed("boolean", d); }
std::string Bytes(const std::string& d) {
    return Typed("string", d, ",\"contentEncoding\":\"base64\"");
}
std::string Array(const std::string& d, const std::string& items) {
    return Typed("array", d, ",\"items\":" + items);
}
/// An enum as Foxglove writes it: oneOf its named constants.
std::string Enum(const std::string& title, const std::string& d,
                 const std::vector<std::string>& names) {
    std::string text =
        "{\"title\":" + Quoted(title) + ",\"description\":" + Quoted(d) + ",\"oneOf\":[";
    for (size_t i = 0; i < names.size(); ++i)
        text += (i ? "," : "") + std::string("{\"title\":") + Quoted(names[i]) +
                ",\"const\":" + std::to_string(i) + "}";
    return text + "]}";
}

std::string Time(const std::string& d) {
    return Object("time", d,
                  {{"sec", Count("")},
                   {"nsec", Typed("integer", "", ",\"minimum\":0,\"maximum\":999999999")}});
}
std::string Duration(const std::string& d) {
    return Object("duration", d,
                  {{"sec", Typed("integer", "")},
                   {"nsec", Typed("integer", "", ",\"minimum\":0,\"maximum\":999999999")}});
}
std::string Xyz(const std::string& title, const std::string& d) {
    return Object(title, d,
                  {{"x", Number("x coordinate length")},
                   {"y", Number("y coordinate length")},
                   {"z", Number("z coordinate length")}});
}
std::string Pose(const std::string& d) {
    return Object("foxglove.Pose", d,
                  {{"position", Xyz("foxglove.Vector3", "Point denoting position in 3D space")},
                   {"orientation",
                    Object("foxglove.Quaternion", "Quaternion denoting orientation in 3D space",
                           {{"x", Number("x value")},
                            {"y", Number("y value")},
                            {"z", Number("z value")},
                            {"w", Number("w value")}})}});
}
std::string Colour(const std::string& d) {
    return Object("foxglove.Color", d,
                  {{"r", Number("Red value between 0 and 1")},
                   {"g", Number("Green value between 0 and 1")},
                   {"b", Number("Blue value between 0 and 1")},
                   {"a", Number("Alpha value between 0 and 1")}});
}
std::string Point3(const std::string& d) {
    return Object("foxglove.Point3", d,
                  {{"x", Number("x coordinate position")},
                   {"y", Number("y coordinate position")},
                   {"z", Number("z coordinate position")}});
}
std::string Indices() {
    return Array("Indices into the `points` and `colors` attribute arrays", Count(""));
}

std::string Primitive(const std::string& name, const std::string& d, Properties fields) {
    fields.insert(fields.begin(), {"pose", Pose("Position of the primitive")});
    return Array(d, Object("foxglove." + name, "A primitive representing " + d, fields));
}

std::string SceneEntity() {
    const std::string colour = Colour("Color of the primitive");
    return Object(
        "foxglove.SceneEntity", "A visual element in a 3D scene",
        {{"timestamp", Time("Timestamp of the entity")},
         {"frame_id", Text("Frame of reference")},
         {"id", Text("Identifier for the entity")},
         {"lifetime", Duration("Length of time (relative to `timestamp`) after which the entity is "
                               "removed; zero: forever")},
         {"frame_locked", Flag("Whether the entity moves with its frame of reference")},
         {"metadata", Array("Additional user-provided metadata associated with the entity",
                            Object("foxglove.KeyValuePair", "A key with its associated value",
                                   {{"key", Text("Key")}, {"value", Text("Value")}}))},
         {"arrows", Primitive("ArrowPrimitive", "arrows",
                              {{"shaft_length", Number("Length of the arrow shaft")},
                               {"shaft_diameter", Number("Diameter of the arrow shaft")},
                               {"head_length", Number("Length of the arrow head")},
                               {"head_diameter", Number("Diameter of the arrow head")},
                               {"color", colour}})},
         {"cubes", Primitive("CubePrimitive", "cubes",
                             {{"size", Xyz("foxglove.Vector3", "Size of the cube along each axis")},
                              {"color", colour}})},
         {"spheres", Primitive("SpherePrimitive", "spheres",
                               {{"size", Xyz("foxglove.Vector3",
                                             "Size (diameter) of the sphere along each axis")},
                                {"color", colour}})},
         {"cylinders",
          Primitive(
              "CylinderPrimitive", "cylinders",
              {{"size", Xyz("foxglove.Vector3", "Size of the cylinder's bounding box")},
               {"bottom_scale", Number("0-1, ratio of the diameter of the cylinder's bottom face")},
               {"top_scale", Number("0-1, ratio of the diameter of the cylinder's top face")},
               {"color", colour}})},
         {"lines",
          Primitive("LinePrimitive", "lines",
                    {{"type", Enum("foxglove.LineType", "Drawing primitive to use for lines",
                                   {"LINE_STRIP", "LINE_LOOP", "LINE_LIST"})},
                     {"thickness", Number("Width of the line")},
                     {"scale_invariant", Flag("Whether thickness is in pixels, not meters")},
                     {"points", Array("Points along the line", Point3("A point"))},
                     {"color", colour},
                     {"colors", Array("Per-point colors", Colour("A color"))},
                     {"indices", Indices()}})},
         {"triangles", Primitive("TriangleListPrimitive", "triangles",
                                 {{"points", Array("Vertices of the triangles", Point3("A point"))},
                                  {"color", colour},
                                  {"colors", Array("Per-vertex colors", Colour("A color"))},
                                  {"indices", Indices()}})},
         {"texts",
          Primitive("TextPrimitive", "texts",
                    {{"billboard", Flag("Whether the text always faces the camera")},
                     {"font_size", Number("Font size (height of one line of text)")},
                     {"scale_invariant", Flag("Whether font_size is in pixels, not meters")},
                     {"color", colour},
                     {"text", Text("Text")}})},
         {"models",
          Primitive("ModelPrimitive", "models",
                    {{"scale", Xyz("foxglove.Vector3",
                                   "Scale factor to apply to the model along each axis")},
                     {"color", colour},
                     {"override_color", Flag("Whether to use the color instead of the model's")},
                     {"url", Text("URL pointing to model file")},
                     {"media_type", Text("MIME type of the model data")},
                     {"data", Bytes("Embedded model data")}})}});
}

}  // namespace

const std::string& FoxgloveGridSchema() {
    static const std::string schema = Object(
        "foxglove.Grid", "A 2D grid of data",
        {{"timestamp", Time("Timestamp of grid")},
         {"frame_id", Text("Frame of reference")},
         {"pose", Pose("Origin of grid's corner relative to frame of reference; grid is positioned "
                       "in the x-y plane relative to this origin")},
         {"column_count", Count("Number of grid columns")},
         {"cell_size",
          Object("foxglove.Vector2",
                 "Size of single grid cell along x and y axes, "
                 "relative to `pose`",
                 {{"x", Number("x coordinate length")}, {"y", Number("y coordinate length")}})},
         {"row_stride", Count("Number of bytes between rows in `data`")},
         {"cell_stride", Count("Number of bytes between cells within a row in `data`")},
         {"fields", Array("Fields in `data`",
                          Object("foxglove.PackedElementField",
                                 "A field present within each element in a byte array of packed "
                                 "elements",
                                 {{"name", Text("Name of the field")},
                                  {"offset", Count("Byte offset from start of data buffer")},
                                  {"type", Enum("foxglove.NumericType", "Type of data in the field",
                                                {"UNKNOWN", "UINT8", "INT8", "UINT16", "INT16",
                                                 "UINT32", "INT32", "FLOAT32", "FLOAT64"})}}))},
         {"data",
          Bytes("Grid cell data, interpreted using `fields`, in row-major (y-major) order")}});
    return schema;
}

const std::string& FoxgloveSceneUpdateSchema() {
    static const std::string schema = Object(
        "foxglove.SceneUpdate", "An update to the entities displayed in a 3D scene",
        {{"deletions",
          Array(
              "Scene entities to delete",
              Object(
                  "foxglove.SceneEntityDeletion", "Command to remove previously published entities",
                  {{"timestamp", Time("Timestamp of the deletion. Only matching entities earlier "
                                      "than this timestamp will be deleted.")},
                   {"type", Enum("foxglove.SceneEntityDeletionType",
                                 "Type of deletion action to perform", {"MATCHING_ID", "ALL"})},
                   {"id", Text("Identifier which must match if `type` is `MATCHING_ID`.")}}))},
         {"entities", Array("Scene entities to add or replace", SceneEntity())}});
    return schema;
}

}  // namespace dynobs::ros2
