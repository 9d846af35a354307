#include "dynobs_ros2/results_mcap.hpp"

#include "dynobs/messages/message_fill.hpp"
#include "dynobs_ros2/foxglove_json.hpp"
#include "dynobs_ros2/ros2_conversions.hpp"

namespace dynobs::ros2 {

const std::vector<std::string>& FoxgloveResultTopics() {
    static const std::vector<std::string> topics{"/dynobs/scene", ResultTopics()[2],
                                                 ResultTopics()[3], ResultTopics()[4],
                                                 ResultTopics()[5]};
    return topics;
}

ResultsMcap::ResultsMcap(const std::string& path, const ResultFrames& frames, bool replace,
                         ResultSchemas schemas)
    : schemas_(schemas),
      file_(path, replace, schemas == ResultSchemas::kRos2 ? "ros2" : ""),
      names_(frames),
      markers_(frames.trail_s) {}

void ResultsMcap::Add(const StereoFrame& frame, const FrameResult& result, const CostGrid& grid) {
    const std::string where = file_.path() + ": frame " + std::to_string(frames_);
    const std::uint64_t t = ToNanoseconds(result.time_s, where);
    if (schemas_ == ResultSchemas::kRos2)
        AddRos2(frame, result, grid, t, where);
    else
        AddFoxglove(result, grid, t);
    ++frames_;
}

void ResultsMcap::AddRos2(const StereoFrame& frame, const FrameResult& result, const CostGrid& grid,
                          std::uint64_t t, const std::string& where) {
    const std::vector<std::string>& topic = ResultTopics();
    const Header header = MakeHeader(t, names_.world_frame);
    ForEachResultMessage<TrackedObjectArray, MarkerArray, OccupancyGrid, PointCloud2>(
        result, grid, markers_.Build(result), header,
        [&](const std::string& name, const auto& msg) { file_.Write(name, t, msg); });
    file_.Write(topic[7], t,
                ToImage(ResultOverlay(frame, result), MakeHeader(t, names_.camera_frame), where));
    if (HasCameraPose(result)) {
        TFMessage tf;
        tf.transforms = {MakeTransform(header, names_.camera_frame, result.T_world_camera)};
        file_.Write(topic[8], t, tf);
    }
}

void ResultsMcap::AddFoxglove(const FrameResult& result, const CostGrid& grid, std::uint64_t t) {
    const std::vector<std::string>& topic = FoxgloveResultTopics();
    const std::string& world = names_.world_frame;
    file_.WriteJson(topic[0], "foxglove.SceneUpdate", FoxgloveSceneUpdateSchema(), t,
                    FoxgloveSceneJson(markers_.Build(result), t, world));
    const GridLayer layers[] = {grid.static_layer(), grid.dynamic_layer(),
                                grid.uncertain_layer(result.time_s), grid.Aggregate(result.time_s)};
    for (size_t i = 0; i < 4; ++i)
        file_.WriteJson(topic[i + 1], "foxglove.Grid", FoxgloveGridSchema(), t,
                        FoxgloveGridJson(layers[i], t, world));
}

}  // namespace dynobs::ros2
