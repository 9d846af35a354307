#pragma once
/// What BagStream reads from a bag before it plays it: the topics and their types, the camera of
/// the two camera_info topics, the people boxes; and one image message. Every problem is an
/// InputError "BAG: ..." naming the topic (bag_errors.hpp for what librosbag throws).
#include <rosbag/bag.h>
#include <rosbag/message_instance.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dynobs_ros/bag_stream.hpp"
#include "dynobs_ros/conversions.hpp"

namespace dynobs::ros1 {

/// Opens `path` for reading: InputError for a missing file, one that is not a ROS 1 bag (the
/// first bytes are not "#ROSBAG V2.0") and one that librosbag cannot open (truncated, no index).
void OpenBag(rosbag::Bag& bag, const std::string& path);

/// An image size and the camera_info topic it comes from.
struct ImageSize {
    int width{0}, height{0};
    std::string info_topic;
};

struct BagTopics {
    std::string left_type, right_type;  ///< sensor_msgs/Image or sensor_msgs/CompressedImage
    ImageSize left_size, right_size;    ///< the camera_info sizes (ReadCamera)
    std::string left_frame;             ///< header.frame_id of the first left image
};

/// Checks that every topic of `options` is in the bag with its type (the message lists the
/// bag's topics of that kind) and reads the first left image's frame id.
BagTopics ReadTopics(rosbag::Bag& bag, const std::string& path, const BagOptions& options);

/// The camera of the first message of each camera_info topic (CameraFromInfo); sets the sizes
/// of `topics`.
StereoCameraModel ReadCamera(rosbag::Bag& bag, const std::string& path, const BagOptions& options,
                             BagTopics& topics);

/// Every message of the people topic, by stamp [ns] (ToBoxes checks each box).
std::map<std::int64_t, std::vector<Box2D>> ReadPeople(rosbag::Bag& bag, const std::string& path,
                                                      const std::string& topic);

/// A left or right image as it came, raw or compressed.
struct ImageMessage {
    sensor_msgs::Image::ConstPtr raw;
    sensor_msgs::CompressedImage::ConstPtr compressed;
    const std_msgs::Header& header() const { return raw ? raw->header : compressed->header; }
    /// ImageToMat of the one that is set.
    cv::Mat Decode(const std::string& topic) const {
        return raw ? ImageToMat(*raw, topic) : ImageToMat(*compressed, topic);
    }
};
/// The message `m` of a topic of type `type` (ReadTopics'); InputError when it cannot be read
/// as that type.
ImageMessage ReadImage(const rosbag::MessageInstance& m, const std::string& path,
                       const std::string& type);

}  // namespace dynobs::ros1
