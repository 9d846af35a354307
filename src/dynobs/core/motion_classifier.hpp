#pragma once
/// Static / dynamic classification by per-point voting (paper Section III-D): each point of a
/// cluster in the filtered cloud h^s_t votes dynamic when its nearest neighbour in the dense cloud
/// h^d_{t-delta} is at least l_NN * delta away. Points outside the previous field of view (or
/// whose search ball reaches beyond the previous l_d), and points previously occluded by a
/// cluster of another track, do not vote.
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

struct ClassifierConfig {
    /// delta: the caller compares clouds about this far apart [s]; the votes use the actual dt.
    double delta_s{0.4};
    /// l_NN: a point votes dynamic when its distance d to the nearest point of h^d at the
    /// voting frame, over the actual time dt between the two frames, is d / dt >= this [m/s].
    double velocity_threshold_mps{0.45};
    int min_dynamic_votes{100};  ///< l_dyn^abs: dynamic votes that make a cluster dynamic [votes]
    double min_dynamic_fraction{0.8};  ///< l_dyn^rel: a dynamic fraction that does too [0..1]
    double tau_s{0.4};                 ///< tau: a class inconsistent within tau is uncertain [s]
    int min_votes{5};  ///< with fewer voting points a frame makes no decision [votes]
    /// A class needs this many agreeing decisions within tau (one noisy frame is no evidence)
    /// [decisions].
    int min_consistent_decisions{3};
    /// Points of h^d_{t-delta} sampled (seeded) to approximate the previous depth map g_{t-delta};
    /// 0 disables the occlusion test [points].
    int occlusion_samples{6000};
    /// 2-D nearest-neighbour search radius on the previous image plane, in pixels of that
    /// camera [px].
    double occlusion_radius_px{3.0};
    /// The previous point occludes when it is nearer than the query by more than this [m].
    double occlusion_depth_margin_m{0.15};
    /// Beyond the paper: the voting radius is at least the stereo depth noise at the point,
    /// z^2 / (f * b) * this, with f and b of the previous frame's (disparity) camera; a wall at
    /// 5 m is otherwise seen to move by its depth noise alone. 0 = the paper's l_NN * dt only
    /// (and for cameras without a baseline); in pixels of disparity [px].
    double disparity_noise_px{0.0};
    /// Beyond the paper: a later frame trusts h^d only up to the depth whose disparity is this
    /// much above l_d's (VotingDepth): a static point near l_d was as likely measured beyond
    /// l_d a frame earlier, by its stereo noise, and cropped, so it would find no earlier
    /// neighbour. In disparity, so the margin grows with the square of the depth as stereo
    /// noise does; 0 = up to l_d, as in the paper; in pixels of the disparity camera [px].
    double depth_limit_margin_px{0.3};
    /// Beyond the paper: a cluster whose centroid moved by at least l_NN * dt since the frame it
    /// votes against is dynamic, whatever its points vote, when it was seen whole in both: a
    /// face sliding within its own plane (a cart's side) finds an earlier neighbour at every
    /// point. Seen whole: at most this fraction of its points did not vote (outside the previous
    /// view, previously occluded) and its point count changed by at most that fraction too.
    /// 0 = votes only, as in the paper [0..1].
    double max_unseen_fraction{0.1};
    /// That rule only for clusters of at most this extent along the ground (x or y): a large
    /// surface's centroid moves with the part of it in view [m].
    double max_displaced_extent_m{1.5};
    /// Beyond the paper: a track whose ground path, over the frames where both its class and
    /// its own evidence (votes or a people box) said moving, is at least this long stays
    /// dynamic when it stops and its votes turn static, while it is tracked and keeps half its
    /// points: a trolley let go or a dog that sits is still a movable object, not part of the
    /// static map. Only for clusters of at most max_displaced_extent_m. 0 = the class of the
    /// votes, as in the paper [m].
    double stopped_mover_travel_m{1.0};
    /// Beyond the paper: l_dyn^abs's dynamic votes must lie within this extent along the
    /// ground (x and y, between their 10th and 90th percentiles): the rule is there for a moving
    /// object inside a larger cluster (a person merged with a wall), whose votes are where the
    /// object is, while a 3,000-point wall near l_d or seen at a grazing angle collects 100
    /// noisy dynamic votes spread over metres. l_dyn^rel is unchanged. 0 = off, as in the
    /// paper [m].
    double max_dynamic_spread_m{1.5};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const ClassifierConfig& config);

/// What the classifier needs of one frame (the current one, or one kept from delta earlier).
struct ClassifierFrame {
    double time_s{0.0};
    Cloud dense;                       ///< h^d, world frame
    Cloud filtered;                    ///< h^s, world frame
    std::vector<int> point_track_ids;  ///< track id per point of `filtered`, -1 for none
    PinholeCamera camera;              ///< image plane for the field-of-view and occlusion tests
    Eigen::Isometry3f T_world_camera{Eigen::Isometry3f::Identity()};
    /// How far that frame's h^d is complete (l_d, or VotingDepth within it): farther points
    /// may not have been observed [m].
    double max_depth_m{5.0};
};

struct ClusterVotes {
    int num_static{0};
    int num_dynamic{0};
    int num_outside_fov{0};  ///< excluded: outside the previous field of view, or within the
                             ///< voting radius of its l_d (or beyond it)
    int num_occluded{0};     ///< excluded: previously occluded by another track
    /// The cluster's centroid moved by at least l_NN * dt since the previous frame, seen whole
    /// in both (ClassifierConfig::max_unseen_fraction).
    bool displaced{false};
    /// The extent along the ground of the dynamic-voting points, x or y, between their 10th
    /// and 90th percentiles (ClassifierConfig::max_dynamic_spread_m) [m].
    float dynamic_spread_m{0.f};
    /// kStatic or kDynamic by l_dyn^abs / l_dyn^rel, kUncertain with fewer than min_votes;
    /// kDynamic when displaced.
    ObjectClass frame_class{ObjectClass::kUncertain};
};

/// The depth to which a later frame's vote trusts a frame's h^d: l_d = max_depth_m brought
/// nearer by depth_limit_margin_px of disparity with the disparity camera's f * b (l_d for a
/// camera without a baseline) [m].
double VotingDepth(double max_depth_m, const PinholeCamera& camera_d,
                   const ClassifierConfig& config);

/// True when a point at p_camera (in the previous camera's frame) with the search radius
/// radius_m cannot vote: outside the previous image, or its ball reaching beyond the depth to
/// which the previous h^d is complete (ClassifierFrame::max_depth_m).
bool OutsidePreviousView(const ClassifierFrame& previous, const Eigen::Vector3f& p_camera,
                         float radius_m);

/// Class of one cluster from its static and dynamic votes (l_dyn^abs or l_dyn^rel, min_votes),
/// or kDynamic when displaced.
ObjectClass DecideClass(const ClusterVotes& votes, const ClassifierConfig& config);

/// Votes of each cluster of the current frame (indices into `points`, its h^s at time_s, one
/// track id each) against `previous`. Deterministic for given inputs (the occlusion sample is
/// seeded). With time_s - previous.time_s <= 0 or an empty previous.dense nothing was observed
/// twice: every cluster gets no vote (kUncertain).
std::vector<ClusterVotes> VoteClusters(const Cloud& points, double time_s,
                                       const std::vector<Cluster>& clusters,
                                       const std::vector<int>& cluster_track_ids,
                                       const ClassifierFrame& previous,
                                       const ClassifierConfig& config);

}  // namespace dynobs
