#include "dynobs_ros2/mcap_contents.hpp"

#include <set>
#include <vector>

#include "dynobs/io/image_decode.hpp"

namespace dynobs::ros2 {
namespace {

constexpr std::int64_t kNsPerS = 1000000000;

std::int64_t AnyStampNs(const Time& t) { return std::int64_t{t.sec} * kNsPerS + t.nanosec; }

StampedTransform ToStamped(const TransformStamped& t) {
    const Vector3& p = t.transform.translation;
    const Quaternion& q = t.transform.rotation;
    return {t.header.frame_id, t.child_frame_id, AnyStampNs(t.header.stamp), {p.x, p.y, p.z},
            Eigen::Quaterniond(q.w, q.x, q.y, q.z)};
}

void AddOdometry(McapContents& c, const Odometry& odom) {
    const Point& p = odom.pose.pose.position;
    const Quaternion& q = odom.pose.pose.orientation;
    if (c.odometry_messages++ == 0) {
        c.odom_frame = odom.header.frame_id;
        c.odom_child = odom.child_frame_id;
    }
    const StampedTransform t{odom.header.frame_id, odom.child_frame_id,
                             AnyStampNs(odom.header.stamp), {p.x, p.y, p.z},
                             Eigen::Quaterniond(q.w, q.x, q.y, q.z)};
    if (!c.odometry.Add(t, false)) ++c.odometry_refused;
}

CameraInfoArrays ArraysOf(const CameraInfo& info) {
    return {info.width, info.height, info.distortion_model, info.d, info.k, info.r, info.p};
}

[[noreturn]] void NoMessages(const std::string& path, const std::string& topic,
                             const std::string& role) {
    throw InputError(path + ": topic '" + topic + "' (" + role + ") has no messages");
}

}  // namespace

cv::Mat Ros2Image::Decode(const std::string& topic) const {
    if (raw)
        return DecodeRawImage({raw->encoding, raw->width, raw->height, raw->step,
                               raw->is_bigendian != 0, raw->data.data(), raw->data.size()},
                              topic);
    return DecodeCompressedImage(compressed->data.data(), compressed->data.size(),
                                 compressed->format, topic);
}

std::int64_t StampNs(const Time& stamp, const std::string& where) {
    if (stamp.sec < 0 || stamp.nanosec >= kNsPerS)
        throw InputError(where + ": header.stamp (sec " + std::to_string(stamp.sec) +
                         ", nanosec " + std::to_string(stamp.nanosec) + ") is not a time");
    return AnyStampNs(stamp);
}

Ros2Image ReadImage(const McapRecording& recording, const RecordedMessage& m,
                    const std::string& type) {
    Ros2Image image;
    if (type == Image::kTypeName) {
        image.raw = recording.Decode<Image>(m);
        image.header = image.raw->header;
    } else {
        image.compressed = recording.Decode<CompressedImage>(m);
        image.header = image.compressed->header;
    }
    StampNs(image.header.stamp, McapRecording::Where(m));
    return image;
}

McapContents ReadContents(McapRecording& rec, const McapOptions& o) {
    McapContents c;
    const std::vector<std::string> images{Image::kTypeName, CompressedImage::kTypeName};
    const std::string left_role = "the camera_info of " + o.left_topic +
                                  "; --left-info-topic names another",
                      right_role = "the camera_info of " + o.right_topic +
                                   "; --right-info-topic names another";
    c.left_type = rec.Require(o.left_topic, images, "--left-topic");
    c.right_type = rec.Require(o.right_topic, images, "--right-topic");
    rec.Require(o.left_info(), {CameraInfo::kTypeName}, left_role);
    rec.Require(o.right_info(), {CameraInfo::kTypeName}, right_role);
    std::set<std::string> topics{o.left_topic, o.left_info(), o.right_info()};
    if (!o.odom_topic.empty()) {
        rec.Require(o.odom_topic, {Odometry::kTypeName}, "--odom-topic");
        topics.insert(o.odom_topic);
    }
    if (!o.people_topic.empty()) {
        rec.Require(o.people_topic, {ImageBoxArray::kTypeName}, "--people-topic");
        topics.insert(o.people_topic);
    }
    for (const char* tf : {"/tf", "/tf_static"})
        if (rec.topics().count(tf)) {
            rec.Require(tf, {TFMessage::kTypeName}, "transforms");
            topics.insert(tf);
        }
    std::optional<CameraInfo> left_info, right_info;
    rec.Select(topics);
    while (const std::optional<RecordedMessage> m = rec.Next()) {
        const std::string& topic = m->topic();
        if (topic == o.left_topic && c.left_images++ == 0)
            c.left_frame = ReadImage(rec, *m, c.left_type).header.frame_id;
        if (topic == o.left_info() && !left_info) left_info = rec.Decode<CameraInfo>(*m);
        if (topic == o.right_info() && !right_info) right_info = rec.Decode<CameraInfo>(*m);
        if (topic == o.odom_topic) AddOdometry(c, rec.Decode<Odometry>(*m));
        if (topic == o.people_topic) {
            const std::string where = McapRecording::Where(*m);
            const ImageBoxArray boxes = rec.Decode<ImageBoxArray>(*m);
            c.people[StampNs(boxes.header.stamp, where)] = ReadPeopleBoxes(boxes, where);
        }
        if (topic != "/tf" && topic != "/tf_static") continue;
        const bool is_static = topic == "/tf_static";
        for (const TransformStamped& t : rec.Decode<TFMessage>(*m).transforms) {
            c.tf.Add(ToStamped(t), is_static);
            if (is_static) c.odometry.Add(ToStamped(t), true);
        }
    }
    if (c.left_images == 0) NoMessages(rec.path(), o.left_topic, "--left-topic");
    if (!left_info) NoMessages(rec.path(), o.left_info(), left_role);
    if (!right_info) NoMessages(rec.path(), o.right_info(), right_role);
    if (!o.odom_topic.empty() && c.odometry_messages == 0)
        NoMessages(rec.path(), o.odom_topic, "--odom-topic");
    c.left_info = *left_info;
    c.right_info = *right_info;
    return c;
}

StereoCameraModel CameraOf(const McapContents& c, const McapOptions& o, const std::string& path) {
    return CameraFromArrays(ArraysOf(c.left_info), ArraysOf(c.right_info), o.rectify,
                            path + ": " + o.left_info() + " and " + o.right_info());
}

}  // namespace dynobs::ros2
