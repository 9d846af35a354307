#include <gtest/gtest.h>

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
    EXPECT_EQ(Validate(c), "");
    GtSelectionConfig bad;
    bad.min_visible_fraction = 1.5;
    EXPECT_NE(Validate(bad), "");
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

TEST(RunMetrics, MatchPerFrameIsExactNotGreedy) {
    // Greedy would pair gt 1 with hyp 10 (0.1 m) and leave gt 2 unmatched; the exact assignment
    // pairs 1-11 and 2-10 (two matches).
    const std::vector<MotPoint> gt{{0, 1, 0.0, 0.0}, {0, 2, 0.45, 0.0}};
    const std::vector<MotPoint> hyp{{0, 10, 0.1, 0.0}, {0, 11, -0.25, 0.0}, {1, 12, 0.0, 0.0}};
    const std::vector<MotMatch> m = MatchPerFrame(gt, hyp, ClearMotConfig{});
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0].hyp_id, 11);
    EXPECT_EQ(m[1].hyp_id, 10);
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
