#pragma once
/// What McapStream reads from a ROS 2 recording before it plays it: the topics and their types,
/// the first camera_info of each camera, /tf and /tf_static, the odometry topic, the people
/// boxes; and one image message. Every problem is an InputError naming the file and topic.
#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/io/stereo_camera_model.hpp"
#include "dynobs/io/tf_buffer.hpp"
#include "dynobs_ros2/mcap_recording.hpp"
#include "dynobs_ros2/mcap_stream.hpp"

namespace dynobs::ros2 {

/// A left or right image as it came, raw or compressed.
struct Ros2Image {
    Header header;
    std::optional<Image> raw;
    std::optional<CompressedImage> compressed;
    /// DecodeRawImage or DecodeCompressedImage (io/image_decode.hpp) of the one that is set.
    cv::Mat Decode(const std::string& topic) const;
};

/// The image `m` of a topic of type `type` (Image or CompressedImage); InputError for bad bytes
/// or a header stamp that is not a time (StampNs).
Ros2Image ReadImage(const McapRecording& recording, const RecordedMessage& m,
                    const std::string& type);
/// The stamp [ns]; InputError "where: ..." for a negative one or nanosec >= 1e9.
std::int64_t StampNs(const Time& stamp, const std::string& where);

struct McapContents {
    std::string left_type, right_type;  ///< sensor_msgs/msg/Image or .../CompressedImage
    CameraInfo left_info, right_info;   ///< the first message of each camera_info topic
    std::string left_frame;             ///< header.frame_id of the first left image
    size_t left_images{0};
    TfBuffer tf;        ///< /tf and /tf_static
    TfBuffer odometry;  ///< the odometry topic's poses and /tf_static
    std::string odom_frame, odom_child;  ///< of the first odometry message
    size_t odometry_messages{0}, odometry_refused{0};
    /// The people topic's boxes by header stamp [ns] (ReadPeopleBoxes checks each box).
    std::map<std::int64_t, std::vector<Box2D>> people;
};

/// Checks that every topic of `options` is in the recording with its type and encodings, then
/// reads the contents in one pass; InputError for a topic without messages.
McapContents ReadContents(McapRecording& recording, const McapOptions& options);

/// CameraFromArrays of the two camera_info messages.
StereoCameraModel CameraOf(const McapContents& contents, const McapOptions& options,
                           const std::string& path);

}  // namespace dynobs::ros2
