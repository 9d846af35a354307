#include "dynobs_ros/results_bag.hpp"

#include <tf2_msgs/TFMessage.h>

#include "dynobs_ros/conversions.hpp"

namespace dynobs::ros1 {

const std::vector<std::string>& ResultsBagTopics() {
    static const std::vector<std::string> topics{
        "/dynobs/tracks",          "/dynobs/markers",           "/dynobs/costmap/static",
        "/dynobs/costmap/dynamic", "/dynobs/costmap/uncertain", "/dynobs/costmap/aggregated",
        "/dynobs/cloud",           "/dynobs/overlay",           "/tf"};
    return topics;
}

ResultsBag::ResultsBag(const std::string& path, const ResultsBagOptions& options, bool replace)
    : file_(path, replace, /*compress=*/true), options_(options), markers_(options.trail_s) {}

void ResultsBag::Add(const StereoFrame& frame, const FrameResult& result, const CostGrid& grid) {
    const std::vector<std::string>& topic = ResultsBagTopics();
    std_msgs::Header header;
    header.stamp = ToRosTime(result.time_s, file_.path() + ": frame " + std::to_string(frames_));
    header.frame_id = options_.world_frame;
    const ros::Time& t = header.stamp;
    file_.Write(topic[0], t, MakeTracks(result, header));
    file_.Write(topic[1], t, markers_.Build(result, header));
    file_.Write(topic[2], t, MakeOccupancyGrid(grid.static_layer(), header));
    file_.Write(topic[3], t, MakeOccupancyGrid(grid.dynamic_layer(), header));
    file_.Write(topic[4], t, MakeOccupancyGrid(grid.uncertain_layer(result.time_s), header));
    file_.Write(topic[5], t, MakeOccupancyGrid(grid.Aggregate(result.time_s), header));
    file_.Write(topic[6], t, MakeClassifiedCloud(result, header));
    std_msgs::Header camera = header;
    camera.frame_id = options_.camera_frame;
    file_.Write(topic[7], t, MakeOverlay(frame, result, camera));
    if (!result.input.skip() && !result.odometry.initialising) {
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
