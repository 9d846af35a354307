#pragma once
/// A stereo recording written as a ROS 1 bag, as a rectified stereo camera driver with
/// image_proc would have recorded it: `dynobs sim SCENARIO --out DIR --bag OUT.bag` writes the
/// rendered frames so (the ground truth stays in DIR), for `dynobs run OUT.bag` and the tests.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"
#include "dynobs/messages/stereo_content.hpp"
#include "dynobs_ros/bag_file.hpp"

namespace dynobs::ros1 {

/// The names of the recording (topics, frames: StereoRecordingNames) and its image messages.
struct StereoBagOptions : StereoRecordingNames {
    /// PNG sensor_msgs/CompressedImage on IMAGE/compressed instead of sensor_msgs/Image.
    bool compressed{false};
};

class StereoBagWriter {
public:
    /// Claims `path` as BagFile does (`replace`: --force); the camera's size and baseline go
    /// into every camera_info (MakeCameraInfo).
    StereoBagWriter(const std::string& path, const PinholeCamera& camera,
                    const StereoBagOptions& options, bool replace);
    /// One frame: the images (CV_8UC1 as mono8, CV_8UC3 as bgr8) with their camera_info,
    /// /tf world -> left camera, and `people` when set; header stamps and record times are
    /// time_s (InputError for a time that is not a ROS time).
    void Add(double time_s, const cv::Mat& left, const cv::Mat& right,
             const Eigen::Isometry3d& T_world_left, const std::vector<Box2D>* people);
    /// Completes the bag under its name.
    void Close() { file_.Close(); }
    size_t frames() const { return frames_; }

private:
    void WriteImage(const std::string& topic, const std::string& frame, const ros::Time& stamp,
                    const cv::Mat& image);

    BagFile file_;
    PinholeCamera camera_;
    StereoBagOptions options_;
    size_t frames_{0};
};

}  // namespace dynobs::ros1
