#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <random>

#include "dynobs/core/motion_classifier.hpp"
#include "test_utils.hpp"

namespace dynobs {
namespace {

using test::Concat;

/// 320 x 240 camera, horizontal half field of view atan(160 / 300) = 28 deg.
PinholeCamera TestCamera() {
    PinholeCamera c;
    c.fx = c.fy = 300.0;
    c.cx = 159.5;
    c.cy = 119.5;
    c.width = 320;
    c.height = 240;
    return c;
}

/// Camera 1 m above the origin looking along world +x, turned left by yaw_rad about z.
Eigen::Isometry3f CameraPose(float yaw_rad) {
    Eigen::Matrix3f R_world_optical;
    R_world_optical << 0.f, 0.f, 1.f, -1.f, 0.f, 0.f, 0.f, -1.f, 0.f;
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.linear() = Eigen::AngleAxisf(yaw_rad, Eigen::Vector3f::UnitZ()) * R_world_optical;
    T.translation() = Eigen::Vector3f(0.f, 0.f, 1.f);
    return T;
}

/// Vertical grid of points at x, covering [y0, y1] x [z0, z1] (a wall, or the visible face of
/// a box or person).
Cloud Wall(float x, float y0, float y1, float z0, float z1, float spacing_m) {
    Cloud points = test::MakeHorizontalPatch(y0, y1, z0, z1, x, spacing_m);
    for (auto& p : points) p = Eigen::Vector3f(p.z(), p.x(), p.y());
    return points;
}

Cloud Jitter(Cloud points, float sigma_m, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> g(0.f, sigma_m);
    for (auto& p : points) p += Eigen::Vector3f(g(rng), g(rng), g(rng));
    return points;
}

ClassifierFrame Frame(double time_s, Cloud dense, Cloud filtered, std::vector<int> ids) {
    ClassifierFrame f;
    f.time_s = time_s;
    f.dense = std::move(dense);
    f.filtered = std::move(filtered);
    f.point_track_ids = std::move(ids);
    if (f.point_track_ids.empty()) f.point_track_ids.assign(f.filtered.size(), -1);
    f.camera = TestCamera();
    f.T_world_camera = CameraPose(0.f);
    return f;
}

/// VoteClusters for the h^s and time of `current` (a frame the test also keeps for later).
std::vector<ClusterVotes> Votes(const ClassifierFrame& current,
                                const std::vector<Cluster>& clusters, const std::vector<int>& ids,
                                const ClassifierFrame& previous, const ClassifierConfig& config) {
    return VoteClusters(current.filtered, current.time_s, clusters, ids, previous, config);
}

/// Cluster of the points [begin, end) of `points` (all of them by default).
Cluster Range(const Cloud& points, int begin = 0, int end = -1) {
    std::vector<int> indices;
    for (int i = begin; i < (end < 0 ? static_cast<int>(points.size()) : end); ++i)
        indices.push_back(i);
    return MakeCluster(points, indices);
}

/// Naive reference: dynamic votes by brute-force nearest neighbour distance d >= r.
int NaiveDynamicVotes(const Cloud& current, const Cluster& cluster, const Cloud& dense, float r) {
    int dynamic = 0;
    for (const int i : cluster.indices) {
        float best = std::numeric_limits<float>::infinity();
        for (const auto& p : dense) best = std::min(best, (p - current[size_t(i)]).norm());
        dynamic += best >= r;
    }
    return dynamic;
}

TEST(MotionClassifier, DefaultsAreThePaperValuesAndValid) {
    const ClassifierConfig c;
    EXPECT_DOUBLE_EQ(c.delta_s, 0.4);
    EXPECT_DOUBLE_EQ(c.velocity_threshold_mps, 0.45);
    EXPECT_EQ(c.min_dynamic_votes, 100);
    EXPECT_DOUBLE_EQ(c.min_dynamic_fraction, 0.8);
    EXPECT_DOUBLE_EQ(c.tau_s, 0.4);
    EXPECT_EQ(c.min_votes, 5);
    EXPECT_EQ(c.min_consistent_decisions, 3);
    EXPECT_EQ(c.occlusion_samples, 6000);
    EXPECT_DOUBLE_EQ(c.occlusion_radius_px, 3.0);
    EXPECT_DOUBLE_EQ(c.occlusion_depth_margin_m, 0.15);
    EXPECT_EQ(Validate(c), "");
}

TEST(MotionClassifier, ValidateRejectsEachBadFieldByName) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<std::pair<std::string, std::function<void(ClassifierConfig&)>>> cases = {
        {"delta_s", [](auto& c) { c.delta_s = 0.0; }},
        {"delta_s", [&](auto& c) { c.delta_s = nan; }},
        {"velocity_threshold_mps", [](auto& c) { c.velocity_threshold_mps = -0.1; }},
        {"min_dynamic_votes", [](auto& c) { c.min_dynamic_votes = 0; }},
        {"min_dynamic_fraction", [](auto& c) { c.min_dynamic_fraction = 0.0; }},
        {"min_dynamic_fraction", [](auto& c) { c.min_dynamic_fraction = 1.01; }},
        {"tau_s", [](auto& c) { c.tau_s = -0.1; }},
        {"min_votes", [](auto& c) { c.min_votes = 0; }},
        {"min_consistent_decisions", [](auto& c) { c.min_consistent_decisions = 0; }},
        {"occlusion_samples", [](auto& c) { c.occlusion_samples = -1; }},
        {"occlusion_radius_px", [](auto& c) { c.occlusion_radius_px = 0.0; }},
        {"occlusion_depth_margin_m", [](auto& c) { c.occlusion_depth_margin_m = -0.01; }},
        {"disparity_noise_px", [](auto& c) { c.disparity_noise_px = -0.1; }},
        {"disparity_noise_px", [&](auto& c) { c.disparity_noise_px = nan; }},
        {"depth_limit_margin_px", [](auto& c) { c.depth_limit_margin_px = -0.1; }},
        {"depth_limit_margin_px", [&](auto& c) { c.depth_limit_margin_px = nan; }},
        {"max_unseen_fraction", [](auto& c) { c.max_unseen_fraction = 1.5; }},
        {"max_unseen_fraction", [&](auto& c) { c.max_unseen_fraction = nan; }},
        {"max_displaced_extent_m", [](auto& c) { c.max_displaced_extent_m = 0.0; }},
        {"stopped_mover_travel_m", [](auto& c) { c.stopped_mover_travel_m = -1.0; }},
        {"stopped_mover_travel_m", [&](auto& c) { c.stopped_mover_travel_m = nan; }},
        {"max_dynamic_spread_m", [](auto& c) { c.max_dynamic_spread_m = -1.0; }},
        {"max_dynamic_spread_m", [&](auto& c) { c.max_dynamic_spread_m = nan; }},
    };
    for (const auto& [field, mutate] : cases) {
        ClassifierConfig c;
        mutate(c);
        EXPECT_NE(Validate(c).find(field), std::string::npos) << field << ": " << Validate(c);
    }
    ClassifierConfig edge;  // the inclusive ends of each range are valid
    edge.min_dynamic_fraction = 1.0;
    edge.tau_s = 0.0;
    edge.occlusion_samples = 0;
    edge.occlusion_depth_margin_m = 0.0;
    EXPECT_EQ(Validate(edge), "");
}

TEST(MotionClassifier, AbsoluteOrRelativeDynamicVotesMakeAClusterDynamic) {
    const ClassifierConfig c;
    auto decide = [&](int s, int d) { return DecideClass({s, d, 7, 7, {}}, c); };
    EXPECT_EQ(decide(2, 2), ObjectClass::kUncertain);  // 4 votes < min_votes
    EXPECT_EQ(decide(5, 0), ObjectClass::kStatic);
    EXPECT_EQ(decide(1000, 100), ObjectClass::kDynamic);  // l_dyn^abs
    EXPECT_EQ(decide(1000, 99), ObjectClass::kStatic);
    EXPECT_EQ(decide(2, 8), ObjectClass::kDynamic);  // l_dyn^rel: 0.8 exactly
    EXPECT_EQ(decide(3, 8), ObjectClass::kStatic);
}

TEST(MotionClassifier, AbsoluteVotesSpreadOverAWallDoNotMakeItDynamicButAnObjectsDo) {
    // A 4 m wall at 3 m with one point in 15 seen 0.3 m nearer (stereo noise at a grazing
    // angle): over 100 dynamic votes over 4 m. Then the wall with a person-sized patch moved.
    const Cloud wall = Wall(3.f, -2.f, 2.f, 0.2f, 1.8f, 0.05f);
    Cloud noisy = wall, patch = wall;
    for (size_t i = 0; i < noisy.size(); i += 15) noisy[i].x() -= 0.3f;
    for (auto& p : patch)
        if (p.y() > 0.2f && p.y() < 0.8f) p.x() -= 0.3f;
    const auto previous = Frame(0.0, wall, wall, {});
    const ClassifierConfig with_spread;
    ClassifierConfig paper;
    paper.max_dynamic_spread_m = 0.0;
    const auto vote = [&](const Cloud& now, const ClassifierConfig& config) {
        const auto current = Frame(0.4, now, now, {});
        return Votes(current, {Range(current.filtered)}, {0}, previous, config)[0];
    };
    const ClusterVotes spread = vote(noisy, with_spread);
    ASSERT_GE(spread.num_dynamic, 100);
    EXPECT_GT(static_cast<double>(spread.dynamic_spread_m), with_spread.max_dynamic_spread_m);
    EXPECT_EQ(spread.frame_class, ObjectClass::kStatic);
    EXPECT_EQ(vote(noisy, paper).frame_class, ObjectClass::kDynamic);
    const ClusterVotes object = vote(patch, with_spread);
    ASSERT_GE(object.num_dynamic, 100);
    EXPECT_LT(object.dynamic_spread_m, 0.7f);
    EXPECT_EQ(object.frame_class, ObjectClass::kDynamic);
}

TEST(MotionClassifier, StaticWallSeenTwiceVotesStatic) {
    const Cloud wall = Wall(3.f, -1.f, 1.f, 0.2f, 1.8f, 0.03f);
    const auto previous = Frame(0.0, Jitter(wall, 0.01f, 1), Jitter(wall, 0.01f, 2), {});
    const auto current = Frame(0.4, Jitter(wall, 0.01f, 3), Jitter(wall, 0.01f, 4), {});
    const auto votes = Votes(current, {Range(current.filtered)}, {0}, previous, {});
    ASSERT_EQ(votes.size(), 1u);
    EXPECT_EQ(votes[0].num_static, static_cast<int>(wall.size()));
    EXPECT_EQ(votes[0].num_dynamic + votes[0].num_outside_fov + votes[0].num_occluded, 0);
    EXPECT_EQ(votes[0].frame_class, ObjectClass::kStatic);
}

TEST(MotionClassifier, DepthNoiseRadiusKeepsAFarNoisyWallStaticButNotAMovingBox) {
    // f b = 30 px m: at 4.5 m one pixel of disparity is 0.68 m of depth. Stereo depth errors
    // are correlated over a surface: 0.37 px of disparity error moves the whole wall 0.25 m,
    // beyond the paper's radius l_NN dt = 0.18 m.
    const auto with_baseline = [](ClassifierFrame f) {
        f.camera.baseline_m = 0.1;
        return f;
    };
    const Cloud wall = Wall(4.5f, -1.f, 1.f, 0.2f, 1.8f, 0.05f);
    Cloud farther = wall;
    for (auto& p : farther) p.x() += 0.25f;
    const auto previous = with_baseline(Frame(0.0, farther, farther, {}));
    const auto current = with_baseline(Frame(0.4, wall, wall, {}));
    ClassifierConfig paper, noise_aware;
    paper.depth_limit_margin_px = noise_aware.depth_limit_margin_px = 0.0;  // the radius alone
    noise_aware.disparity_noise_px = 0.5;  // radius at 4.5 m: 4.5^2 / 30 * 0.5 = 0.34 m
    const auto votes = [&](const ClassifierFrame& c, const ClassifierFrame& p,
                           const ClassifierConfig& config) {
        return Votes(c, {Range(c.filtered)}, {0}, p, config)[0];
    };
    EXPECT_EQ(votes(current, previous, paper).num_dynamic, static_cast<int>(wall.size()));
    EXPECT_EQ(votes(current, previous, paper).frame_class, ObjectClass::kDynamic);
    EXPECT_EQ(votes(current, previous, noise_aware).num_dynamic, 0);
    EXPECT_EQ(votes(current, previous, noise_aware).frame_class, ObjectClass::kStatic);
    // A person-sized face at 2.5 m moved 0.5 m sideways is still dynamic (radius 0.18 m there:
    // 2.5^2 / 30 * 0.5 = 0.10 m < l_NN dt).
    const Cloud before = Wall(2.5f, -0.3f, 0.3f, 0.2f, 1.8f, 0.03f);
    Cloud after = before;
    for (auto& p : after) p.y() += 0.5f;
    const auto moved = votes(with_baseline(Frame(0.4, after, after, {})),
                             with_baseline(Frame(0.0, before, before, {})), noise_aware);
    EXPECT_EQ(moved.frame_class, ObjectClass::kDynamic);
}

TEST(MotionClassifier, BoxMovedSidewaysVotesDynamicAtItsLeadingEdge) {
    // A 1 m wide face moved 0.5 m in 0.4 s, in front of a background wall.
    const Cloud background = Wall(5.f, -2.f, 2.f, 0.f, 2.f, 0.05f);
    const Cloud before = Wall(3.f, -0.5f, 0.5f, 0.2f, 1.8f, 0.03f);
    Cloud after = before;
    for (auto& p : after) p.y() += 0.5f;
    const auto previous = Frame(0.0, Concat(before, background), before, {});
    const auto current = Frame(0.4, Concat(after, background), after, {});
    const Cluster box = Range(after);
    const auto votes = Votes(current, {box}, {0}, previous, {});
    const int expected = NaiveDynamicVotes(after, box, previous.dense, 0.45f * 0.4f);
    EXPECT_GT(expected, 300);
    EXPECT_EQ(votes[0].num_dynamic, expected);
    EXPECT_EQ(votes[0].num_static, static_cast<int>(after.size()) - expected);
    EXPECT_LT(votes[0].num_dynamic, 0.8 * static_cast<int>(after.size()));  // by l_dyn^abs
    EXPECT_EQ(votes[0].frame_class, ObjectClass::kDynamic);
}

TEST(MotionClassifier, SmallBoxIsDynamicOnlyWithALowerAbsoluteThreshold) {
    const Cloud before = Wall(3.f, -0.2f, 0.2f, 0.8f, 1.2f, 0.02f);
    Cloud after = before;
    for (auto& p : after) p.y() += 0.25f;  // leading 0.07 m are >= 0.18 m from the old face
    const auto previous = Frame(0.0, before, before, {});
    const auto current = Frame(0.4, after, after, {});
    ClassifierConfig config;
    const auto votes = Votes(current, {Range(after)}, {0}, previous, config);
    EXPECT_EQ(votes[0].num_dynamic, 4 * 21);
    EXPECT_EQ(votes[0].frame_class, ObjectClass::kStatic);
    config.min_dynamic_votes = 80;
    EXPECT_EQ(Votes(current, {Range(after)}, {0}, previous, config)[0].frame_class,
              ObjectClass::kDynamic);
}

TEST(MotionClassifier, AFaceSlidingWithinItsPlaneIsDynamicByItsTracksDisplacement) {
    // The 0.4 m face of the test above, moved 0.25 m along itself: 84 of 441 points find no
    // earlier neighbour, too few for l_dyn, but the track's centroid moved 0.25 m >= l_NN dt.
    const Cloud before = Wall(3.f, -0.2f, 0.2f, 0.8f, 1.2f, 0.02f);
    Cloud after = before;
    for (auto& p : after) p.y() += 0.25f;
    const auto previous = Frame(0.0, before, before, std::vector<int>(before.size(), 4));
    const auto current = Frame(0.4, after, after, {});
    ClassifierConfig config;
    auto votes = Votes(current, {Range(after)}, {4}, previous, config);
    EXPECT_EQ(votes[0].num_dynamic, 4 * 21);
    EXPECT_TRUE(votes[0].displaced);
    EXPECT_EQ(votes[0].frame_class, ObjectClass::kDynamic);
    // Another track's points, or the rule off: the votes alone decide.
    EXPECT_FALSE(Votes(current, {Range(after)}, {5}, previous, config)[0].displaced);
    config.max_unseen_fraction = 0.0;
    votes = Votes(current, {Range(after)}, {4}, previous, config);
    EXPECT_FALSE(votes[0].displaced);
    EXPECT_EQ(votes[0].frame_class, ObjectClass::kStatic);
}

TEST(MotionClassifier, ACentroidMovedByAChangeOfViewIsNoDisplacement) {
    // The face did not move, but a third of it was hidden a frame earlier: its centroid moved
    // 0.13 m (>= l_NN dt), its point count by a third (> max_unseen_fraction). No displacement.
    const Cloud face = Wall(3.f, -0.4f, 0.4f, 0.8f, 1.2f, 0.02f);
    Cloud part;
    for (const auto& p : face)
        if (p.y() > -0.14f) part.push_back(p);
    const auto previous = Frame(0.0, face, part, std::vector<int>(part.size(), 2));
    const auto current = Frame(0.4, face, face, {});
    const auto votes = Votes(current, {Range(face)}, {2}, previous, {});
    EXPECT_FALSE(votes[0].displaced);
    EXPECT_EQ(votes[0].frame_class, ObjectClass::kStatic);
    // A 3 m wall of which 2.6 m were seen earlier (centroid 0.2 m away): a large surface, whose
    // centroid moves with the part in view: no displacement either.
    const Cloud wall = Wall(3.f, -1.5f, 1.5f, 0.8f, 1.2f, 0.05f);
    Cloud left;
    for (const auto& p : wall)
        if (p.y() > -1.1f) left.push_back(p);
    ClassifierConfig loose;
    loose.max_unseen_fraction = 0.5;  // lets the point count pass
    const auto wide = Votes(Frame(0.4, wall, wall, {}), {Range(wall)}, {3},
                            Frame(0.0, wall, left, std::vector<int>(left.size(), 3)), loose);
    EXPECT_FALSE(wide[0].displaced);
}

TEST(MotionClassifier, RadiusUsesTheActualTimeBetweenTheFrames) {
    const Cloud before = Wall(3.f, -0.2f, 0.2f, 0.8f, 1.2f, 0.02f);
    Cloud after = before;
    for (auto& p : after) p.y() += 0.25f;
    const auto previous = Frame(0.0, before, before, {});
    const auto late = Frame(0.8, after, after, {});  // 0.25 m in 0.8 s is below l_NN
    const auto votes = Votes(late, {Range(after)}, {0}, previous, {});
    EXPECT_EQ(votes[0].num_dynamic, 0);
    EXPECT_EQ(votes[0].num_static, static_cast<int>(after.size()));
}

TEST(MotionClassifier, PointsOutsideThePreviousFieldOfViewDoNotVote) {
    // Seen by the previous camera at yaw 0, the wall is inside the image for -1.6 < y <= 1.6.
    const Cloud wall = Wall(3.f, -3.f, 3.f, 0.5f, 1.5f, 0.07f);
    auto previous = Frame(0.0, wall, wall, {});
    const auto current = Frame(0.4, wall, wall, {});
    int outside = 0;
    for (const auto& p : wall) outside += p.y() > 1.6f || p.y() <= -1.6f;
    ASSERT_GT(outside, 0);
    auto votes = Votes(current, {Range(wall)}, {0}, previous, {});
    EXPECT_EQ(votes[0].num_outside_fov, outside);
    EXPECT_EQ(votes[0].num_static, static_cast<int>(wall.size()) - outside);
    // The previous camera looked 90 deg to the left: nothing of the wall was in view.
    previous.T_world_camera = CameraPose(static_cast<float>(EIGEN_PI / 2));
    votes = Votes(current, {Range(wall)}, {0}, previous, {});
    EXPECT_EQ(votes[0].num_outside_fov, static_cast<int>(wall.size()));
    EXPECT_EQ(votes[0].frame_class, ObjectClass::kUncertain);
}

TEST(MotionClassifier, PointsBeyondThePreviousMaxDepthDoNotVote) {
    const Cloud far_wall = Wall(6.f, -1.f, 1.f, 0.5f, 1.5f, 0.05f);
    auto previous = Frame(0.0, far_wall, far_wall, {});
    const auto current = Frame(0.4, far_wall, far_wall, {});
    EXPECT_EQ(Votes(current, {Range(far_wall)}, {0}, previous, {})[0].num_outside_fov,
              static_cast<int>(far_wall.size()));  // max_depth_m 5 < 6
    previous.max_depth_m = 7.0;
    const auto votes = Votes(current, {Range(far_wall)}, {0}, previous, {});
    EXPECT_EQ(votes[0].num_outside_fov, 0);
    EXPECT_EQ(votes[0].num_static, static_cast<int>(far_wall.size()));
}

TEST(MotionClassifier, PointsWithinTheVotingRadiusOfThePreviousMaxDepthDoNotVote) {
    // The wall's points at depth 6 are 0.1 m inside l_d = 6.1: within the voting radius
    // l_NN * dt = 0.18 m of it, their earlier measurement may have been cropped. At l_d = 6.2
    // the 0.18 m ball fits.
    const Cloud wall = Wall(6.f, -0.2f, 0.2f, 0.8f, 1.2f, 0.05f);
    auto previous = Frame(0.0, {}, {}, {});
    previous.dense = {Eigen::Vector3f(1.f, 0.5f, 1.f)};  // off to the side: the wall votes dynamic
    const auto current = Frame(0.4, wall, wall, {});
    previous.max_depth_m = 6.1;
    EXPECT_EQ(Votes(current, {Range(wall)}, {0}, previous, {})[0].num_outside_fov,
              static_cast<int>(wall.size()));
    previous.max_depth_m = 6.2;
    const auto votes = Votes(current, {Range(wall)}, {0}, previous, {});
    EXPECT_EQ(votes[0].num_outside_fov, 0);
    EXPECT_EQ(votes[0].num_dynamic, static_cast<int>(wall.size()));
}

TEST(MotionClassifier, VotingDepthBringsLdNearerByTheDisparityMargin) {
    // f b = 300 px * 0.1 m = 30 px m: l_d = 5 m is 6 px; 0.3 px more is 6.3 px = 4.762 m.
    PinholeCamera camera = TestCamera();
    camera.baseline_m = 0.1;
    ClassifierConfig config;
    config.depth_limit_margin_px = 0.3;
    EXPECT_NEAR(VotingDepth(5.0, camera, config), 30.0 / 6.3, 1e-9);
    EXPECT_NEAR(VotingDepth(2.0, camera, config), 30.0 / 15.3, 1e-9);  // 0.04 m at 2 m
    config.depth_limit_margin_px = 0.0;
    EXPECT_EQ(VotingDepth(5.0, camera, config), 5.0);
    config.depth_limit_margin_px = 0.3;
    EXPECT_EQ(VotingDepth(5.0, TestCamera(), config), 5.0);  // no baseline: the paper's l_d
}

TEST(MotionClassifier, AWallNearLdDoesNotVoteWhereTheEarlierCloudMayMissItByStereoNoise) {
    // The wall at 4.7 m was cropped from the previous h^d (measured beyond l_d = 5 m, say): by
    // the paper's rule (0.18 m ball within l_d) all of it votes dynamic; within the voting depth
    // of 0.3 px (4.76 m) its ball is not, and nothing votes. At 3 m the same margin lets it vote.
    const Cloud wall = Wall(4.7f, -0.2f, 0.2f, 0.8f, 1.2f, 0.05f);
    auto previous = Frame(0.0, {}, {}, {});
    previous.camera.baseline_m = 0.1;
    previous.dense = {Eigen::Vector3f(1.f, 0.5f, 1.f)};  // off to the side
    const auto current = Frame(0.4, wall, wall, {});
    const int n = static_cast<int>(wall.size());
    EXPECT_EQ(Votes(current, {Range(wall)}, {0}, previous, {})[0].num_dynamic, n);
    ClassifierConfig config;
    config.depth_limit_margin_px = 0.3;
    previous.max_depth_m = VotingDepth(5.0, previous.camera, config);
    EXPECT_EQ(Votes(current, {Range(wall)}, {0}, previous, config)[0].num_outside_fov, n);
    const Cloud near_wall = Wall(3.f, -0.2f, 0.2f, 0.8f, 1.2f, 0.05f);
    const auto near = Frame(0.4, near_wall, near_wall, {});
    EXPECT_EQ(Votes(near, {Range(near_wall)}, {0}, previous, config)[0].num_dynamic,
              static_cast<int>(near_wall.size()));
}

/// Previous frame: a pillar (track 7) at x = 2 hides the area behind it, and the background at
/// x = 6 is seen beside it (|y| > 1.5). Current frame: the pillar, and a person (track 3) at
/// x = 4 right behind it.
struct PillarScene {
    Cloud pillar = Wall(2.f, -0.5f, 0.5f, 0.3f, 1.7f, 0.01f);
    Cloud person = Wall(4.f, -0.3f, 0.3f, 0.3f, 1.7f, 0.02f);
    Cloud background =
        Concat(Wall(6.f, -3.f, -1.55f, 0.f, 2.f, 0.05f), Wall(6.f, 1.55f, 3.f, 0.f, 2.f, 0.05f));
    ClassifierFrame previous =
        Frame(0.0, Concat(pillar, background), pillar, std::vector<int>(pillar.size(), 7));
    ClassifierFrame current =
        Frame(0.4, Concat(Concat(pillar, person), background), Concat(pillar, person), {});
    std::vector<Cluster> clusters = {Range(current.filtered, 0, int(pillar.size())),
                                     Range(current.filtered, int(pillar.size()))};
};

TEST(MotionClassifier, ClusterEmergingFromBehindAnotherTrackIsExcluded) {
    PillarScene s;
    ClassifierConfig config;
    config.occlusion_samples = 1 << 30;  // the whole dense cloud as depth map
    auto votes = Votes(s.current, s.clusters, {7, 3}, s.previous, config);
    EXPECT_EQ(votes[0].num_static, static_cast<int>(s.pillar.size()));
    EXPECT_EQ(votes[0].num_occluded, 0);
    EXPECT_EQ(votes[1].num_occluded, static_cast<int>(s.person.size()));
    EXPECT_EQ(votes[1].frame_class, ObjectClass::kUncertain);
    // The paper's sample of 6000 points still excludes nearly all of it.
    votes = Votes(s.current, s.clusters, {7, 3}, s.previous, {});
    EXPECT_GT(votes[1].num_occluded, 0.9 * static_cast<double>(s.person.size()));
    // Without the occlusion test the unseen person would vote dynamic.
    config.occlusion_samples = 0;
    votes = Votes(s.current, s.clusters, {7, 3}, s.previous, config);
    EXPECT_EQ(votes[1].num_dynamic, static_cast<int>(s.person.size()));
}

TEST(MotionClassifier, OccluderWithoutTrackCountsAsAnotherObject) {
    PillarScene s;
    s.previous.point_track_ids.assign(s.pillar.size(), -1);
    ClassifierConfig config;
    config.occlusion_samples = 1 << 30;
    const auto votes = Votes(s.current, s.clusters, {-1, 3}, s.previous, config);
    EXPECT_EQ(votes[1].num_occluded, static_cast<int>(s.person.size()));
}

TEST(MotionClassifier, PersonWalkingAwayIsNotExcludedBySelfOcclusion) {
    // Track 3 walks straight away from the camera: 0.5 m in 0.4 s, its old points in front.
    const Cloud before = Wall(3.f, -0.25f, 0.25f, 0.2f, 1.8f, 0.02f);
    Cloud after = before;
    for (auto& p : after) p.x() += 0.5f;
    auto previous = Frame(0.0, before, before, std::vector<int>(before.size(), 3));
    const auto current = Frame(0.4, after, after, {});
    ClassifierConfig config;
    config.occlusion_samples = 1 << 30;
    auto votes = Votes(current, {Range(after)}, {3}, previous, config);
    EXPECT_EQ(votes[0].num_occluded, 0);
    EXPECT_EQ(votes[0].num_dynamic, static_cast<int>(after.size()));
    EXPECT_EQ(votes[0].frame_class, ObjectClass::kDynamic);
    // Had those front points belonged to another track, they would have hidden the person.
    previous.point_track_ids.assign(before.size(), 9);
    votes = Votes(current, {Range(after)}, {3}, previous, config);
    EXPECT_EQ(votes[0].num_occluded, static_cast<int>(after.size()));
}

/// Random blobs in front of the camera, moved by a random shift between the frames.
std::pair<ClassifierFrame, ClassifierFrame> RandomScene(unsigned seed, std::vector<Cluster>* out) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    Cloud before, after;
    std::vector<int> ids;
    for (int k = 0; k < 6; ++k) {  // all inside the field of view and l_d
        const Eigen::Vector3f c(3.5f + 0.5f * u(rng), 0.5f * u(rng), 1.f + 0.3f * u(rng));
        const Eigen::Vector3f shift(0.3f * u(rng), 0.3f * u(rng), 0.f);
        const Cloud b = test::MakeBlob(c, 300, 0.15f, seed * 10 + unsigned(k));
        const Cloud a = Jitter(b, 0.02f, seed * 20 + unsigned(k));
        out->push_back(Range(Concat(after, a), int(after.size())));
        before = Concat(before, b);
        for (const auto& p : a) after.push_back(p + shift);
        ids.insert(ids.end(), b.size(), k);
    }
    return {Frame(0.0, before, before, ids), Frame(0.4, after, after, {})};
}

TEST(MotionClassifier, VotesMatchNaiveNearestNeighbourReference) {
    ClassifierConfig config;
    config.occlusion_samples = 0;
    for (unsigned seed = 1; seed <= 3; ++seed) {
        std::vector<Cluster> clusters;
        const auto [previous, current] = RandomScene(seed, &clusters);
        const std::vector<int> ids = {0, 1, 2, 3, 4, 5};
        const auto votes = Votes(current, clusters, ids, previous, config);
        for (size_t k = 0; k < clusters.size(); ++k) {
            const int naive =
                NaiveDynamicVotes(current.filtered, clusters[k], previous.dense, 0.18f);
            EXPECT_EQ(votes[k].num_dynamic, naive) << "seed " << seed << " cluster " << k;
            EXPECT_EQ(votes[k].num_static + votes[k].num_dynamic,
                      static_cast<int>(clusters[k].indices.size()));
        }
    }
}

TEST(MotionClassifier, SameInputsGiveTheSameVotes) {
    std::vector<Cluster> clusters;
    const auto [previous, current] = RandomScene(5, &clusters);
    const std::vector<int> ids = {0, 1, 9, 3, 9, 5};
    const auto a = Votes(current, clusters, ids, previous, {});
    const ClassifierFrame previous_copy = previous;
    const auto b = Votes(current, clusters, ids, previous_copy, {});
    int occluded = 0;
    for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].num_static, b[k].num_static);
        EXPECT_EQ(a[k].num_dynamic, b[k].num_dynamic);
        EXPECT_EQ(a[k].num_occluded, b[k].num_occluded);
        EXPECT_EQ(a[k].num_outside_fov, b[k].num_outside_fov);
        occluded += a[k].num_occluded;
    }
    EXPECT_GT(occluded, 0);  // the occlusion sample is exercised
}

TEST(MotionClassifier, FramesThatCannotBeComparedGiveNoVotes) {
    const Cloud wall = Wall(3.f, -1.f, 1.f, 0.5f, 1.5f, 0.05f);
    const auto previous = Frame(0.4, wall, wall, {});
    const auto same_time = Frame(0.4, wall, wall, {});
    auto votes = Votes(same_time, {Range(wall)}, {0}, previous, {});
    EXPECT_EQ(votes[0].num_static + votes[0].num_dynamic + votes[0].num_outside_fov, 0);
    EXPECT_EQ(votes[0].frame_class, ObjectClass::kUncertain);
    const auto empty = Frame(0.0, {}, {}, {});
    votes = Votes(Frame(0.4, wall, wall, {}), {Range(wall)}, {0}, empty, {});
    EXPECT_EQ(votes[0].num_dynamic, 0);
    EXPECT_EQ(votes[0].frame_class, ObjectClass::kUncertain);
}

}  // namespace
}  // namespace dynobs
