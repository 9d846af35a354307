#pragma once
/// The whole pipeline of the paper (Fig. 2): stereo -> point cloud -> filtering -> clustering
/// (refined by people boxes) -> 3-D tracking -> static/dynamic classification -> motion
/// estimation -> three-layer cost grid. One Process() call per rectified stereo frame.
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dynobs/core/box_association.hpp"
#include "dynobs/core/box_tracker.hpp"
#include "dynobs/core/cost_grid.hpp"
#include "dynobs/core/dbscan.hpp"
#include "dynobs/core/filters.hpp"
#include "dynobs/core/ground_position.hpp"
#include "dynobs/core/input_health.hpp"
#include "dynobs/core/motion.hpp"
#include "dynobs/core/motion_classifier.hpp"
#include "dynobs/core/people_detector.hpp"
#include "dynobs/core/people_fusion.hpp"
#include "dynobs/core/stereo.hpp"
#include "dynobs/core/stereo_odometry.hpp"
#include "dynobs/core/tracker.hpp"
#include "dynobs/pipeline/timing.hpp"

namespace dynobs {

struct PipelineConfig {
    StereoConfig stereo;
    FilterConfig filter;
    DbscanConfig clustering;
    BoxRefinementConfig boxes;
    TrackerConfig tracking;
    /// Beyond the paper (issue 16): where a cluster stands, for its track and motion model.
    GroundPositionConfig ground_position;
    ClassifierConfig classification;
    MotionConfig motion;
    CostGridConfig cost_grid;
    /// Sections III-E/F: the people detector the front end runs on the left image (when
    /// detect_people), the IoU tracking of its boxes, and their fusion with the cluster tracks.
    DetectorConfig people_detector;
    BoxTrackerConfig box_tracking;
    FusionConfig fusion;
    /// Issue 12: the checks of each frame against the previous one, before its cloud is used.
    InputHealthConfig input_health;
    /// Issue 13: where the camera pose comes from, and the stereo odometry that estimates it.
    OdometryConfig odometry;
    /// Run the people detector (off: the paper's 13.5 Hz mode; boxes given in StereoFrame::people
    /// are used either way).
    bool detect_people{false};
    /// Threads of OpenCV's process-wide pool (the stereo matcher's). The pipeline never sets it:
    /// the front ends (CLI, ROS node) apply it once with cv::setNumThreads, so a library user
    /// keeps control of the process's pool. The pipelined runner's stereo worker and the
    /// detector thread are separate [threads].
    int num_threads{2};
    /// Stride over the depth-cropped points used as clearing rays of the static layer.
    int clearing_stride{16};
};

/// Empty string if valid, else "section.field: message" for the first bad field.
std::string Validate(const PipelineConfig& config);

/// One rectified stereo frame with its pose.
struct StereoFrame {
    double time_s{0.0};
    cv::Mat left, right;  ///< rectified, same size, CV_8UC1 or CV_8UC3
    PinholeCamera camera;  ///< full-resolution left camera
    /// The external pose (poses.txt, tf); used when the pipeline's odometry source is external.
    Eigen::Isometry3d T_world_camera{Eigen::Isometry3d::Identity()};
    /// false: there is no external pose (a dataset without poses.txt); with odometry.source
    /// auto the pipeline then estimates every pose itself.
    bool has_pose{true};
    /// People boxes for this frame (rectified left image pixels) given by the caller; when empty
    /// and the pipeline has a detector, it detects them.
    std::vector<Box2D> people;
    /// File name of the left image, for detectors that look boxes up by image (the file backend).
    std::string image_name;
};

/// A cluster of this frame with its track and class.
struct TrackedObject {
    int track_id{-1};
    ObjectClass object_class{ObjectClass::kUncertain};
    Cluster cluster;  ///< indices into FrameResult::filtered
    Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};  ///< Kalman estimate for moving ones [m/s]
    Eigen::Vector2d filtered_position{Eigen::Vector2d::Zero()};  ///< Kalman x-y, else centroid
    /// Covariance of the Kalman state (x, y, vx, vy) of a moving track; zero without a filter
    /// [m^2, m^2/s, m^2/s^2].
    Eigen::Matrix4d covariance{Eigen::Matrix4d::Zero()};
    ClusterVotes votes;
};

struct FrameResult {
    double time_s{0.0};
    /// What the input checks found. A frame they skip has no cloud and no objects: the tracks,
    /// the voting history and the cost grid stay as the last used frame left them.
    InputCheck input;
    /// The pose the frame was processed at: the external one, or the stereo odometry's
    /// (meaningless while odometry.initialising and for a skipped frame).
    Eigen::Isometry3d T_world_camera{Eigen::Isometry3d::Identity()};
    OdometryStatus odometry;
    /// h^s. (h^d of the frame is kept inside the pipeline, for the voting delta later.)
    Cloud filtered;
    std::vector<int> point_labels;  ///< index into `objects` per point of `filtered`, -1 none
    std::vector<TrackedObject> objects;
    std::vector<MovingObject> lost;  ///< moving tracks predicted through an occlusion
    std::vector<Box2D> people;       ///< the frame's people boxes with their box-track ids
    ModuleTimes times;
};

/// The output of Section III-A for one frame: points in the camera frame.
struct CameraCloud {
    Cloud points;          ///< camera frame [m]
    PinholeCamera camera;  ///< the camera at the disparity resolution
    std::vector<Box2D> people;  ///< boxes of the pipeline's detector (none without one)
    /// The detector skipped this frame (people_detector.every_n_frames): the box tracker
    /// carries the last detection's boxes instead.
    bool boxes_carried{false};
    FeatureFrame features;  ///< the odometry's corners (none when the pose is external)
    ModuleTimes times;     ///< point-cloud generation and detector times
};

class Pipeline {
public:
    /// Throws ConfigError naming the field when Validate(config) fails (in every build type).
    /// The disparity source defaults to SGBM + WLS. With a detector, GenerateCloud runs it on
    /// its own thread beside the stereo matching.
    explicit Pipeline(const PipelineConfig& config,
                      std::unique_ptr<DisparitySource> disparity = nullptr,
                      std::unique_ptr<PeopleDetector> detector = nullptr);
    ~Pipeline();
    /// GenerateCloud then ProcessCloud.
    FrameResult Process(const StereoFrame& frame);
    /// Section III-A: disparity and reprojection, and the people detector (III-E) in parallel.
    /// Touches only the disparity source and the detector, so it may run for frame t+1 on
    /// another thread while ProcessCloud runs for frame t.
    CameraCloud GenerateCloud(const StereoFrame& frame);
    /// Everything after Section III-A; frames must come in time order.
    FrameResult ProcessCloud(const StereoFrame& frame, CameraCloud cloud);
    const CostGrid& cost_grid() const;
    /// True when the poses come from the stereo odometry (decided at the first frame for
    /// odometry.source auto: stereo when it has no pose).
    bool estimates_poses() const;
    /// The stereo odometry's ground fit (not ok before it succeeded, or with external poses).
    const GroundFit& ground_fit() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace dynobs
