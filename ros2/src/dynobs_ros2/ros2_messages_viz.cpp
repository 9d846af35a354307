#include "dynobs_ros2/ros2_messages_viz.hpp"

namespace dynobs::ros2 {

void Write(CdrWriter& writer, const UVCoordinate& msg) {
    writer.Put(msg.u);
    writer.Put(msg.v);
}
void Read(CdrReader& reader, UVCoordinate& msg) {
    reader.Get("u", msg.u);
    reader.Get("v", msg.v);
}

void Write(CdrWriter& writer, const MeshFile& msg) {
    writer.Put(msg.filename);
    writer.PutSequence(msg.data);
}
void Read(CdrReader& reader, MeshFile& msg) {
    reader.Get("filename", msg.filename);
    reader.GetSequence("data", msg.data);
}

void Write(CdrWriter& writer, const Marker& msg) {
    Write(writer, msg.header);
    writer.Put(msg.ns);
    writer.Put(msg.id);
    writer.Put(msg.type);
    writer.Put(msg.action);
    Write(writer, msg.pose);
    Write(writer, msg.scale);
    Write(writer, msg.color);
    Write(writer, msg.lifetime);
    writer.Put(msg.frame_locked);
    WriteSequence(writer, msg.points);
    WriteSequence(writer, msg.colors);
    writer.Put(msg.texture_resource);
    Write(writer, msg.texture);
    WriteSequence(writer, msg.uv_coordinates);
    writer.Put(msg.text);
    writer.Put(msg.mesh_resource);
    Write(writer, msg.mesh_file);
    writer.Put(msg.mesh_use_embedded_materials);
}
void Read(CdrReader& reader, Marker& msg) {
    ReadField(reader, "header", msg.header);
    reader.Get("ns", msg.ns);
    reader.Get("id", msg.id);
    reader.Get("type", msg.type);
    reader.Get("action", msg.action);
    ReadField(reader, "pose", msg.pose);
    ReadField(reader, "scale", msg.scale);
    ReadField(reader, "color", msg.color);
    ReadField(reader, "lifetime", msg.lifetime);
    reader.Get("frame_locked", msg.frame_locked);
    ReadSequence(reader, "points", msg.points);
    ReadSequence(reader, "colors", msg.colors);
    reader.Get("texture_resource", msg.texture_resource);
    ReadField(reader, "texture", msg.texture);
    ReadSequence(reader, "uv_coordinates", msg.uv_coordinates);
    reader.Get("text", msg.text);
    reader.Get("mesh_resource", msg.mesh_resource);
    ReadField(reader, "mesh_file", msg.mesh_file);
    reader.Get("mesh_use_embedded_materials", msg.mesh_use_embedded_materials);
}

void Write(CdrWriter& writer, const MarkerArray& msg) { WriteSequence(writer, msg.markers); }
void Read(CdrReader& reader, MarkerArray& msg) { ReadSequence(reader, "markers", msg.markers); }

}  // namespace dynobs::ros2
