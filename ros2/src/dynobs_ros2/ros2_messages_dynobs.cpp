#include "dynobs_ros2/ros2_messages_dynobs.hpp"

namespace dynobs::ros2 {

void Write(CdrWriter& writer, const TrackedObject& msg) {
    writer.Put(msg.id);
    writer.Put(msg.object_class);
    Write(writer, msg.position);
    Write(writer, msg.velocity);
    writer.PutArray(msg.covariance);
    Write(writer, msg.box_min);
    Write(writer, msg.box_max);
    writer.Put(msg.point_count);
    writer.Put(msg.lost);
}
void Read(CdrReader& reader, TrackedObject& msg) {
    reader.Get("id", msg.id);
    reader.Get("object_class", msg.object_class);
    ReadField(reader, "position", msg.position);
    ReadField(reader, "velocity", msg.velocity);
    reader.GetArray("covariance", msg.covariance);
    ReadField(reader, "box_min", msg.box_min);
    ReadField(reader, "box_max", msg.box_max);
    reader.Get("point_count", msg.point_count);
    reader.Get("lost", msg.lost);
}

void Write(CdrWriter& writer, const TrackedObjectArray& msg) {
    Write(writer, msg.header);
    WriteSequence(writer, msg.objects);
}
void Read(CdrReader& reader, TrackedObjectArray& msg) {
    ReadField(reader, "header", msg.header);
    ReadSequence(reader, "objects", msg.objects);
}

void Write(CdrWriter& writer, const ImageBox& msg) {
    for (float value : {msg.x, msg.y, msg.width, msg.height, msg.score}) writer.Put(value);
}
void Read(CdrReader& reader, ImageBox& msg) {
    reader.Get("x", msg.x);
    reader.Get("y", msg.y);
    reader.Get("width", msg.width);
    reader.Get("height", msg.height);
    reader.Get("score", msg.score);
}

void Write(CdrWriter& writer, const ImageBoxArray& msg) {
    Write(writer, msg.header);
    WriteSequence(writer, msg.boxes);
}
void Read(CdrReader& reader, ImageBoxArray& msg) {
    ReadField(reader, "header", msg.header);
    ReadSequence(reader, "boxes", msg.boxes);
}

}  // namespace dynobs::ros2
