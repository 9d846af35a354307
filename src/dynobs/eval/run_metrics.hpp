#pragma once
/// The tracking part of `dynobs eval DATASET RUN_DIR` (docs/evaluation.md): which ground-truth
/// agent positions count, the run's moving tracks as CLEAR MOT hypotheses, and the velocity
/// error of matched tracks. Pure functions over the rows of gt/objects.csv and tracks.csv.
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/eval/clear_mot.hpp"

namespace dynobs {

/// One row of a simulated dataset's gt/objects.csv (world frame, z up) [m, m/s].
struct GtAgentRow {
    int frame{0};
    double time_s{0.0};
    int id{0};
    std::string kind;  ///< "person", "object", ...
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};
    Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};
    double visible_fraction{0.0};  ///< unoccluded fraction of the agent's pixels, 0..1
    bool in_fov{false};
};

/// One row of a run's tracks.csv (world frame) [m, m/s].
struct TrackRow {
    int frame{0};
    double time_s{0.0};
    int track_id{0};
    std::string object_class;  ///< "static", "dynamic", "uncertain", "person"
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};
    Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};
    int num_points{0};
};

/// Which ground-truth positions count. They are checked in this order, and an excluded one is
/// counted under the first rule it fails (standing last, and only for the moving agents).
struct GtSelectionConfig {
    double max_depth_m{5.0};           ///< l_d: depth along the true camera's z [m]
    double min_visible_fraction{0.5};  ///< unoccluded fraction needed, 0..1
    /// Moving agents only: an agent moves while its speed |v| (gt/objects.csv) is above this
    /// [m/s].
    double min_speed_mps{0.2};
};

std::string Validate(const GtSelectionConfig& config);

struct GtSelection {
    std::vector<MotPoint> points;    ///< the counted positions (ground plane x, y)
    std::vector<MotPoint> excluded;  ///< the excluded positions with a true pose
    int num_rows{0};
    int no_pose{0};     ///< no true camera pose for the frame
    int out_of_fov{0};  ///< in_fov == 0
    int too_far{0};     ///< depth > max_depth_m (or behind the camera)
    int occluded{0};    ///< visible_fraction < min_visible_fraction
    int standing{0};    ///< moving agents only: not MovingRows
};

/// The counted positions of `rows`; T_world_camera maps frame -> true camera pose.
GtSelection SelectGroundTruth(const std::vector<GtAgentRow>& rows,
                              const std::map<int, Eigen::Isometry3d>& T_world_camera,
                              const GtSelectionConfig& config);

/// Per row of `rows`, whether its agent moves: its speed is above min_speed_mps, or was so at a
/// row of the same id at most hold_s earlier (time_s), the classifier's tau: a class takes tau to
/// follow the motion (Section III-D). hold_s >= 0.
std::vector<bool> MovingRows(const std::vector<GtAgentRow>& rows, double min_speed_mps,
                             double hold_s);

/// SelectGroundTruth of the agents that move (MovingRows with config.min_speed_mps, hold_s): a
/// position that passes the other rules but whose agent stands is excluded as `standing`.
GtSelection SelectMovingGroundTruth(const std::vector<GtAgentRow>& rows,
                                    const std::map<int, Eigen::Isometry3d>& T_world_camera,
                                    const GtSelectionConfig& config, double hold_s);

/// The tracks of class dynamic or person as hypotheses (ground plane x, y).
std::vector<MotPoint> MovingTracks(const std::vector<TrackRow>& tracks);

/// The hypotheses CLEAR MOT scores, and those it ignores: a hypothesis farther than
/// max_distance_m from every counted position of its frame but within it of an excluded one
/// (an agent out of view, beyond l_d or mostly occluded) tracks something real that the rules do
/// not count, so it is neither a match nor a false positive (KITTI's "don't care").
struct ScoredHypotheses {
    std::vector<MotPoint> scored;
    int num_ignored{0};
};

ScoredHypotheses DropDontCare(const std::vector<MotPoint>& hyp, const GtSelection& selection,
                              double max_distance_m);

struct VelocityError {
    int num_matches{0};
    std::optional<double> rmse_mps;  ///< sqrt(mean |v_gt - v_track|^2), ground plane [m/s]
};

/// Velocity error over `matches` (ClearMotResult::matches); velocities are looked up by
/// (frame, id).
VelocityError VelocityRmse(const std::vector<MotMatch>& matches, const std::vector<GtAgentRow>& gt,
                           const std::vector<TrackRow>& tracks);

/// The tracking scores of one ground-truth selection.
struct SelectionScore {
    GtSelection selection;      ///< counts (points are the CLEAR MOT ground truth)
    int ignored_hypotheses{0};  ///< near an excluded position only (DropDontCare)
    ClearMotResult mot;
    VelocityError velocity;
};

/// CLEAR MOT of the moving tracks against `selection` (DropDontCare first), and the velocity
/// error over its matches; Validate(mot) must be empty.
SelectionScore ScoreSelection(GtSelection selection, const std::vector<GtAgentRow>& gt,
                              const std::vector<TrackRow>& tracks, const ClearMotConfig& mot);

}  // namespace dynobs
