#include "dynobs_ros2/ros2_messages_sensor.hpp"

namespace dynobs::ros2 {

void Write(CdrWriter& writer, const Image& msg) {
    Write(writer, msg.header);
    writer.Put(msg.height);
    writer.Put(msg.width);
    writer.Put(msg.encoding);
    writer.Put(msg.is_bigendian);
    writer.Put(msg.step);
    writer.PutSequence(msg.data);
}
void Read(CdrReader& reader, Image& msg) {
    ReadField(reader, "header", msg.header);
    reader.Get("height", msg.height);
    reader.Get("width", msg.width);
    reader.Get("encoding", msg.encoding);
    reader.Get("is_bigendian", msg.is_bigendian);
    reader.Get("step", msg.step);
    reader.GetSequence("data", msg.data);
}

void Write(CdrWriter& writer, const CompressedImage& msg) {
    Write(writer, msg.header);
    writer.Put(msg.format);
    writer.PutSequence(msg.data);
}
void Read(CdrReader& reader, CompressedImage& msg) {
    ReadField(reader, "header", msg.header);
    reader.Get("format", msg.format);
    reader.GetSequence("data", msg.data);
}

void Write(CdrWriter& writer, const RegionOfInterest& msg) {
    for (std::uint32_t value : {msg.x_offset, msg.y_offset, msg.height, msg.width}) {
        writer.Put(value);
    }
    writer.Put(msg.do_rectify);
}
void Read(CdrReader& reader, RegionOfInterest& msg) {
    reader.Get("x_offset", msg.x_offset);
    reader.Get("y_offset", msg.y_offset);
    reader.Get("height", msg.height);
    reader.Get("width", msg.width);
    reader.Get("do_rectify", msg.do_rectify);
}

void Write(CdrWriter& writer, const CameraInfo& msg) {
    Write(writer, msg.header);
    writer.Put(msg.height);
    writer.Put(msg.width);
    writer.Put(msg.distortion_model);
    writer.PutSequence(msg.d);
    writer.PutArray(msg.k);
    writer.PutArray(msg.r);
    writer.PutArray(msg.p);
    writer.Put(msg.binning_x);
    writer.Put(msg.binning_y);
    Write(writer, msg.roi);
}
void Read(CdrReader& reader, CameraInfo& msg) {
    ReadField(reader, "header", msg.header);
    reader.Get("height", msg.height);
    reader.Get("width", msg.width);
    reader.Get("distortion_model", msg.distortion_model);
    reader.GetSequence("d", msg.d);
    reader.GetArray("k", msg.k);
    reader.GetArray("r", msg.r);
    reader.GetArray("p", msg.p);
    reader.Get("binning_x", msg.binning_x);
    reader.Get("binning_y", msg.binning_y);
    ReadField(reader, "roi", msg.roi);
}

void Write(CdrWriter& writer, const PointField& msg) {
    writer.Put(msg.name);
    writer.Put(msg.offset);
    writer.Put(msg.datatype);
    writer.Put(msg.count);
}
void Read(CdrReader& reader, PointField& msg) {
    reader.Get("name", msg.name);
    reader.Get("offset", msg.offset);
    reader.Get("datatype", msg.datatype);
    reader.Get("count", msg.count);
}

void Write(CdrWriter& writer, const PointCloud2& msg) {
    Write(writer, msg.header);
    writer.Put(msg.height);
    writer.Put(msg.width);
    WriteSequence(writer, msg.fields);
    writer.Put(msg.is_bigendian);
    writer.Put(msg.point_step);
    writer.Put(msg.row_step);
    writer.PutSequence(msg.data);
    writer.Put(msg.is_dense);
}
void Read(CdrReader& reader, PointCloud2& msg) {
    ReadField(reader, "header", msg.header);
    reader.Get("height", msg.height);
    reader.Get("width", msg.width);
    ReadSequence(reader, "fields", msg.fields);
    reader.Get("is_bigendian", msg.is_bigendian);
    reader.Get("point_step", msg.point_step);
    reader.Get("row_step", msg.row_step);
    reader.GetSequence("data", msg.data);
    reader.Get("is_dense", msg.is_dense);
}

}  // namespace dynobs::ros2
