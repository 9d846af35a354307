#pragma once
/// The results of a run as ROS 2 messages, for Foxglove or `ros2 bag play`: per frame, stamped
/// with the image time and in the world frame, from the code that fills the ROS 1 results bag
/// (ros/src/dynobs_ros/results_bag.hpp; dynobs/messages/), in one of two schema sets:
///   ROS 2 (`dynobs run --out-mcap`, `--foxglove`): ResultTopics: tracks
///     (dynobs_msgs/msg/TrackedObjectArray), markers (visualization_msgs/msg/MarkerArray), the
///     four cost layers (nav_msgs/msg/OccupancyGrid), the classified cloud
///     (sensor_msgs/msg/PointCloud2), the overlay (sensor_msgs/msg/Image), the camera on /tf;
///   Foxglove (`--out-foxglove`): Foxglove's own schemas in JSON on FoxgloveResultTopics: the
///     markers as foxglove.SceneUpdate, the cost layers as foxglove.Grid (foxglove_json.hpp),
///     profile "" (the ros2 profile admits CDR only).
/// ResultMessages builds them into any MessageSink; ResultsMcap is the MCAP file of them.
#include <string>
#include <vector>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/messages/result_content.hpp"
#include "dynobs/messages/result_markers.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs_ros2/message_sink.hpp"
#include "dynobs_ros2/ros2_recording.hpp"

namespace dynobs::ros2 {

enum class ResultSchemas { kRos2, kFoxglove };

/// The topics of the Foxglove results, in the order written per frame: /dynobs/scene, then the
/// static, dynamic, uncertain and aggregated cost layers (ResultTopics' names).
const std::vector<std::string>& FoxgloveResultTopics();

/// A topic that ResultMessages writes, with its type.
struct ResultChannel {
    std::string topic;
    MessageType type;
};

/// Every topic of the schema set, with its type, in the order written per frame.
std::vector<ResultChannel> ResultChannels(ResultSchemas schemas);

/// Builds each frame's results as the messages of one schema set into a MessageSink; a topic the
/// sink does not want (MessageSink::Wants) is not built. Keeps the markers' trails across
/// frames.
class ResultMessages {
public:
    ResultMessages(const ResultFrames& frames, ResultSchemas schemas);
    /// One frame's results and the cost grid after it: every wanted topic of the schema set's,
    /// /tf only where the frame has a pose (HasCameraPose). `where` names the frame in errors.
    void Add(MessageSink& sink, const StereoFrame& frame, const FrameResult& result,
             const CostGrid& grid, const std::string& where);

private:
    void AddRos2(MessageSink& sink, const StereoFrame& frame, const FrameResult& result,
                 const CostGrid& grid, std::uint64_t t, const std::string& where);
    void AddFoxglove(MessageSink& sink, const FrameResult& result, const CostGrid& grid,
                     std::uint64_t t);

    ResultSchemas schemas_;
    std::vector<ResultChannel> channels_;  ///< ResultChannels(schemas_)
    ResultFrames names_;
    ResultMarkers markers_;
};

class ResultsMcap {
public:
    /// Claims `path` as Ros2Recording does (`replace`: --force).
    ResultsMcap(const std::string& path, const ResultFrames& frames, bool replace,
                ResultSchemas schemas = ResultSchemas::kRos2);
    /// One frame's results and the cost grid after it (ResultMessages::Add).
    void Add(const StereoFrame& frame, const FrameResult& result, const CostGrid& grid);
    /// Completes the recording under its name.
    void Close() { file_.Close(); }
    size_t frames() const { return frames_; }
    const std::string& path() const { return file_.path(); }

private:
    Ros2Recording file_;
    ResultMessages messages_;
    size_t frames_{0};
};

}  // namespace dynobs::ros2
