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

std::vector<ResultChannel> ResultChannels(ResultSchemas schemas) {
    std::vector<ResultChannel> channels;
    if (schemas == ResultSchemas::kFoxglove) {
        const std::vector<std::string>& topic = FoxgloveResultTopics();
        channels.push_back(
            {topic[0], JsonType("foxglove.SceneUpdate", FoxgloveSceneUpdateSchema())});
        for (size_t i = 1; i < topic.size(); ++i)
            channels.push_back({topic[i], JsonType("foxglove.Grid", FoxgloveGridSchema())});
        return channels;
    }
    const std::vector<std::string>& topic = ResultTopics();
    channels.push_back({topic[0], Ros2Type<TrackedObjectArray>()});
    channels.push_back({topic[1], Ros2Type<MarkerArray>()});
    for (size_t i = 2; i < 6; ++i) channels.push_back({topic[i], Ros2Type<OccupancyGrid>()});
    channels.push_back({topic[6], Ros2Type<PointCloud2>()});
    channels.push_back({topic[7], Ros2Type<Image>()});
    channels.push_back({topic[8], Ros2Type<TFMessage>()});
    return channels;
}

ResultMessages::ResultMessages(const ResultFrames& frames, ResultSchemas schemas)
    : schemas_(schemas),
      channels_(ResultChannels(schemas)),
      names_(frames),
      markers_(frames.trail_s) {}

void ResultMessages::Add(MessageSink& sink, const StereoFrame& frame, const FrameResult& result,
                         const CostGrid& grid, const std::string& where) {
    const std::uint64_t t = ToNanoseconds(result.time_s, where);
    if (schemas_ == ResultSchemas::kRos2)
        AddRos2(sink, frame, result, grid, t, where);
    else
        AddFoxglove(sink, result, grid, t);
}

void ResultMessages::AddRos2(MessageSink& sink, const StereoFrame& frame, const FrameResult& result,
                             const CostGrid& grid, std::uint64_t t, const std::string& where) {
    const std::vector<std::string>& topic = ResultTopics();
    const Header header = MakeHeader(t, names_.world_frame);
    const auto wants = [&](const std::string& name) { return sink.Wants(name); };
    // The markers' trails need every frame, watched or not.
    const std::vector<SceneMarker> markers = markers_.Build(result);
    ForEachResultMessage<TrackedObjectArray, MarkerArray, OccupancyGrid, PointCloud2>(
        result, grid, markers, header, wants,
        [&](const std::string& name, const auto& msg) { sink.Write(name, t, msg); });
    if (wants(topic[7]))
        sink.Write(
            topic[7], t,
            ToImage(ResultOverlay(frame, result), MakeHeader(t, names_.camera_frame), where));
    if (HasCameraPose(result) && wants(topic[8])) {
        TFMessage tf;
        tf.transforms = {MakeTransform(header, names_.camera_frame, result.T_world_camera)};
        sink.Write(topic[8], t, tf);
    }
}

void ResultMessages::AddFoxglove(MessageSink& sink, const FrameResult& result, const CostGrid& grid,
                                 std::uint64_t t) {
    const std::string& world = names_.world_frame;
    const std::vector<SceneMarker> markers = markers_.Build(result);
    const auto write = [&](const ResultChannel& channel, const auto& json) {
        if (sink.Wants(channel.topic))
            sink.WriteBytes(channel.topic, channel.type, t, json(), false);
    };
    write(channels_[0], [&] { return FoxgloveSceneJson(markers, t, world); });
    write(channels_[1], [&] { return FoxgloveGridJson(grid.static_layer(), t, world); });
    write(channels_[2], [&] { return FoxgloveGridJson(grid.dynamic_layer(), t, world); });
    write(channels_[3],
          [&] { return FoxgloveGridJson(grid.uncertain_layer(result.time_s), t, world); });
    write(channels_[4], [&] { return FoxgloveGridJson(grid.Aggregate(result.time_s), t, world); });
}

ResultsMcap::ResultsMcap(const std::string& path, const ResultFrames& frames, bool replace,
                         ResultSchemas schemas)
    : file_(path, replace, schemas == ResultSchemas::kRos2 ? "ros2" : ""),
      messages_(frames, schemas) {}

void ResultsMcap::Add(const StereoFrame& frame, const FrameResult& result, const CostGrid& grid) {
    messages_.Add(file_, frame, result, grid, file_.path() + ": frame " + std::to_string(frames_));
    ++frames_;
}

}  // namespace dynobs::ros2
