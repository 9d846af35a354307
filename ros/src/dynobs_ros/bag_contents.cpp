#include "dynobs_ros/bag_contents.hpp"

#include <dynobs_msgs/ImageBoxArray.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>

#include <filesystem>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/file_magic.hpp"
#include "dynobs_ros/bag_check.hpp"
#include "dynobs_ros/bag_errors.hpp"

namespace dynobs::ros1 {
namespace {

namespace fs = std::filesystem;

constexpr const char* kImage = "sensor_msgs/Image";
constexpr const char* kCompressed = "sensor_msgs/CompressedImage";
constexpr const char* kCameraInfo = "sensor_msgs/CameraInfo";
constexpr const char* kBoxes = "dynobs_msgs/ImageBoxArray";
constexpr char kMagic[] = "#ROSBAG V2.0";

using Topics = TopicTypes;

Topics ReadTopicTypes(rosbag::Bag& bag, const std::string& path) {
    return ReadingBag(path, [&] {
        Topics topics;
        rosbag::View view(bag);
        for (const rosbag::ConnectionInfo* c : view.getConnections())
            topics[c->topic].insert(c->datatype);
        return topics;
    });
}

/// dynobs::RequireTopic of the bag.
std::string RequireTopic(const Topics& topics, const std::string& path, const std::string& topic,
                         const std::vector<std::string>& allowed, const std::string& role) {
    return dynobs::RequireTopic(topics, path, topic, allowed, role, "bag");
}

/// The first message of `topic`, or InputError when it cannot be read as M.
template <class M>
boost::shared_ptr<M> FirstMessage(rosbag::Bag& bag, const std::string& path,
                                  const std::string& topic) {
    return ReadingBag(path, [&] {
        rosbag::View view(bag, rosbag::TopicQuery(topic));
        for (const rosbag::MessageInstance& m : view) {
            boost::shared_ptr<M> msg = m.instantiate<M>();
            if (msg) return msg;
            break;
        }
        throw InputError(path + ": topic '" + topic + "': its first message cannot be read as " +
                         ros::message_traits::DataType<M>::value());
    });
}

}  // namespace

void OpenBag(rosbag::Bag& bag, const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": file not found");
    if (!fs::is_regular_file(path, ec)) throw InputError(path + ": not a file");
    if (!StartsWithMagic(path, kMagic))
        throw InputError(path + ": not a ROS 1 bag (it does not start with '" + kMagic +
                         "'; a ROS 2 bag, a folder of .db3 or .mcap files, is not read)");
    CheckBagStructure(path);  // librosbag trusts every length and offset in the file
    ReadingBag(path, [&] { bag.open(path, rosbag::bagmode::Read); });
}

BagTopics ReadTopics(rosbag::Bag& bag, const std::string& path, const BagOptions& o) {
    const Topics topics = ReadTopicTypes(bag, path);
    BagTopics out;
    out.left_type = RequireTopic(topics, path, o.left_topic, {kImage, kCompressed}, "--left-topic");
    out.right_type =
        RequireTopic(topics, path, o.right_topic, {kImage, kCompressed}, "--right-topic");
    RequireTopic(topics, path, o.left_info(), {kCameraInfo},
                 "the camera_info of " + o.left_topic + "; --left-info-topic names another");
    RequireTopic(topics, path, o.right_info(), {kCameraInfo},
                 "the camera_info of " + o.right_topic + "; --right-info-topic names another");
    if (!o.people_topic.empty())
        RequireTopic(topics, path, o.people_topic, {kBoxes}, "--people-topic");
    out.left_frame =
        out.left_type == kImage
            ? FirstMessage<sensor_msgs::Image>(bag, path, o.left_topic)->header.frame_id
            : FirstMessage<sensor_msgs::CompressedImage>(bag, path, o.left_topic)->header.frame_id;
    return out;
}

StereoCameraModel ReadCamera(rosbag::Bag& bag, const std::string& path, const BagOptions& o,
                             BagTopics& topics) {
    const auto left = FirstMessage<sensor_msgs::CameraInfo>(bag, path, o.left_info());
    const auto right = FirstMessage<sensor_msgs::CameraInfo>(bag, path, o.right_info());
    topics.left_size = {static_cast<int>(left->width), static_cast<int>(left->height),
                        o.left_info()};
    topics.right_size = {static_cast<int>(right->width), static_cast<int>(right->height),
                         o.right_info()};
    return CameraFromInfo(*left, *right, o.rectify,
                          path + ": " + o.left_info() + " and " + o.right_info());
}

std::map<std::int64_t, std::vector<Box2D>> ReadPeople(rosbag::Bag& bag, const std::string& path,
                                                      const std::string& topic) {
    std::map<std::int64_t, std::vector<Box2D>> people;
    ReadingBag(path, [&] {
        rosbag::View view(bag, rosbag::TopicQuery(topic));
        for (const rosbag::MessageInstance& m : view) {
            const auto msg = m.instantiate<dynobs_msgs::ImageBoxArray>();
            if (!msg)
                throw InputError(path + ": topic '" + topic + "': a message cannot be read as " +
                                 kBoxes);
            people[static_cast<std::int64_t>(msg->header.stamp.toNSec())] =
                ToBoxes(*msg, path + ": " + topic);
        }
    });
    return people;
}

ImageMessage ReadImage(const rosbag::MessageInstance& m, const std::string& path,
                       const std::string& type) {
    ImageMessage image;
    if (type == kImage)
        image.raw = m.instantiate<sensor_msgs::Image>();
    else
        image.compressed = m.instantiate<sensor_msgs::CompressedImage>();
    if (!image.raw && !image.compressed)
        throw InputError(path + ": topic '" + m.getTopic() + "': a message cannot be read as " +
                         type);
    return image;
}

}  // namespace dynobs::ros1
