#pragma once
/// The pipeline's results of one frame as ROS 1 messages, the same for the node's topics and for
/// `dynobs run --out-bag`: tracks (dynobs_msgs), RViz markers, the four cost layers
/// (nav_msgs/OccupancyGrid in costmap_2d's 0..100 convention), the classified cloud and the
/// overlay picture. Pure conversions; MarkerBuilder keeps the trails between frames. What they
/// hold is computed once for ROS 1 and ROS 2 (dynobs/messages/), these fill ROS 1's types.
#include <dynobs_msgs/TrackedObjectArray.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/messages/result_content.hpp"
#include "dynobs/messages/result_markers.hpp"
#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::ros1 {

/// A cost layer as an OccupancyGrid in the header's frame (the world frame of the layer), in
/// costmap_2d's convention (OccupancyValue, dynobs/messages/result_content.hpp).
nav_msgs::OccupancyGrid MakeOccupancyGrid(const GridLayer& layer, const std_msgs::Header& header);

/// Every object of the frame (its cluster, class, Kalman state) and every lost moving track.
dynobs_msgs::TrackedObjectArray MakeTracks(const FrameResult& result,
                                           const std_msgs::Header& header);

/// The filtered cloud (world frame) of ClassifiedCloudPoints: fields x, y, z (float32), rgb (the
/// class colour packed as RViz reads it), track_id (int32, -1 for none) and class (uint8:
/// dynobs_msgs/TrackedObject's constants; a point of no cluster is UNCERTAIN).
sensor_msgs::PointCloud2 MakeClassifiedCloud(const FrameResult& result,
                                             const std_msgs::Header& header);

/// The CLI's overlay picture (DrawImageOverlay) as a bgr8 image.
sensor_msgs::Image MakeOverlay(const StereoFrame& frame, const FrameResult& result,
                               const std_msgs::Header& header);

/// RViz markers of a frame: a box per object coloured by class, its id and class as text, a
/// velocity arrow per moving object, a faint disc at the predicted position of each lost track,
/// the trail of each moving track; every array starts with a
/// DELETEALL so that objects gone from the frame vanish.
class MarkerBuilder {
public:
    /// Trails cover the last trail_s seconds [s].
    explicit MarkerBuilder(double trail_s = 5.0) : markers_(trail_s) {}
    /// The frame's markers (ResultMarkers), each with `header`.
    visualization_msgs::MarkerArray Build(const FrameResult& result,
                                          const std_msgs::Header& header);

private:
    ResultMarkers markers_;
};

}  // namespace dynobs::ros1
