#include "dynobs_ros/results_bag.hpp"

#include <tf2_msgs/TFMessage.h>

#include "dynobs/messages/message_fill.hpp"
#include "dynobs_ros/conversions.hpp"

namespace dynobs::ros1 {

ResultsBag::ResultsBag(const std::string& path, const ResultsBagOptions& options, bool replace)
    : file_(path, replace, /*compress=*/true), options_(options), markers_(options.trail_s) {}

void ResultsBag::Add(const StereoFrame& frame, const FrameResult& result, const CostGrid& grid) {
    const std::vector<std::string>& topic = ResultsBagTopics();
    std_msgs::Header header;
    header.stamp = ToRosTime(result.time_s, file_.path() + ": frame " + std::to_string(frames_));
    header.frame_id = options_.world_frame;
    const ros::Time& t = header.stamp;
    ForEachResultMessage<dynobs_msgs::TrackedObjectArray, visualization_msgs::MarkerArray,
                         nav_msgs::OccupancyGrid, sensor_msgs::PointCloud2>(
        result, grid, markers_.Build(result), header,
        [&](const std::string& name, const auto& msg) { file_.Write(name, t, msg); });
    std_msgs::Header camera = header;
    camera.frame_id = options_.camera_frame;
    file_.Write(topic[7], t, MakeOverlay(frame, result, camera));
    if (HasCameraPose(result)) {
        geometry_msgs::TransformStamped T;
        T.header = header;
        T.child_frame_id = options_.camera_frame;
        T.transform = ToTransformMsg(result.T_world_camera);
        tf2_msgs::TFMessage tf;
        tf.transforms.push_back(T);
        file_.Write(topic[8], t, tf);
    }
    ++frames_;
}

}  // namespace dynobs::ros1
