#include "dynobs_ros2/results_mcap.hpp"

#include "dynobs/messages/message_fill.hpp"
#include "dynobs_ros2/ros2_conversions.hpp"

namespace dynobs::ros2 {

ResultsMcap::ResultsMcap(const std::string& path, const ResultFrames& frames, bool replace)
    : file_(path, replace), names_(frames), markers_(frames.trail_s) {}

void ResultsMcap::Add(const StereoFrame& frame, const FrameResult& result, const CostGrid& grid) {
    const std::vector<std::string>& topic = ResultTopics();
    const std::string where = file_.path() + ": frame " + std::to_string(frames_);
    const std::uint64_t t = ToNanoseconds(result.time_s, where);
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
    ++frames_;
}

}  // namespace dynobs::ros2
