#pragma once
/// The markers of a frame's results, free of ROS: what visualization_msgs/MarkerArray carries in
/// ROS 1 and ROS 2 alike (the same type and action numbers), for RViz and Foxglove.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs/viz/birds_eye.hpp"

namespace dynobs {

/// A colour as std_msgs/ColorRGBA has it, components in [0, 1].
struct MarkerColour {
    float r{0.f}, g{0.f}, b{0.f}, a{0.f};
};
/// ClassColour (palette.hpp) of `c` with opacity `alpha`.
MarkerColour ClassMarkerColour(ObjectClass c, float alpha);

/// One visualization_msgs/Marker in the results' world frame, orientation the identity.
struct SceneMarker {
    /// visualization_msgs/Marker's numbers (the same in ROS 1 and ROS 2).
    static constexpr std::int32_t kArrow = 0, kCube = 1, kCylinder = 3, kLineStrip = 4,
                                  kTextViewFacing = 9;
    static constexpr std::int32_t kAdd = 0, kDeleteAll = 3;
    std::string ns;
    std::int32_t id{0};
    std::int32_t type{kArrow};
    std::int32_t action{kAdd};
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< [m]
    Eigen::Vector3d scale{Eigen::Vector3d::Zero()};     ///< as the type reads it [m]
    MarkerColour colour;
    std::vector<Eigen::Vector3d> points;  ///< an arrow's tail and head, a line strip's points [m]
    std::string text;
};

/// The markers of a frame: first a DELETEALL, so that objects gone from the frame vanish; then
/// per object a box coloured by class ("boxes"), its id and class as text ("labels") and, when
/// it moves, a velocity arrow ("velocities"); a faint disc at the predicted position of each
/// lost track ("lost"); the trail of each moving track ("trails"). Keeps the trails between
/// frames.
class ResultMarkers {
public:
    /// Trails cover the last trail_s seconds [s].
    explicit ResultMarkers(double trail_s = 5.0) : trails_(trail_s) {}
    std::vector<SceneMarker> Build(const FrameResult& result);

private:
    BirdsEyeTrails trails_;
};

}  // namespace dynobs
