#include "dynobs_ros2/ros2_messages_nav.hpp"

namespace dynobs::ros2 {

void Write(CdrWriter& writer, const TFMessage& msg) { WriteSequence(writer, msg.transforms); }
void Read(CdrReader& reader, TFMessage& msg) { ReadSequence(reader, "transforms", msg.transforms); }

void Write(CdrWriter& writer, const Odometry& msg) {
    Write(writer, msg.header);
    writer.Put(msg.child_frame_id);
    Write(writer, msg.pose);
    Write(writer, msg.twist);
}
void Read(CdrReader& reader, Odometry& msg) {
    ReadField(reader, "header", msg.header);
    reader.Get("child_frame_id", msg.child_frame_id);
    ReadField(reader, "pose", msg.pose);
    ReadField(reader, "twist", msg.twist);
}

void Write(CdrWriter& writer, const MapMetaData& msg) {
    Write(writer, msg.map_load_time);
    writer.Put(msg.resolution);
    writer.Put(msg.width);
    writer.Put(msg.height);
    Write(writer, msg.origin);
}
void Read(CdrReader& reader, MapMetaData& msg) {
    ReadField(reader, "map_load_time", msg.map_load_time);
    reader.Get("resolution", msg.resolution);
    reader.Get("width", msg.width);
    reader.Get("height", msg.height);
    ReadField(reader, "origin", msg.origin);
}

void Write(CdrWriter& writer, const OccupancyGrid& msg) {
    Write(writer, msg.header);
    Write(writer, msg.info);
    writer.PutSequence(msg.data);
}
void Read(CdrReader& reader, OccupancyGrid& msg) {
    ReadField(reader, "header", msg.header);
    ReadField(reader, "info", msg.info);
    reader.GetSequence("data", msg.data);
}

}  // namespace dynobs::ros2
