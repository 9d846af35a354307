#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dynobs/eval/run_metrics.hpp"

using namespace dynobs;

namespace {

/// An agent row; the camera of the tests sits at the origin looking along world +x.
GtAgentRow Agent(int frame, int id, double x, double visible, bool in_fov) {
    GtAgentRow r;
    r.frame = frame;
    r.id = id;
    r.position = {x, 0.0, 0.0};
    r.velocity = {1.0, 0.0};
    r.visible_fraction = visible;
    r.in_fov = in_fov;
    return r;
}

/// T_world_camera with camera z = world x.
Eigen::Isometry3d ForwardCamera() {
    Eigen::Matrix3d R;
    R << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // columns: camera x, y, z in the world
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    return T;
}

}  // namespace

TEST(RunMetrics, DefaultsAreDocumented) {
    const GtSelectionConfig c;
    EXPECT_DOUBLE_EQ(c.max_depth_m, 5.0);
    EXPECT_DOUBLE_EQ(c.min_visible_fraction, 0.5);
    EXPECT_DOUBLE_EQ(c.min_speed_mps, 0.2);
    EXPECT_EQ(Validate(c), "");
    GtSelectionConfig bad;
    bad.min_visible_fraction = 1.5;
    EXPECT_NE(Validate(bad), "");
}

TEST(RunMetrics, ANegativeOrNanMinSpeedIsAnErrorNamingTheField) {
    for (const double speed : {-0.1, std::nan("")}) {
        GtSelectionConfig bad;
        bad.min_speed_mps = speed;
        EXPECT_NE(Validate(bad).find("min_speed_mps"), std::string::npos) << speed;
    }
    GtSelectionConfig zero;
    zero.min_speed_mps = 0.0;  // every agent that moves at all
    EXPECT_EQ(Validate(zero), "");
}

TEST(RunMetrics, SelectionCountsEachExclusionUnderItsFirstReason) {
    const std::vector<GtAgentRow> rows{
        Agent(0, 1, 3.0, 1.0, true),   // counted
        Agent(0, 2, 5.0, 0.5, true),   // counted: both limits inclusive
        Agent(0, 3, 3.0, 1.0, false),  // out of FOV
        Agent(0, 4, 6.0, 0.1, true),   // too far (before occluded)
        Agent(0, 5, -2.0, 1.0, true),  // behind the camera: too far
        Agent(0, 6, 3.0, 0.4, true),   // occluded
        Agent(1, 1, 3.0, 1.0, true)};  // no pose for frame 1
    const GtSelection s = SelectGroundTruth(rows, {{0, ForwardCamera()}}, GtSelectionConfig{});
    EXPECT_EQ(s.num_rows, 7);
    ASSERT_EQ(s.points.size(), 2u);
    EXPECT_EQ(s.points[1].id, 2);
    EXPECT_EQ(s.out_of_fov, 1);
    EXPECT_EQ(s.too_far, 2);
    EXPECT_EQ(s.occluded, 1);
    EXPECT_EQ(s.no_pose, 1);
}

TEST(RunMetrics, ExcludedPositionsAreKeptForTheDontCareRule) {
    const std::vector<GtAgentRow> rows{Agent(0, 1, 3.0, 1.0, true), Agent(0, 3, 3.0, 1.0, false)};
    const GtSelection s = SelectGroundTruth(rows, {{0, ForwardCamera()}}, GtSelectionConfig{});
    ASSERT_EQ(s.excluded.size(), 1u);
    EXPECT_EQ(s.excluded[0].id, 3);
}

TEST(RunMetrics, HypothesisNearOnlyAnExcludedPositionIsIgnored) {
    GtSelection s;
    s.points = {{0, 1, 0.0, 0.0}};
    s.excluded = {{0, 2, 3.0, 0.0}, {1, 2, 3.0, 0.0}};
    const std::vector<MotPoint> hyp{
        {0, 10, 0.1, 0.0},   // near the counted object: scored
        {0, 11, 3.2, 0.0},   // near the excluded one only: ignored
        {0, 12, 3.0, 0.4},   // exactly at the threshold of the excluded one: ignored
        {0, 13, 6.0, 0.0},   // near nothing: scored (a false positive)
        {1, 14, 0.1, 0.0},   // frame 1 has no counted object there: scored
        {1, 15, 3.0, 0.41}};  // just beyond the threshold: scored
    const ScoredHypotheses h = DropDontCare(hyp, s, 0.4);
    EXPECT_EQ(h.num_ignored, 2);
    std::vector<int> ids;
    for (const MotPoint& p : h.scored) ids.push_back(p.id);
    EXPECT_EQ(ids, (std::vector<int>{10, 13, 14, 15}));
    // Near both a counted and an excluded position: scored (it may be the counted one's match).
    s.excluded = {{0, 2, 0.3, 0.0}};
    EXPECT_EQ(DropDontCare({{0, 10, 0.15, 0.0}}, s, 0.4).num_ignored, 0);
}

namespace {

/// Agent 1 at 3 m ahead, 10 frames per second: it stands (frames 0-4), walks at 1 m/s (5-9) and
/// stands again (10-19); agent 2 walks throughout. The rows come in reverse order, as nothing
/// requires them sorted.
std::vector<GtAgentRow> StandWalkStand() {
    std::vector<GtAgentRow> rows;
    for (int f = 19; f >= 0; --f) {
        GtAgentRow a = Agent(f, 1, 3.0, 1.0, true);
        a.time_s = 0.1 * f;
        a.velocity = f >= 5 && f <= 9 ? Eigen::Vector2d(0.0, 1.0) : Eigen::Vector2d::Zero();
        GtAgentRow b = Agent(f, 2, 4.0, 1.0, true);
        b.time_s = a.time_s;
        rows.push_back(a);
        rows.push_back(b);
    }
    return rows;
}

std::map<int, Eigen::Isometry3d> ForwardCameraEveryFrame(int num_frames) {
    std::map<int, Eigen::Isometry3d> poses;
    for (int f = 0; f < num_frames; ++f) poses[f] = ForwardCamera();
    return poses;
}

/// The frames at which agent `id` is among the counted points.
std::vector<int> CountedFrames(const GtSelection& s, int id) {
    std::vector<int> frames;
    for (const MotPoint& p : s.points)
        if (p.id == id) frames.push_back(p.frame);
    std::sort(frames.begin(), frames.end());
    return frames;
}

}  // namespace

TEST(RunMetrics, AnAgentCountsWhileItMovesAndForTauAfter) {
    const std::vector<GtAgentRow> rows = StandWalkStand();
    const GtSelection s = SelectMovingGroundTruth(rows, ForwardCameraEveryFrame(20),
                                                  GtSelectionConfig{}, 0.4);
    // Not before it first walks; frames 10-13 are within 0.4 s of frame 9 (13 at exactly tau).
    EXPECT_EQ(CountedFrames(s, 1), (std::vector<int>{5, 6, 7, 8, 9, 10, 11, 12, 13}));
    EXPECT_EQ(CountedFrames(s, 2).size(), 20u);  // its walking does not hold agent 1
    EXPECT_EQ(s.standing, 5 + 6);
    EXPECT_EQ(s.excluded.size(), 11u);
    EXPECT_EQ(s.num_rows, 40);
    // Without the hold only the walking frames count; all agents is every frame.
    EXPECT_EQ(CountedFrames(SelectMovingGroundTruth(rows, ForwardCameraEveryFrame(20),
                                                    GtSelectionConfig{}, 0.0),
                            1),
              (std::vector<int>{5, 6, 7, 8, 9}));
    const GtSelection all = SelectGroundTruth(rows, ForwardCameraEveryFrame(20), {});
    EXPECT_EQ(CountedFrames(all, 1).size(), 20u);
    EXPECT_EQ(all.standing, 0);
}

TEST(RunMetrics, ASpeedAtTheMinimumStandsAndOtherReasonsComeFirst) {
    std::vector<GtAgentRow> rows{Agent(0, 1, 3.0, 1.0, true), Agent(0, 2, 3.0, 1.0, false),
                                 Agent(0, 3, 3.0, 1.0, true)};
    for (GtAgentRow& r : rows) r.velocity = {0.0, 0.0};
    rows[0].velocity = {0.12, 0.16};  // |v| = 0.2: not above the minimum
    rows[2].velocity = {0.0, -0.21};
    const GtSelection s = SelectMovingGroundTruth(rows, {{0, ForwardCamera()}}, {}, 0.4);
    EXPECT_EQ(CountedFrames(s, 3), (std::vector<int>{0}));
    EXPECT_EQ(s.standing, 1);    // agent 1
    EXPECT_EQ(s.out_of_fov, 1);  // agent 2 stands too, but is counted under its first reason
}

TEST(RunMetrics, HypothesesOnAStandingAgentAreIgnoredNotFalsePositives) {
    const std::vector<GtAgentRow> rows = StandWalkStand();
    std::vector<TrackRow> tracks;
    for (int f = 0; f < 20; ++f) {  // one dynamic track on agent 1 in every frame
        TrackRow t;
        t.frame = f;
        t.track_id = 7;
        t.object_class = "dynamic";
        t.position = {3.1, 0.0, 0.0};
        tracks.push_back(t);
    }
    const auto poses = ForwardCameraEveryFrame(20);
    const SelectionScore moving = ScoreSelection(
        SelectMovingGroundTruth(rows, poses, GtSelectionConfig{}, 0.4), rows, tracks, {});
    EXPECT_EQ(moving.ignored_hypotheses, 11);  // the 11 standing frames of agent 1
    EXPECT_EQ(moving.mot.num_false_positives, 0);
    EXPECT_EQ(moving.mot.num_matches, 9);
    EXPECT_EQ(moving.mot.num_misses, 20);  // agent 2, never tracked
    EXPECT_EQ(moving.mot.num_gt, 29);
    EXPECT_EQ(moving.velocity.num_matches, 9);
    const SelectionScore all =
        ScoreSelection(SelectGroundTruth(rows, poses, GtSelectionConfig{}), rows, tracks, {});
    EXPECT_EQ(all.ignored_hypotheses, 0);
    EXPECT_EQ(all.mot.num_matches, 20);
    EXPECT_EQ(all.mot.num_gt, 40);
}

TEST(RunMetrics, OnlyMovingTracksAreHypotheses) {
    std::vector<TrackRow> tracks(4);
    const char* classes[] = {"static", "dynamic", "uncertain", "person"};
    for (int i = 0; i < 4; ++i) {
        tracks[static_cast<size_t>(i)].track_id = i;
        tracks[static_cast<size_t>(i)].object_class = classes[i];
    }
    const std::vector<MotPoint> h = MovingTracks(tracks);
    ASSERT_EQ(h.size(), 2u);
    EXPECT_EQ(h[0].id, 1);
    EXPECT_EQ(h[1].id, 3);
}

TEST(RunMetrics, VelocityRmseOverMatches) {
    std::vector<GtAgentRow> gt{Agent(0, 1, 1.0, 1.0, true), Agent(1, 1, 1.0, 1.0, true)};
    std::vector<TrackRow> tracks(2);
    tracks[0].frame = 0, tracks[0].track_id = 5, tracks[0].velocity = {1.0, 0.3};  // error 0.3
    tracks[1].frame = 1, tracks[1].track_id = 5, tracks[1].velocity = {1.4, 0.0};  // error 0.4
    const VelocityError e = VelocityRmse({{0, 1, 5}, {1, 1, 5}, {2, 1, 5}}, gt, tracks);
    EXPECT_EQ(e.num_matches, 2);  // frame 2 has no rows
    ASSERT_TRUE(e.rmse_mps);
    EXPECT_NEAR(*e.rmse_mps, std::sqrt((0.09 + 0.16) / 2.0), 1e-12);
    EXPECT_FALSE(VelocityRmse({}, gt, tracks).rmse_mps);
}
