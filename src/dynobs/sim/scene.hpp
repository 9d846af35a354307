#pragma once
/// Scene description of the stereo simulator (plain structs, no file format) and its evaluation at
/// a time t: world-frame primitives to ray-cast plus ground-truth agent states. World frame: z up,
/// floor at z = 0. Camera frame: OpenCV (x right, y down, z forward).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs::sim {

/// Procedural multi-octave value noise in surface-local coordinates, so it moves with its object
/// and is the same from both cameras. Strong contrast at 1-5 cm is what SGM matches on.
struct Texture {
    double albedo{0.5};  ///< mean reflectance [0..1]
    /// Reflectance = albedo + contrast * n, n the octave sum scaled to a standard deviation of
    /// 0.5 (clamped to [0.02, 1]); 0.5 gives a reflectance standard deviation of 0.25.
    double contrast{0.5};
    double cell_m{0.02};    ///< lattice spacing of the finest octave [m]
    int octaves{3};         ///< octaves, each twice as coarse as the one before
    std::uint32_t seed{0};  ///< pattern id, mixed with the simulator seed
    /// Strength of a view-dependent Phong highlight of Scene::lights [share of white]; with
    /// contrast near 0 this is the 'shiny floor' on which stereo matching fails (paper Fig. 3).
    double specular{0.0};
    double specular_exponent{60.0};  ///< Phong exponent: larger = smaller, sharper highlights
    double emission{0.0};  ///< self-lit radiance added [share of white], e.g. 1 for a window
};
/// Empty string if valid, else a message naming the bad field (same for every Validate below).
std::string Validate(const Texture& texture);

/// Piecewise-linear ground path walked at constant speed after a start delay, standing for
/// waits_s[i] on arrival at waypoint i; the walker stands still at the last waypoint. One
/// waypoint means standing still.
struct Path {
    std::vector<Eigen::Vector2d> waypoints;  ///< world x-y [m]
    double speed_mps{1.2};      ///< speed along the path [m/s] (walking; the paper robot's nominal)
    double start_delay_s{0.0};  ///< time spent at the first waypoint first [s]
    /// Optional speed per segment (waypoint i to i + 1) [m/s]: empty = speed_mps on all of them,
    /// else one per segment (e.g. a robot slowing down for a turn).
    std::vector<double> segment_speeds_mps{};
    /// Optional standing time on arrival at each waypoint [s]: empty = no waits, else one per
    /// waypoint, each >= 0 (waits_s[0] follows start_delay_s; the last one changes nothing).
    std::vector<double> waits_s{};
};
std::string Validate(const Path& path);

/// The state of a path at one time.
struct PathSample {
    Eigen::Vector2d position{Eigen::Vector2d::Zero()};  ///< world x-y [m]
    Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};  ///< world x-y [m/s], zero when standing
    /// Heading from world +x towards +y: of the current segment; while standing, of the segment
    /// just walked (before the first one: of the first segment).
    double yaw_rad{0.0};
    double distance_m{0.0};  ///< distance travelled so far [m] (drives the gait phase)
};
/// Samples `path` at time_s (a valid path); the exact derivative gives the velocity (zero
/// before the start, while waiting and after the last waypoint).
PathSample SamplePath(const Path& path, double time_s);

enum class AgentKind : std::uint8_t { kPerson, kObject };
/// Shape of an object agent: a box, or a sphere of diameter height_m rolling along its path.
enum class ObjectShape : std::uint8_t { kBox, kSphere };
/// "person" or "object".
const char* ToString(AgentKind kind);

/// An object moved by a person (a pushed trolley, bed or cart): until release_s it moves rigidly
/// with her, its centre at offset_m in her body frame and its heading hers (her velocity is its
/// velocity: her heading changes only in steps, at waypoints and when she stops with a
/// heading_deg, where it swings round her). From
/// release_s on it coasts straight on, keeping its heading, its velocity at release decaying
/// as exp(-(t - release_s) / coast_tau_s); coast_tau_s 0 = it stops where it was let go.
struct PushSpec {
    int agent{-1};                       ///< index of the person in Scene::agents; -1 = none
    Eigen::Vector2d offset_m{0.8, 0.0};  ///< its centre ahead of (x) and left of (y) her [m]
    double release_s{std::numeric_limits<double>::infinity()};  ///< let go [s]; inf = never
    double coast_tau_s{0.0};  ///< time constant of the coasting after release [s]
};

/// A moving agent. A person is 11 primitives (ellipsoid torso and head, cylinder neck, capsule
/// limbs) whose legs and arms swing with a gait phase 2 pi distance / stride_m; an object is a
/// textured box. Both face their walking direction, and heading_deg (if set) while standing.
struct Agent {
    AgentKind kind{AgentKind::kPerson};
    Path path;
    double height_m{1.75};                  ///< person stature or object box height [m]
    double stride_m{1.4};                   ///< person: distance per gait cycle (two steps) [m]
    Eigen::Vector2d footprint_m{0.5, 0.5};  ///< object: box length along heading, width [m]
    ObjectShape object_shape{ObjectShape::kBox};     ///< object: box or rolling sphere
    Texture texture{0.45, 0.5, 0.02, 3, 101};        ///< object surface or the person's shirt
    Texture legs_texture{0.3, 0.45, 0.02, 3, 102};   ///< person: trousers
    Texture skin_texture{0.65, 0.3, 0.015, 3, 103};  ///< person: head, neck, forearms
    /// Heading whenever the path stands (velocity zero: before the start, while waiting, after
    /// the last waypoint) [deg from world +x towards +y]; unset = the path's (PathSample).
    std::optional<double> heading_deg{};
    /// Object only: moved by a person instead of a path of its own (then `path` stays empty).
    PushSpec pushed_by;
};
std::string Validate(const Agent& agent);
/// Empty if agents[i] is not pushed or its pushed_by.agent is another agent and a person; else
/// a message starting "pushed_by.agent".
std::string ValidatePusher(const std::vector<Agent>& agents, size_t i);
/// The motion of agents[i] at time_s (valid agents): its path's sample with heading_deg while
/// standing, or for a pushed object its person's carried as PushSpec says.
PathSample SampleAgent(const std::vector<Agent>& agents, size_t i, double time_s);

/// A static axis-aligned box: wall, pillar, furniture.
struct StaticBox {
    Eigen::Vector3d min{Eigen::Vector3d::Zero()};  ///< world corner [m]
    Eigen::Vector3d max{Eigen::Vector3d::Ones()};  ///< world corner [m]
    Texture texture;
};
std::string Validate(const StaticBox& box);

/// The robot's left camera: on a ground path at a fixed height, pitched down by tilt_deg.
struct CameraTrajectory {
    /// Standing at the origin by default; 0.3 m/s is the demo's slow drive once waypoints are set.
    Path path{{Eigen::Vector2d(0.0, 0.0)}, 0.3, 0.0};
    double height_m{0.6};  ///< optical centre above the floor [m]
    double tilt_deg{5.0};  ///< downward pitch [deg]
    /// Face the current segment (world +x when standing on one waypoint), else use yaw_deg.
    bool yaw_follows_path{true};
    double yaw_deg{0.0};  ///< fixed heading from world +x towards +y [deg]
    /// Added to the heading: yaw_rate_dps * (t - path.start_delay_s) once started [deg/s];
    /// with one waypoint this turns the robot in place.
    double yaw_rate_dps{0.0};
};
std::string Validate(const CameraTrajectory& camera);
/// T_world_camera of the left camera at time_s (OpenCV axes: x right, y down, z forward).
Eigen::Isometry3d CameraPose(const CameraTrajectory& camera, double time_s);

/// Rectified grey stereo rig, rendered directly (no distortion). Defaults: the paper's 752x480
/// camera; hfov 90 deg gives fx = fy = 376 px; the right camera is baseline_m along camera +x.
/// Bounds a real scenario never reaches, so that a typo cannot render for ever or allocate
/// gigabytes (docs/scenario-format.md): image side [px], frame rate [Hz], frames per scenario.
inline constexpr int kMaxImageSide = 8192;
inline constexpr double kMaxFrameRateHz = 1000.0;
inline constexpr int kMaxFrames = 100000;

struct StereoRig {
    int width{752};              ///< image width [px]
    int height{480};             ///< image height [px]
    double hfov_deg{90.0};       ///< horizontal field of view [deg]
    double baseline_m{0.11};     ///< stereo baseline [m]
    double frame_rate_hz{20.0};  ///< frames per second [Hz]
    /// Left camera: fx = fy = (width / 2) / tan(hfov / 2), principal point at the image centre.
    PinholeCamera LeftCamera() const;
};
std::string Validate(const StereoRig& rig);

/// From time_s on, the sensor gain is multiplied by factor (auto-exposure steps, lights).
struct ExposureStep {
    double time_s{0.0};  ///< when the step happens [s]
    double factor{1.0};  ///< gain multiplier from then on, > 0
};

/// Everything the simulator renders. The floor (z = 0) is implicit; above everything is sky.
struct Scene {
    StereoRig rig;
    CameraTrajectory camera;
    double duration_s{8.0};                       ///< length of the sequence [s]
    Texture floor_texture{0.5, 0.5, 0.02, 3, 1};  ///< the floor z = 0, in world x-y
    std::vector<StaticBox> boxes;                 ///< walls, pillars, furniture
    std::vector<Agent> agents;  ///< instance id and AgentState::id follow this order
    /// Point lights [world m] that only cause the specular highlights (Texture::specular).
    std::vector<Eigen::Vector3d> lights;
    std::vector<ExposureStep> exposure;  ///< sorted by time; none = gain factor 1 throughout
    /// Frames at t = i / frame_rate_hz, i = 0 .. num_frames() - 1.
    int num_frames() const;
};
/// Empty string if valid, else "field.sub_field ..." naming the first bad field.
std::string Validate(const Scene& scene);
/// The gain factor of the last exposure step at or before time_s (1 before the first).
double ExposureAt(const Scene& scene, double time_s);

enum class Shape : std::uint8_t { kBox, kEllipsoid, kCapsule, kCylinder };

/// One world-frame primitive. Shape frame: centred, capsule and cylinder axis along z.
struct Primitive {
    Shape shape{Shape::kBox};
    Eigen::Isometry3d T_world_shape{Eigen::Isometry3d::Identity()};
    /// [m] box half extents; ellipsoid radii; capsule / cylinder (radius, radius, half axis).
    Eigen::Vector3d size{Eigen::Vector3d::Ones()};
    Texture texture;
    int instance{0};  ///< 0 = static world, 1 + agent index
};

/// Ground truth of one agent in one frame.
struct AgentState {
    int id{0};                                          ///< index into Scene::agents
    std::string kind;                                   ///< "person" or "object"
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< world: torso centre / box centre [m]
    Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};  ///< world x-y [m/s]
    double visible_fraction{0.0};  ///< visible / unoccluded pixels in the left image, 0..1
    bool in_fov{false};            ///< position projects into the left image
};

/// The scene frozen at one time: what the renderer needs and the geometric ground truth.
struct SceneState {
    double time_s{0.0};
    Eigen::Isometry3d T_world_camera{Eigen::Isometry3d::Identity()};  ///< left camera
    std::vector<Primitive> primitives;  ///< static boxes, then the agents' parts (no floor)
    std::vector<AgentState> agents;     ///< visible_fraction and in_fov left for the renderer
};
/// Evaluates a valid scene at time_s: poses, the person's gait (legs and arms swing with phase
/// 2 pi walked distance / stride_m, the lowest foot on the floor) and the agents' ground truth.
SceneState EvaluateScene(const Scene& scene, double time_s);

/// The first built-in scene (the benchmarks' fixture; `dynobs demo` runs a suite scenario): a
/// 10 m x 8 m textured room, a 0.6 x 0.6 x 0.8 m box 3 m ahead, two pillars, one person crossing
/// at 1.2 m/s 2.5-4 m ahead; the camera drives forward at 0.3 m/s for 8 s.
Scene DemoScene();
/// End-to-end test scene, 4 s on the default 752x480 rig:
/// camera forward at 0.25 m/s, one 0.5 x 0.5 x 1.7 m box moving at exactly (0, 1.0) m/s 2-4 m
/// from the camera, one static 0.6 x 0.6 x 0.8 m box (boxes.front()) and a back wall 7-8 m away.
Scene EndToEndScene();

}  // namespace dynobs::sim
