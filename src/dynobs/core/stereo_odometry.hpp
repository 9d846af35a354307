#pragma once
/// The pose side of the stereo odometry (issue 13): frame-to-keyframe motion from the tracked
/// corners of feature_tracker.hpp. Landmarks are the keyframe's corners with their stereo depth
/// in the world frame; each frame's pose comes from a PnP RANSAC on them (cv::solvePnPRansac),
/// refined by Gauss-Newton on the stereo reprojection error (left pixel and disparity). Corners
/// the pipeline saw on moving, person or uncertain clusters, or inside people boxes, are left out.
/// When too few inliers remain the frame is flagged and its pose predicted at constant velocity.
#include <deque>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <Eigen/Geometry>

#include "dynobs/core/feature_tracker.hpp"
#include "dynobs/core/input_health.hpp"
#include "dynobs/core/pose_track.hpp"
#include "dynobs/core/types.hpp"

namespace dynobs {

struct OdometryConfig {
    /// Where the camera pose comes from: "external" (the frame's pose, e.g. poses.txt), "stereo"
    /// (this odometry), "auto" (stereo when the first frame has no pose, external otherwise).
    std::string source{"auto"};
    /// The image side: corner tracking.
    FeatureTrackerConfig features;
    /// Corners nearer than this get no landmark (below the matcher's range) [m].
    double min_depth_m{0.3};
    /// Corners farther than this get no landmark: stereo depth error grows with the square of
    /// the depth [m].
    double max_depth_m{20.0};
    /// PnP RANSAC reprojection threshold of an inlier [px].
    double ransac_threshold_px{2.0};
    int ransac_iterations{100};  ///< PnP RANSAC iterations (minimal samples of 4 corners, AP3P)
    /// The least PnP inliers of a trusted pose; below it the frame is flagged and its pose
    /// predicted at constant velocity.
    int min_inliers{20};
    /// A new keyframe when fewer of its landmarks than this remain inliers.
    int keyframe_min_inliers{80};
    /// A new keyframe when the camera has moved farther than this from the keyframe [m].
    double keyframe_distance_m{1.0};
    /// A new keyframe when the camera has turned more than this from the keyframe [deg].
    double keyframe_angle_deg{15.0};
    /// Leave out the corners the pipeline saw on dynamic, person and uncertain clusters and
    /// inside people boxes (false: use every corner, to measure what the feedback buys).
    bool leave_out_moving{true};
    /// Pixels of the people boxes and of the image boxes of moving and uncertain clusters
    /// around which corners are left out [px].
    double exclusion_margin_px{4.0};
    int refine_iterations{10};  ///< Gauss-Newton iterations of the refinement on the inliers
    double huber_px{1.5};  ///< Huber threshold of the refinement's residuals [px]
    /// The constant-velocity prediction's velocity is the mean over the trusted poses of about
    /// this long (one frame's pose noise divided by one frame interval would dominate) [s].
    double velocity_window_s{0.25};
    /// Weight of a disparity residual relative to a pixel residual in the refinement (0: the
    /// left pixel only) [share].
    double disparity_weight{1.0};
    /// Ground-plane fit of the first frame (it defines the world frame: z up, the ground at
    /// z = 0): RANSAC inlier distance [m].
    double ground_inlier_m{0.03};
    int ground_iterations{200};  ///< RANSAC iterations of the ground-plane fit
    int ground_min_points{300};  ///< least inlier points of a ground-plane fit that counts
    /// Largest angle between the ground plane's normal and the camera's up direction: a robot's
    /// camera looks about level, and a steeper plane is a ramp, a wall or a stereo artefact
    /// (a shiny floor's reflections) [deg].
    double ground_max_tilt_deg{20.0};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const OdometryConfig& config);

/// True for "external", "stereo" and "auto".
bool IsOdometrySource(const std::string& source);

/// Corners the ego-motion must not use, by what the pipeline saw them on.
struct FeatureExclusion {
    std::unordered_set<int> moving;     ///< dynamic and person clusters, people boxes: never used
    /// Uncertain clusters: left out unless fewer than 2 min_inliers correspondences would
    /// remain (the first frames, before any vote, are all uncertain).
    std::unordered_set<int> uncertain;
};

/// What the odometry found in one frame.
struct OdometryStatus {
    bool estimated{false};     ///< the pose came from this odometry (false: external)
    bool initialising{false};  ///< no ground plane yet: no pose (the frame is not used)
    bool flagged{false};       ///< too few inliers: the pose is a constant-velocity prediction
    bool reset{false};         ///< the landmarks were lost: a new keyframe at the prediction
    bool keyframe{false};      ///< this frame became a keyframe
    int features{0};           ///< corners of the frame
    int with_depth{0};         ///< of them, with a disparity (landmarks if it is a keyframe)
    int correspondences{0};    ///< landmarks seen in this frame and not left out
    int excluded{0};           ///< correspondences left out (moving, uncertain, people boxes)
    bool kept_uncertain{false};  ///< the uncertain corners were used (too few without them)
    int inliers{0};
    double reprojection_rms_px{0.0};  ///< of the inliers after refinement [px]
    /// The relative pose of this frame cannot be trusted: Section III-D does not vote on it.
    bool uncertain() const { return flagged || initialising; }
};

/// The world frame fitted to the ground: camera height and attitude.
struct GroundFit {
    bool ok{false};
    double camera_height_m{0.0};
    double pitch_deg{0.0};  ///< camera z axis above the horizon, positive looking up [deg]
    double roll_deg{0.0};   ///< camera x axis about its z axis, positive right side down [deg]
    int inliers{0};
    /// T_world_camera: z up, the ground at z = 0, the origin below the camera, x along the
    /// camera's view projected onto the ground.
    Eigen::Isometry3d T_world_camera{Eigen::Isometry3d::Identity()};
};

/// RANSAC plane through the camera-frame points below the camera whose normal lies within
/// ground_max_tilt_deg of the camera's up (-y), refined by least squares; deterministic (seeded).
GroundFit FitGround(const Cloud& points_camera, const OdometryConfig& config);

/// Pose refinement by Gauss-Newton with Huber weights on the stereo reprojection error: for
/// each world point, its pixel (u, v) and, where disparity > 0, its disparity. Returns the
/// refined T_world_camera; `rms_px` gets the inliers' root-mean-square pixel error.
Eigen::Isometry3d RefinePose(const Eigen::Isometry3d& T_world_camera,
                             const std::vector<Eigen::Vector3d>& world_points,
                             const std::vector<Feature>& observations, const PinholeCamera& camera,
                             const OdometryConfig& config, double* rms_px = nullptr);

class StereoOdometry {
public:
    /// Throws ConfigError naming the field for an invalid config. A pose that moves the camera
    /// beyond `limits` (IsPoseJump: the robot's top speed and turn rate) is not trusted.
    StereoOdometry(const OdometryConfig& config, const InputHealthConfig& limits);
    /// The camera pose of a frame at time_s (frames in time order) from its features;
    /// corners in `left_out` are not used. `points_camera` (the frame's
    /// cloud) is used for the ground fit until it succeeds; `camera` is the full-resolution
    /// left camera. When status.initialising, the pose is meaningless.
    Eigen::Isometry3d Estimate(double time_s, const FeatureFrame& frame,
                               const FeatureExclusion& left_out,
                               const Cloud& points_camera, const PinholeCamera& camera,
                               OdometryStatus* status);
    /// Forgets the motion (after a time gap the constant-velocity prediction is stale).
    void ForgetVelocity() {
        has_velocity_ = false;
        trusted_.clear();
    }
    const GroundFit& ground() const { return ground_; }

private:
    void MakeKeyframe(const FeatureFrame& frame, const Eigen::Isometry3d& T_world_camera,
                      const PinholeCamera& camera);
    Eigen::Isometry3d Predict(double time_s) const;

    OdometryConfig config_;
    InputHealthConfig limits_;
    GroundFit ground_;
    std::unordered_map<int, Eigen::Vector3d> landmarks_;  ///< feature id -> world point
    Eigen::Isometry3d keyframe_pose_{Eigen::Isometry3d::Identity()};
    bool has_velocity_{false};
    std::deque<StampedPose> trusted_;  ///< the last velocity_window_s of estimated poses
    double last_time_s_{0.0};
    Eigen::Isometry3d last_pose_{Eigen::Isometry3d::Identity()};
    Eigen::Vector3d velocity_{Eigen::Vector3d::Zero()};  ///< world [m/s]
    Eigen::Vector3d angular_velocity_{Eigen::Vector3d::Zero()};  ///< world rotation vector [rad/s]
};

/// The ids of `frame`'s features inside any of `boxes` grown by margin_px.
std::vector<int> FeaturesInBoxes(const FeatureFrame& frame, const std::vector<Box2D>& boxes,
                                 double margin_px);

}  // namespace dynobs
