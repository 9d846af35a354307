#pragma once
/// The results of a run as an MCAP file, for Foxglove or `ros2 bag play`: per frame, stamped with
/// the image time and in the world frame, from the code that fills the ROS 1 results bag
/// (ros/src/dynobs_ros/results_bag.hpp; dynobs/messages/), in one of two schema sets:
///   ROS 2 (`dynobs run --out-mcap`): a rosbag2 recording on ResultTopics: tracks
///     (dynobs_msgs/msg/TrackedObjectArray), markers (visualization_msgs/msg/MarkerArray), the
///     four cost layers (nav_msgs/msg/OccupancyGrid), the classified cloud
///     (sensor_msgs/msg/PointCloud2), the overlay (sensor_msgs/msg/Image), the camera on /tf;
///   Foxglove (`--out-foxglove`): Foxglove's own schemas in JSON on FoxgloveResultTopics: the
///     markers as foxglove.SceneUpdate, the cost layers as foxglove.Grid (foxglove_json.hpp),
///     profile "" (the ros2 profile admits CDR only).
#include <string>
#include <vector>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/messages/result_content.hpp"
#include "dynobs/messages/result_markers.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs_ros2/ros2_recording.hpp"

namespace dynobs::ros2 {

enum class ResultSchemas { kRos2, kFoxglove };

/// The topics of the Foxglove results, in the order written per frame: /dynobs/scene, then the
/// static, dynamic, uncertain and aggregated cost layers (ResultTopics' names).
const std::vector<std::string>& FoxgloveResultTopics();

class ResultsMcap {
public:
    /// Claims `path` as Ros2Recording does (`replace`: --force).
    ResultsMcap(const std::string& path, const ResultFrames& frames, bool replace,
                ResultSchemas schemas = ResultSchemas::kRos2);
    /// One frame's results and the cost grid after it: every topic of the schema set's, /tf
    /// only where the frame has a pose (HasCameraPose).
    void Add(const StereoFrame& frame, const FrameResult& result, const CostGrid& grid);
    /// Completes the recording under its name.
    void Close() { file_.Close(); }
    size_t frames() const { return frames_; }
    const std::string& path() const { return file_.path(); }

private:
    void AddRos2(const StereoFrame& frame, const FrameResult& result, const CostGrid& grid,
                 std::uint64_t t, const std::string& where);
    void AddFoxglove(const FrameResult& result, const CostGrid& grid, std::uint64_t t);

    ResultSchemas schemas_;
    Ros2Recording file_;
    ResultFrames names_;
    ResultMarkers markers_;
    size_t frames_{0};
};

}  // namespace dynobs::ros2
