#pragma once
/// The results of a run in Foxglove's own schemas (`dynobs run ... --out-foxglove SCENE.mcap`),
/// for Foxglove's 3D panel: per frame, stamped with the image time and in the world frame, the
/// markers as foxglove.SceneUpdate on /dynobs/scene and the four cost layers as foxglove.Grid
/// on /dynobs/costmap/{static,dynamic,uncertain,aggregated} (foxglove_json.hpp). An MCAP file of
/// JSON messages with JSON Schemas, profile "" (the ros2 profile admits CDR only); the same
/// content as --out-mcap's markers and grids (dynobs/messages/).
#include <string>
#include <vector>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/messages/result_content.hpp"
#include "dynobs/messages/result_markers.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs_ros2/ros2_recording.hpp"

namespace dynobs::ros2 {

/// The topics of a Foxglove results file, in the order written per frame: the scene, then the
/// static, dynamic, uncertain and aggregated cost layers.
const std::vector<std::string>& FoxgloveResultTopics();

class FoxgloveResultsMcap {
public:
    /// Claims `path` as Ros2Recording does (`replace`: --force).
    FoxgloveResultsMcap(const std::string& path, const ResultFrames& frames, bool replace);
    /// One frame's markers and the cost grid after it: every topic of FoxgloveResultTopics.
    void Add(const FrameResult& result, const CostGrid& grid);
    /// Completes the file under its name.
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
