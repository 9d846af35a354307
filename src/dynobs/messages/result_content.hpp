#pragma once
/// What the front ends publish of a frame's results, free of ROS and of any message type: the
/// topics, the tracks, the occupancy values of a cost layer, the classified cloud's points and
/// the overlay picture. The ROS 1 node and results bag (ros/) and the ROS 2 results recording
/// (ros2/) fill their messages from these (message_fill.hpp), so that both publish the same.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs {

/// The topics of a results recording, in the order written per frame: tracks, markers, the
/// static, dynamic, uncertain and aggregated cost layers, the cloud, the overlay, /tf.
const std::vector<std::string>& ResultTopics();

/// The world of poses that the stereo odometry made (the node's default ~odometry_frame).
inline constexpr const char* kOdometryFrame = "dynobs_odom";

/// The frames of a results recording (ROS 1 bag or ROS 2 MCAP).
struct ResultFrames {
    /// Frame of the results and parent of camera_frame: the poses' world (a bag's --world-frame,
    /// "world" for a folder; the node's "dynobs_odom" where the stereo odometry made the poses).
    std::string world_frame{"world"};
    /// Child of the processed camera pose (the rectified left camera) on /tf, and the overlay's
    /// frame: a name of its own, so that playing the results beside the recording gives no frame
    /// of the recording a second parent.
    std::string camera_frame{"dynobs_camera"};
    double trail_s{5.0};  ///< the markers' trails cover this time [s]
};

/// True when the frame has a camera pose to publish on /tf: not a skipped frame, not while the
/// odometry initialises.
bool HasCameraPose(const FrameResult& result);

/// costmap_2d's translation of a cost (0 free .. 253 inscribed, 254 lethal) to an occupancy
/// value: 0 -> 0, 1..252 -> 1..98, 253 -> 99, 254 -> 100; an unobserved cell is -1.
std::int8_t OccupancyValue(std::uint8_t cost, bool observed);
/// OccupancyValue of every cell of `layer`, row-major as its cost.
std::vector<std::int8_t> OccupancyValues(const GridLayer& layer);

/// One tracked object as dynobs_msgs/TrackedObject has it, in the world frame.
struct TrackRecord {
    std::int32_t id{0};
    std::uint8_t object_class{0};  ///< ObjectClass as its number (the message's constants)
    /// x-y: the Kalman estimate of a moving object, else the centroid; z: the centroid's [m]
    /// (0 for a lost track).
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};
    Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};  ///< [m/s]
    std::array<double, 16> covariance{};                ///< Kalman state (x, y, vx, vy), row-major
    Eigen::Vector3d box_min{Eigen::Vector3d::Zero()};   ///< the cluster's box [m]
    Eigen::Vector3d box_max{Eigen::Vector3d::Zero()};
    std::uint32_t point_count{0};
    bool lost{false};  ///< predicted through an occlusion: box and position are the prediction
};
/// Every object of the frame (its cluster, class, Kalman state), then every lost moving track.
std::vector<TrackRecord> TrackRecords(const FrameResult& result);

/// A field of a point cloud as sensor_msgs/PointField has it (ROS 1 and ROS 2 alike).
struct CloudField {
    static constexpr std::uint8_t kUint8 = 2, kInt32 = 5, kFloat32 = 7;  ///< PointField's numbers
    std::string name;
    std::uint32_t offset{0};  ///< bytes from the start of the point
    std::uint8_t datatype{0};
    std::uint32_t count{1};
};
/// The points of a cloud: one row of `width` points of `point_step` bytes, little endian.
struct CloudPoints {
    std::vector<CloudField> fields;
    std::uint32_t point_step{0};  ///< bytes per point
    std::uint32_t width{0};       ///< points
    std::vector<std::uint8_t> data;
};
/// The filtered cloud (world frame) with fields x, y, z (float32), rgb (the class colour packed
/// as RViz reads it: b, g, r, 0), track_id (int32, -1 for none) and class (uint8: ObjectClass's
/// number; a point of no cluster is UNCERTAIN, as the cost grid takes it). track_id comes before
/// class and each point is padded to 24 bytes, so that every field of every point is aligned.
CloudPoints ClassifiedCloudPoints(const FrameResult& result);

/// The CLI's overlay picture of the frame (DrawImageOverlay on the left image), BGR.
cv::Mat ResultOverlay(const StereoFrame& frame, const FrameResult& result);

}  // namespace dynobs
