#pragma once
/// Builders of the static world from architectural parts (all axis-aligned StaticBoxes): rooms,
/// walls with doorways, pillars, tables and bright windows; the lateral offset of a path (groups
/// walking side by side); and the static map sampled on the world's surfaces (the paper's LiDAR
/// map m_l).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "dynobs/sim/scene.hpp"

namespace dynobs::sim {

/// A gap in a wall, from the floor up to height_m.
struct Doorway {
    double at_m{1.0};      ///< distance of the gap centre from WallSpec::from along the wall [m]
    double width_m{0.9};   ///< gap width [m]
    double height_m{2.1};  ///< gap height; the wall above it stays (a lintel) [m]
};

/// A straight wall along world x or y (StaticBoxes are axis-aligned), centred on from-to.
struct WallSpec {
    Eigen::Vector2d from{0.0, 0.0};  ///< one end of the centre line, world x-y [m]
    Eigen::Vector2d to{1.0, 0.0};    ///< the other end; from-to is parallel to x or y [m]
    double height_m{2.8};            ///< [m]
    double thickness_m{0.2};         ///< [m]
    std::vector<Doorway> doorways;   ///< gaps, within the wall
    Texture texture{0.55, 0.5, 0.02, 3, 0};
};
std::string Validate(const WallSpec& wall);
std::vector<StaticBox> WallBoxes(const WallSpec& wall);

/// Four walls just outside the rectangle [min, max] and optionally a ceiling slab.
struct RoomSpec {
    Eigen::Vector2d min{-2.0, -4.0};  ///< inner corner, world x-y [m]
    Eigen::Vector2d max{8.0, 4.0};    ///< inner corner [m]
    double height_m{2.8};             ///< inner height (floor to ceiling) [m]
    double thickness_m{0.2};          ///< of walls and ceiling [m]
    bool ceiling{true};               ///< add the ceiling slab
    Texture texture{0.55, 0.5, 0.02, 3, 0};
};
std::string Validate(const RoomSpec& room);
std::vector<StaticBox> RoomBoxes(const RoomSpec& room);

/// A floor-standing box of footprint size_m centred at centre: pillar, cabinet, crate.
struct PillarSpec {
    Eigen::Vector2d centre{0.0, 0.0};  ///< world x-y [m]
    Eigen::Vector2d size_m{0.4, 0.4};  ///< extent along x and y [m]
    double height_m{2.8};              ///< [m]
    Texture texture{0.5, 0.5, 0.02, 3, 0};
};
std::string Validate(const PillarSpec& pillar);
StaticBox PillarBox(const PillarSpec& pillar);

/// A table: a top slab on four square legs at its corners.
struct TableSpec {
    Eigen::Vector2d centre{0.0, 0.0};  ///< world x-y [m]
    Eigen::Vector2d size_m{1.2, 0.8};  ///< top extent along x and y [m]
    double height_m{0.75};             ///< floor to top surface [m]
    double top_thickness_m{0.04};      ///< [m]
    double leg_m{0.05};                ///< leg side length [m]
    Texture texture{0.45, 0.5, 0.02, 3, 0};
};
std::string Validate(const TableSpec& table);
std::vector<StaticBox> TableBoxes(const TableSpec& table);

/// The path moved offset_m to its left (negative: right), each waypoint along the bisector of
/// its segments; a one-waypoint path moves along world +y.
Path OffsetPath(const Path& path, double offset_m);

/// A group walking side by side: copies of one agent on paths offset by spacing_m, centred on
/// the agent's path, each with its own texture patterns.
struct GroupSpec {
    int count{1};           ///< members, >= 1
    double spacing_m{0.7};  ///< lateral distance between neighbours [m]
};
std::string Validate(const GroupSpec& group);
std::vector<Agent> GroupMembers(const Agent& agent, const GroupSpec& group);

/// Points on the static world's surfaces about spacing_m apart, world frame [m]: every box face
/// except those on the floor, and the floor z = 0 outside the boxes within the xy bounds of the
/// boxes (or within 10 m of the camera path when there are none).
std::vector<Eigen::Vector3f> SampleStaticMap(const Scene& scene, double spacing_m);

}  // namespace dynobs::sim
