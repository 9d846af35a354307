#include "dynobs_ros2/ros2_messages_common.hpp"

namespace dynobs::ros2 {

void Write(CdrWriter& writer, const Time& msg) {
    writer.Put(msg.sec);
    writer.Put(msg.nanosec);
}
void Read(CdrReader& reader, Time& msg) {
    reader.Get("sec", msg.sec);
    reader.Get("nanosec", msg.nanosec);
}

void Write(CdrWriter& writer, const Duration& msg) {
    writer.Put(msg.sec);
    writer.Put(msg.nanosec);
}
void Read(CdrReader& reader, Duration& msg) {
    reader.Get("sec", msg.sec);
    reader.Get("nanosec", msg.nanosec);
}

void Write(CdrWriter& writer, const Header& msg) {
    Write(writer, msg.stamp);
    writer.Put(msg.frame_id);
}
void Read(CdrReader& reader, Header& msg) {
    ReadField(reader, "stamp", msg.stamp);
    reader.Get("frame_id", msg.frame_id);
}

void Write(CdrWriter& writer, const ColorRGBA& msg) {
    for (float value : {msg.r, msg.g, msg.b, msg.a}) writer.Put(value);
}
void Read(CdrReader& reader, ColorRGBA& msg) {
    reader.Get("r", msg.r);
    reader.Get("g", msg.g);
    reader.Get("b", msg.b);
    reader.Get("a", msg.a);
}

void Write(CdrWriter& writer, const Point& msg) {
    for (double value : {msg.x, msg.y, msg.z}) writer.Put(value);
}
void Read(CdrReader& reader, Point& msg) {
    reader.Get("x", msg.x);
    reader.Get("y", msg.y);
    reader.Get("z", msg.z);
}

void Write(CdrWriter& writer, const Vector3& msg) {
    for (double value : {msg.x, msg.y, msg.z}) writer.Put(value);
}
void Read(CdrReader& reader, Vector3& msg) {
    reader.Get("x", msg.x);
    reader.Get("y", msg.y);
    reader.Get("z", msg.z);
}

void Write(CdrWriter& writer, const Quaternion& msg) {
    for (double value : {msg.x, msg.y, msg.z, msg.w}) writer.Put(value);
}
void Read(CdrReader& reader, Quaternion& msg) {
    reader.Get("x", msg.x);
    reader.Get("y", msg.y);
    reader.Get("z", msg.z);
    reader.Get("w", msg.w);
}

void Write(CdrWriter& writer, const Pose& msg) {
    Write(writer, msg.position);
    Write(writer, msg.orientation);
}
void Read(CdrReader& reader, Pose& msg) {
    ReadField(reader, "position", msg.position);
    ReadField(reader, "orientation", msg.orientation);
}

void Write(CdrWriter& writer, const Transform& msg) {
    Write(writer, msg.translation);
    Write(writer, msg.rotation);
}
void Read(CdrReader& reader, Transform& msg) {
    ReadField(reader, "translation", msg.translation);
    ReadField(reader, "rotation", msg.rotation);
}

void Write(CdrWriter& writer, const TransformStamped& msg) {
    Write(writer, msg.header);
    writer.Put(msg.child_frame_id);
    Write(writer, msg.transform);
}
void Read(CdrReader& reader, TransformStamped& msg) {
    ReadField(reader, "header", msg.header);
    reader.Get("child_frame_id", msg.child_frame_id);
    ReadField(reader, "transform", msg.transform);
}

void Write(CdrWriter& writer, const PoseWithCovariance& msg) {
    Write(writer, msg.pose);
    writer.PutArray(msg.covariance);
}
void Read(CdrReader& reader, PoseWithCovariance& msg) {
    ReadField(reader, "pose", msg.pose);
    reader.GetArray("covariance", msg.covariance);
}

void Write(CdrWriter& writer, const Twist& msg) {
    Write(writer, msg.linear);
    Write(writer, msg.angular);
}
void Read(CdrReader& reader, Twist& msg) {
    ReadField(reader, "linear", msg.linear);
    ReadField(reader, "angular", msg.angular);
}

void Write(CdrWriter& writer, const TwistWithCovariance& msg) {
    Write(writer, msg.twist);
    writer.PutArray(msg.covariance);
}
void Read(CdrReader& reader, TwistWithCovariance& msg) {
    ReadField(reader, "twist", msg.twist);
    reader.GetArray("covariance", msg.covariance);
}

}  // namespace dynobs::ros2
