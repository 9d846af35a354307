#include "dynobs_ros/result_messages.hpp"

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include "dynobs/messages/message_fill.hpp"

namespace dynobs::ros1 {

nav_msgs::OccupancyGrid MakeOccupancyGrid(const GridLayer& layer, const std_msgs::Header& header) {
    return FillOccupancyGrid<nav_msgs::OccupancyGrid>(layer, header);
}

dynobs_msgs::TrackedObjectArray MakeTracks(const FrameResult& result,
                                           const std_msgs::Header& header) {
    return FillTracks<dynobs_msgs::TrackedObjectArray>(result, header);
}

sensor_msgs::PointCloud2 MakeClassifiedCloud(const FrameResult& result,
                                             const std_msgs::Header& header) {
    return FillClassifiedCloud<sensor_msgs::PointCloud2>(result, header);
}

sensor_msgs::Image MakeOverlay(const StereoFrame& frame, const FrameResult& result,
                               const std_msgs::Header& header) {
    return *cv_bridge::CvImage(header, sensor_msgs::image_encodings::BGR8,
                               ResultOverlay(frame, result))
                .toImageMsg();
}

visualization_msgs::MarkerArray MarkerBuilder::Build(const FrameResult& result,
                                                     const std_msgs::Header& header) {
    return FillMarkers<visualization_msgs::MarkerArray>(markers_.Build(result), header);
}

}  // namespace dynobs::ros1
