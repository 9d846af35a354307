#pragma once
/// The results of a run as a ROS 2 MCAP recording (`dynobs run ... --out-mcap RESULTS.mcap`),
/// for Foxglove or `ros2 bag play`: per frame, stamped with the image time and in the world
/// frame, what the ROS 1 results bag holds (ros/src/dynobs_ros/results_bag.hpp), on the same
/// topics (ResultTopics) and from the same code (dynobs/messages/): tracks
/// (dynobs_msgs/msg/TrackedObjectArray), markers (visualization_msgs/msg/MarkerArray), the four
/// cost layers (nav_msgs/msg/OccupancyGrid), the classified cloud (sensor_msgs/msg/PointCloud2),
/// the overlay (sensor_msgs/msg/Image) and the camera's pose on /tf.
#include <string>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/messages/result_content.hpp"
#include "dynobs/messages/result_markers.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs_ros2/ros2_recording.hpp"

namespace dynobs::ros2 {

class ResultsMcap {
public:
    /// Claims `path` as Ros2Recording does (`replace`: --force).
    ResultsMcap(const std::string& path, const ResultFrames& frames, bool replace);
    /// One frame's results and the cost grid after it: every topic of ResultTopics, /tf only
    /// where the frame has a pose (HasCameraPose).
    void Add(const StereoFrame& frame, const FrameResult& result, const CostGrid& grid);
    /// Completes the recording under its name.
    void Close() { file_.Close(); }
    size_t frames() const { return frames_; }
    const std::string& path() const { return file_.path(); }

private:
    Ros2Recording file_;
    ResultFrames names_;
    ResultMarkers markers_;
    size_t frames_{0};
};

}  // namespace dynobs::ros2
