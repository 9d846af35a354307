#pragma once
/// A ROS 1 bag read directly with librosbag (no roscore) as a FrameStream: `dynobs run X.bag`
/// plays it as it plays a dataset folder (docs/ros.md, "Bags"). Left and right images are
/// paired by header stamp while the bag streams by in record order; camera_info gives the
/// camera, /tf and /tf_static the poses, an optional topic the people boxes.
#include <memory>
#include <string>
#include <vector>

#include "dynobs/io/dataset.hpp"
#include "dynobs/io/frame_stream.hpp"

namespace dynobs::ros1 {

/// The camera_info topic of an image topic by image_transport's convention: the image topic's
/// namespace + "/camera_info", a transport suffix (/compressed) dropped first:
/// /stereo/left/image_rect and /stereo/left/image_rect/compressed -> /stereo/left/camera_info.
std::string InfoTopicOf(const std::string& image_topic);

struct BagOptions {
    /// sensor_msgs/Image or sensor_msgs/CompressedImage (told by the bag's connection type).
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
std::string Validate(const BagOptions& options);

class BagStream final : public FrameStream {
public:
    /// Opens the bag, checks its topics and their types, reads both camera_info, /tf,
    /// /tf_static and the people boxes, and reads up to the first stereo pair. Throws
    /// InputError "BAG: ..." naming the topic: a missing, unreadable or corrupt file, a topic
    /// that is not in the bag (the message lists its image topics) or has the wrong type, no
    /// camera_info, inconsistent camera_info, images that never pair, an image whose size is
    /// not its camera_info's, a first frame without a pose.
    BagStream(const std::string& bag_path, const BagOptions& options);
    ~BagStream() override;

    std::optional<StereoFrame> Next() override;
    void Rewind() override;
    /// The left topic's message count: frames whose images do not pair are not played.
    size_t expected_frames() const override;
    const PinholeCamera& camera() const override;
    bool has_poses() const override;
    std::vector<std::string> messages() const override;
    const std::string& name() const override;
    /// What the pass so far left out: images without a partner, frames without a pose.
    std::string PassSummary() const;
    const BagOptions& options() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::ros1
