#pragma once
/// Motion estimation of dynamic tracks (paper Section III-G): one Kalman filter per dynamic
/// cluster track, kept predicting while the track is lost, and re-association of a new track
/// with a lost one when N(c_j | c_i, C_i) exceeds a threshold.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/core/kalman.hpp"

namespace dynobs {

struct MotionConfig {
    KalmanConfig kalman;
    /// A lost track keeps predicting this long before it is dropped [s].
    double max_lost_time_s{1.0};
    /// A new track j joins lost track i when N(c_j | c_i, C_i) exceeds this [1/m^2]. For an
    /// innovation covariance of (0.3 m)^2 I this is a Mahalanobis distance of about 3.
    double min_reassociation_likelihood{0.02};
    /// Beyond the paper: a new track that joins no lost one but is that likely under a moving
    /// track still seen starts with its velocity: a moving cluster that split (an occluder cut
    /// a person in two, one part kept the id) stays in motion instead of starting at rest.
    bool inherit_velocity{true};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const MotionConfig& config);

struct MovingObject {
    int track_id{-1};
    Eigen::Vector2d position{Eigen::Vector2d::Zero()};  ///< filtered x-y [m], world frame
    Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};  ///< [m/s]
    Eigen::Matrix4d covariance{Eigen::Matrix4d::Identity()};
    bool lost{false};    ///< not measured this frame, predicted only
    int num_updates{0};  ///< measurements so far
};

struct Measurement {
    int track_id{-1};
    Eigen::Vector2d position{Eigen::Vector2d::Zero()};  ///< centroid x-y [m]
    bool is_new_track{false};  ///< the cluster tracker started this track this frame
    /// The track was classified moving (dynamic or person) in its last decision. Only filters
    /// last updated by a moving measurement are candidates for re-association.
    bool is_moving{false};
};

class MotionEstimator {
public:
    explicit MotionEstimator(const MotionConfig& config) : config_(config) {}

    /// One frame at time_s (non-decreasing): predicts every filter to time_s, first
    /// re-associates new tracks with lost moving filters, most likely pair first, each at most
    /// once (returned as new id -> old id, so the caller relabels), then updates the filters of
    /// the measured tracks (creating filters for unknown ids), marks the others lost and drops
    /// lost filters older than max_lost_time_s. Track ids of `measurements` must be unique.
    std::map<int, int> Update(double time_s, std::vector<Measurement> measurements);

    /// Every filter (measured and lost), ordered by track id.
    std::vector<MovingObject> Objects() const;
    /// The filter of a track, if any.
    std::optional<MovingObject> Find(int track_id) const;
    /// Where the filter of a track expects it at time_s (not before the last Update) under
    /// constant velocity, if it has a filter.
    std::optional<Eigen::Vector2d> Predicted(int track_id, double time_s) const;

private:
    struct Entry {
        ConstantVelocityKalman filter;
        double last_update_s;
        int num_updates;
        bool lost;    ///< not measured in the last Update
        bool moving;  ///< the last measurement was moving (a re-association candidate)
    };
    /// Joins new tracks with lost filters; rewrites their ids in `measurements`.
    std::map<int, int> Reassociate(std::vector<Measurement>& measurements) const;
    /// For a new track without a filter: the moving filter under whose prediction its
    /// measurement is most likely (above min_reassociation_likelihood), if any.
    const ConstantVelocityKalman* Parent(const Measurement& m) const;
    MotionConfig config_;
    std::map<int, Entry> filters_;
    double time_s_{0.0};
    bool has_time_{false};
};

}  // namespace dynobs
