#pragma once
/// A ROS 2 recording in MCAP (a bare .mcap file or a rosbag2 folder), read without ROS 2, as a
/// FrameStream: `dynobs run X.mcap` and `dynobs run FOLDER` play it as BagStream plays a ROS 1
/// bag (docs/ros2.md, "Reading a ROS 2 recording"). Left and right images are paired by header
/// stamp as the recording streams by in log-time order; camera_info gives the camera; /tf and
/// /tf_static (TfBuffer), or else an odometry topic, the poses.
#include <memory>
#include <string>
#include <vector>

#include "dynobs/io/frame_stream.hpp"
#include "dynobs/io/stereo_recording.hpp"

namespace dynobs::ros2 {

struct McapOptions : RecordingOptions {
    /// nav_msgs/msg/Odometry: where tf does not connect world_frame to the left image's frame,
    /// the poses are its pose of child_frame_id in header.frame_id (interpolated at the image
    /// stamp) composed with /tf_static child_frame_id -> the image's frame; empty: none.
    std::string odom_topic;
};

/// Empty string if valid, else a message naming the bad field (RecordingOptions' checks; the
/// camera_info topics must differ; neither people_topic nor odom_topic is an image topic).
std::string Validate(const McapOptions& options);

class McapStream final : public FrameStream {
public:
    /// Opens the recording, checks its topics, their types and encodings, reads both
    /// camera_info, /tf, /tf_static and the odometry, and reads up to the first stereo pair.
    /// Throws InputError naming the file and the record or topic: a missing, truncated or
    /// corrupt file (a bad CRC), a topic that is not in the recording (the message lists its
    /// image topics) or has the wrong type or encoding, no camera_info, inconsistent
    /// camera_info, images that never pair, an image whose size is not its camera_info's, a
    /// first frame without a pose.
    McapStream(const std::string& path, const McapOptions& options);
    ~McapStream() override;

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
    const McapOptions& options() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::ros2
