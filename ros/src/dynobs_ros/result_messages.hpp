#pragma once
/// The pipeline's results of one frame as ROS 1 messages, the same for the node's topics and for
/// `dynobs run --out-bag`: tracks (dynobs_msgs), RViz markers, the four cost layers
/// (nav_msgs/OccupancyGrid in costmap_2d's 0..100 convention), the classified cloud and the
/// overlay picture. Pure conversions; MarkerBuilder keeps the trails between frames.
#include <dynobs_msgs/TrackedObjectArray.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include <array>
#include <string>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs/viz/birds_eye.hpp"

namespace dynobs::ros1 {

/// costmap_2d's translation of a cost (0 free .. 253 inscribed, 254 lethal) to an occupancy
/// value: 0 -> 0, 1..252 -> 1..98, 253 -> 99, 254 -> 100; an unobserved cell is -1.
std::int8_t OccupancyValue(std::uint8_t cost, bool observed);

/// A cost layer as an OccupancyGrid in the header's frame (the world frame of the layer).
nav_msgs::OccupancyGrid MakeOccupancyGrid(const GridLayer& layer, const std_msgs::Header& header);

/// Every object of the frame (its cluster, class, Kalman state) and every lost moving track.
dynobs_msgs::TrackedObjectArray MakeTracks(const FrameResult& result,
                                           const std_msgs::Header& header);

/// The filtered cloud (world frame) with fields x, y, z (float32), rgb (the class colour packed
/// as RViz reads it), class (uint8: dynobs_msgs/TrackedObject's constants; a point of no cluster
/// is UNCERTAIN, as the cost grid takes it) and track_id (int32, -1 for none).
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
    explicit MarkerBuilder(double trail_s = 5.0) : trails_(trail_s) {}
    visualization_msgs::MarkerArray Build(const FrameResult& result,
                                          const std_msgs::Header& header);

private:
    BirdsEyeTrails trails_;
};

}  // namespace dynobs::ros1
