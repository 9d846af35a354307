#include "dynobs_ros2/foxglove_results.hpp"

#include "dynobs_ros2/foxglove_json.hpp"
#include "dynobs_ros2/ros2_conversions.hpp"

namespace dynobs::ros2 {

const std::vector<std::string>& FoxgloveResultTopics() {
    static const std::vector<std::string> topics{
        "/dynobs/scene", "/dynobs/costmap/static", "/dynobs/costmap/dynamic",
        "/dynobs/costmap/uncertain", "/dynobs/costmap/aggregated"};
    return topics;
}

FoxgloveResultsMcap::FoxgloveResultsMcap(const std::string& path, const ResultFrames& frames,
                                         bool replace)
    : file_(path, replace, /*profile=*/""), names_(frames), markers_(frames.trail_s) {}

void FoxgloveResultsMcap::Add(const FrameResult& result, const CostGrid& grid) {
    const std::vector<std::string>& topic = FoxgloveResultTopics();
    const std::uint64_t t =
        ToNanoseconds(result.time_s, file_.path() + ": frame " + std::to_string(frames_));
    const std::string& world = names_.world_frame;
    file_.WriteJson(topic[0], "foxglove.SceneUpdate", FoxgloveSceneUpdateSchema(), t,
                    FoxgloveSceneJson(markers_.Build(result), t, world));
    const GridLayer layers[] = {grid.static_layer(), grid.dynamic_layer(),
                                grid.uncertain_layer(result.time_s), grid.Aggregate(result.time_s)};
    for (size_t i = 0; i < 4; ++i)
        file_.WriteJson(topic[i + 1], "foxglove.Grid", FoxgloveGridSchema(), t,
                        FoxgloveGridJson(layers[i], t, world));
    ++frames_;
}

}  // namespace dynobs::ros2
