#pragma once
/// A stereo recording written as a ROS 2 MCAP file, as a rectified stereo camera driver with
/// image_proc would have recorded it with `ros2 bag record -s mcap`: `dynobs sim SCENARIO --out
/// DIR --mcap OUT.mcap` writes the rendered frames so (the ground truth stays in DIR). The
/// topics, frames and message layout are those of the ROS 1 bag (ros/src/dynobs_ros/
/// bag_writer.hpp) and of tools/ros2-reference/write-reference.mjs.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"
#include "dynobs/messages/stereo_content.hpp"
#include "dynobs_ros2/ros2_recording.hpp"

namespace dynobs::ros2 {

/// The names of the recording (topics, frames) and its image messages.
struct StereoMcapOptions : StereoRecordingNames {
    /// PNG sensor_msgs/msg/CompressedImage on IMAGE/compressed instead of sensor_msgs/msg/Image.
    bool compressed{false};
};

class StereoMcapWriter {
public:
    /// Claims `path` as Ros2Recording does (`replace`: --force); the camera's size and baseline
    /// go into every camera_info.
    StereoMcapWriter(const std::string& path, const PinholeCamera& camera,
                     const StereoMcapOptions& options, bool replace);
    /// One frame at time_s [s]: /tf_static left -> right camera (the first frame), /tf world ->
    /// left camera, the images (CV_8UC1 as mono8, CV_8UC3 as bgr8), their camera_info, and
    /// `people` when set; stamps, log and publish times are time_s (InputError for a time that
    /// is not a ROS 2 time, or an image of another type).
    void Add(double time_s, const cv::Mat& left, const cv::Mat& right,
             const Eigen::Isometry3d& T_world_left, const std::vector<Box2D>* people);
    /// Completes the recording under its name.
    void Close() { file_.Close(); }
    size_t frames() const { return frames_; }

private:
    Ros2Recording file_;
    PinholeCamera camera_;
    StereoMcapOptions options_;
    size_t frames_{0};
};

}  // namespace dynobs::ros2
