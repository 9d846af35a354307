#pragma once
/// What a ROS recording of a stereo camera is read with, ROS 1 bag (ros/, BagStream) or ROS 2
/// MCAP (ros2/, McapStream) alike: the options (topics, world frame, pairing, pose tolerance),
/// the camera_info topic convention, stamps as seconds, and the messages and checks both
/// streams tell in the same words (docs/ros.md "Bags", docs/ros2.md).
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dynobs/io/dataset.hpp"
#include "dynobs/io/stereo_camera_model.hpp"

namespace dynobs {

/// The camera_info topic of an image topic by image_transport's convention: the image topic's
/// namespace + "/camera_info", a transport suffix (/compressed) dropped first:
/// /stereo/left/image_rect and /stereo/left/image_rect/compressed -> /stereo/left/camera_info.
std::string InfoTopicOf(const std::string& image_topic);

struct RecordingOptions {
    /// sensor_msgs/Image or sensor_msgs/CompressedImage (told by the recording's topic type).
    std::string left_topic{"/stereo/left/image_rect"};
    std::string right_topic{"/stereo/right/image_rect"};
    /// sensor_msgs/CameraInfo of each camera; empty: InfoTopicOf(the image topic).
    std::string left_info_topic;
    std::string right_info_topic;
    /// dynobs_msgs/ImageBoxArray, matched to the left image by equal stamps; empty: no boxes.
    std::string people_topic;
    /// The poses are tf's world_frame -> the left image's header.frame_id at the image stamp.
    /// Where /tf and /tf_static connect no such frames, the frames have no pose (the stereo
    /// odometry estimates them, as for a folder without poses.txt).
    std::string world_frame{"world"};
    /// The images are raw: rectify them with the camera_info's K, D, R and P (as image_proc).
    bool rectify{false};
    /// 0: left and right pair only at equal stamps (message_filters ExactTime); > 0: each left
    /// image takes the nearest right one at most this far [s], in [0, 1].
    double max_stereo_dt_s{0.0};
    /// A frame up to this far before the first or after the last /tf stamp takes that end's
    /// pose [s] (tf2 itself does not extrapolate).
    double pose_tolerance_s{DatasetOptions{}.pose_tolerance_s};
    /// false: a frame without a pose (while others have one) is an error; true: it is skipped.
    bool skip_frames_without_pose{DatasetOptions{}.skip_frames_without_pose};
    /// Images of each side held while waiting for a partner; older ones are dropped [images].
    int queue_size{30};

    std::string left_info() const {
        return left_info_topic.empty() ? InfoTopicOf(left_topic) : left_info_topic;
    }
    std::string right_info() const {
        return right_info_topic.empty() ? InfoTopicOf(right_topic) : right_info_topic;
    }
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const RecordingOptions& options);

/// The double nearest to the stamp's decimal value sec.nnnnnnnnn [s] (one rounding), so that a
/// time written as text (times.txt) and as a stamp read back as the same double.
double StampSeconds(std::int64_t sec, std::uint32_t nanosec);
/// "sec.nnnnnnnnn", the frame's image name.
std::string StampText(std::int64_t sec, std::uint32_t nanosec);

/// Each topic of a recording with the types of its connections (ROS 1) or channels (ROS 2).
using TopicTypes = std::map<std::string, std::set<std::string>>;
/// The type of `topic`, which must be one of `allowed`; InputError "PATH: topic 'T' (ROLE) ..."
/// when it is not in the `container` ("bag", "recording"; the message lists its topics of the
/// allowed types) or has another type.
std::string RequireTopic(const TopicTypes& topics, const std::string& path,
                         const std::string& topic, const std::vector<std::string>& allowed,
                         const std::string& role, const std::string& container);

/// "PATH: stereo pairs of L and R at equal header stamps" (or the nearest within dt).
std::string PairingNote(const std::string& path, const RecordingOptions& options);
/// "PATH: camera from L and R: fx ..., baseline ... m, WxH (raw images rectified ...)".
std::string CameraNote(const std::string& path, const RecordingOptions& options,
                       const StereoCameraModel& model);
/// A people box of an ImageBoxArray message [px] as the pipeline takes it; InputError "where:
/// ..." for a non-finite value, a width or height that is not positive, or a score outside
/// [0, 1].
Box2D CheckedPeopleBox(float x, float y, float width, float height, float score,
                       const std::string& where);

/// The boxes of an ImageBoxArray message (ROS 1's generated type or the ROS 2 struct), each
/// checked by CheckedPeopleBox; `topic` names the message in errors.
template <class ArrayMsg>
std::vector<Box2D> ReadPeopleBoxes(const ArrayMsg& msg, const std::string& topic) {
    std::vector<Box2D> boxes;
    boxes.reserve(msg.boxes.size());
    for (const auto& b : msg.boxes)
        boxes.push_back(CheckedPeopleBox(b.x, b.y, b.width, b.height, b.score,
                                         topic + ": box " + std::to_string(boxes.size())));
    return boxes;
}

/// "PATH: people boxes of TOPIC (N messages), matched to the left images by stamp".
std::string PeopleNote(const std::string& path, const std::string& topic, size_t messages);
/// "PATH: poses from tf 'W' -> 'F' at each left image stamp (N transforms on /tf, M on
/// /tf_static)".
std::string TfPosesNote(const std::string& path, const std::string& world_frame,
                        const std::string& frame, size_t dynamic, size_t statics);
/// Why the poses come from the stereo odometry: the left image has no frame id (`frame` empty)
/// or tf has no transform world_frame -> frame.
std::string NoTfPosesNote(const std::string& path, const RecordingOptions& options,
                          const std::string& frame);
/// "PATH: WHO refused N transforms of /tf, /tf_static (NaN, a frame its own parent, ...)".
std::string RefusedTransformsNote(const std::string& path, const std::string& who, size_t n);
/// The InputError of images that never paired: what `nearest_gap_ns` (StereoPairer's
/// nearest_unpaired_gap_ns) says, and the option that would pair them.
[[noreturn]] void ThrowUnsynchronisable(const std::string& path, const RecordingOptions& options,
                                        std::optional<std::int64_t> nearest_gap_ns);
/// The InputError of a frame at `time_s` without a pose: `edge` and tf's `reason`.
[[noreturn]] void ThrowNoPose(const std::string& path, const RecordingOptions& options,
                              double time_s, const std::string& edge, const std::string& reason);
/// InputError "PATH: TOPIC: image of WxH at stamp S, but its camera_info (INFO) says WxH" when
/// `image` is not `width` x `height`.
void CheckImageSize(const cv::Mat& image, int width, int height, const std::string& path,
                    const std::string& topic, const std::string& info_topic,
                    const std::string& stamp);
/// Sets frame.left and frame.right from the decoded images: InputError when their channels
/// differ, rectified with the model's maps where it has them.
void SetFrameImages(StereoFrame& frame, const cv::Mat& left, const cv::Mat& right,
                    const StereoCameraModel& model, const std::string& path,
                    const RecordingOptions& options);
/// "PATH: N frames; L left and R right images without a partner[; K frames without a pose
/// skipped]": what a pass left out.
std::string PassSummaryText(const std::string& path, size_t frames, size_t left_dropped,
                            size_t right_dropped, size_t no_pose);

}  // namespace dynobs
