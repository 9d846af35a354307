#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "dynobs/eval/clear_mot.hpp"

namespace dynobs {
namespace {

using Points = std::vector<MotPoint>;

ClearMotResult Eval(const Points& gt, const Points& hyp, double max_distance_m = 1.0) {
    ClearMotConfig config;
    config.max_distance_m = max_distance_m;
    return EvaluateGroundPlane(gt, hyp, config);
}

/// Brute force over all injective assignments: the smallest total cost of min(rows, cols) pairs.
double BruteForceMinimum(const std::vector<std::vector<double>>& cost) {
    const size_t rows = cost.size(), cols = cost[0].size();
    std::vector<size_t> order(std::max(rows, cols));
    std::iota(order.begin(), order.end(), 0);
    double best = std::numeric_limits<double>::infinity();
    do {
        double total = 0.0;
        for (size_t k = 0; k < std::min(rows, cols); ++k)
            total += rows <= cols ? cost[k][order[k]] : cost[order[k]][k];
        best = std::min(best, total);
    } while (std::next_permutation(order.begin(), order.end()));
    return best;
}

TEST(ClearMot, DefaultsAreTheDocumentedThresholdsAndValid) {
    const ClearMotConfig c;
    EXPECT_DOUBLE_EQ(c.max_distance_m, 0.4);
    EXPECT_DOUBLE_EQ(c.min_iou, 0.5);
    EXPECT_EQ(Validate(c), "");
}

TEST(ClearMot, ValidateRejectsBadThresholds) {
    for (const double v : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        ClearMotConfig c;
        c.max_distance_m = v;
        EXPECT_NE(Validate(c).find("max_distance_m"), std::string::npos) << v;
    }
    for (const double v : {0.0, -0.1, 1.5, std::nan("")}) {
        ClearMotConfig c;
        c.min_iou = v;
        EXPECT_NE(Validate(c).find("min_iou"), std::string::npos) << v;
    }
}

TEST(ClearMot, PerfectTrackingHasMotaOneAndMotpZero) {
    const Points gt = {{1, 1, 0, 0}, {1, 2, 5, 5}, {2, 1, 0.1, 0}, {2, 2, 5, 5.1}};
    const ClearMotResult r = Eval(gt, {{1, 7, 0, 0}, {1, 8, 5, 5}, {2, 7, 0.1, 0}, {2, 8, 5, 5.1}});
    EXPECT_EQ(r.num_matches, 4);
    EXPECT_EQ(r.num_frames, 2);
    EXPECT_EQ(r.num_objects, 2);
    EXPECT_EQ(r.mostly_tracked, 2);
    EXPECT_DOUBLE_EQ(*r.mota, 1.0);
    EXPECT_DOUBLE_EQ(*r.motp, 0.0);
}

TEST(ClearMot, CorrespondenceIsKeptAcrossAMissedFrame) {
    // Frame 2 misses object 1 (hypothesis 10 is 5 m away). In frame 3, hypothesis 11 is closer
    // than 10, but 10 is within the threshold and was the last match, so it is kept.
    const Points gt = {{1, 1, 0, 0}, {2, 1, 0, 0}, {3, 1, 0, 0}};
    const Points hyp = {{1, 10, 0, 0}, {2, 10, 5, 0}, {3, 10, 0.6, 0}, {3, 11, 0.1, 0}};
    const ClearMotResult r = Eval(gt, hyp);
    EXPECT_EQ(r.num_matches, 2);
    EXPECT_EQ(r.num_misses, 1);
    EXPECT_EQ(r.num_false_positives, 2);
    EXPECT_EQ(r.num_switches, 0);
    EXPECT_NEAR(*r.motp, 0.3, 1e-12);    // (0 + 0.6) / 2
    EXPECT_NEAR(*r.mota, 0.0, 1e-12);    // 1 - (1 + 2 + 0) / 3
    EXPECT_EQ(r.num_fragmentations, 1);  // matched, missed, matched
    EXPECT_EQ(r.partially_tracked, 1);   // 2 of 3 frames
    // The pairs themselves: the kept one in frame 3, not the frame's closest.
    ASSERT_EQ(r.matches.size(), 2u);
    EXPECT_EQ(r.matches[0].frame, 1);
    EXPECT_EQ(r.matches[1].frame, 3);
    EXPECT_EQ(r.matches[1].gt_id, 1);
    EXPECT_EQ(r.matches[1].hyp_id, 10);
}

TEST(ClearMot, NewHypothesisAfterAMissIsASwitch) {
    const Points gt = {{1, 1, 0, 0}, {2, 1, 0, 0}, {3, 1, 0, 0}};
    const ClearMotResult r = Eval(gt, {{1, 10, 0, 0}, {3, 11, 0.2, 0}});
    EXPECT_EQ(r.num_matches, 2);
    EXPECT_EQ(r.num_misses, 1);
    EXPECT_EQ(r.num_switches, 1);
    EXPECT_NEAR(*r.mota, 1.0 / 3.0, 1e-12);  // 1 - (1 + 0 + 1) / 3
    EXPECT_NEAR(*r.mismatch_rate, 1.0 / 3.0, 1e-12);
}

TEST(ClearMot, NewHypothesisAfterTheObjectWasAbsentIsASwitch) {
    // Object 1 is absent from frames 2 and 3 (object 2 keeps those frames in the sequence).
    Points gt = {{1, 1, 0, 0}, {4, 1, 0, 0}};
    Points hyp = {{1, 10, 0, 0}, {4, 11, 0, 0}};
    for (int f = 1; f <= 4; ++f) {
        gt.push_back({f, 2, 9, 9});
        hyp.push_back({f, 20, 9, 9});
    }
    const ClearMotResult r = Eval(gt, hyp);
    EXPECT_EQ(r.num_frames, 4);
    EXPECT_EQ(r.num_matches, 6);
    EXPECT_EQ(r.num_switches, 1);
    EXPECT_EQ(r.num_fragmentations, 0);  // absence is no interruption of the matching
    hyp[1].id = 10;                      // the old hypothesis returns with the object
    EXPECT_EQ(Eval(gt, hyp).num_switches, 0);
}

TEST(ClearMot, HypothesisRememberedByTwoObjectsStaysWithItsLastObject) {
    // h1 tracks A in frame 1 and B in frame 2; in frame 3 both are near h1: B keeps it, and A
    // taking h2 is a switch from A's last-known h1.
    const Points gt = {{1, 1, 0, 0}, {2, 2, 0.5, 0}, {3, 1, 0, 0}, {3, 2, 0.6, 0}};
    const Points hyp = {{1, 1, 0, 0}, {2, 1, 0.5, 0}, {3, 1, 0.3, 0}, {3, 2, 0, 0.5}};
    const ClearMotResult r = Eval(gt, hyp);
    EXPECT_EQ(r.num_matches, 4);
    EXPECT_EQ(r.num_switches, 1);
    EXPECT_NEAR(r.total_cost, 0.3 + 0.5, 1e-12);
}

TEST(ClearMot, AssignmentMaximisesMatchesWhereGreedyWouldLoseOne) {
    // Greedy nearest pairing takes (o1, h1) at 0.5 first and leaves o2 and h2 2.1 m apart.
    const ClearMotResult r =
        Eval({{1, 1, 0, 0}, {1, 2, 1.3, 0}}, {{1, 1, 0.5, 0}, {1, 2, -0.8, 0}});
    EXPECT_EQ(r.num_matches, 2);
    EXPECT_EQ(r.num_misses, 0);
    EXPECT_EQ(r.num_false_positives, 0);
    EXPECT_NEAR(*r.motp, 0.8, 1e-12);
}

TEST(ClearMot, AssignmentMinimisesTheSummedDistanceWhereGreedyWouldNot) {
    // Greedy: (o1, h1) 0.2 then (o2, h2) 0.9, sum 1.1. Optimal: (o1, h2) 0.3 + (o2, h1) 0.4.
    const ClearMotResult r =
        Eval({{1, 1, 0, 0}, {1, 2, 0.6, 0}}, {{1, 1, 0.2, 0}, {1, 2, -0.3, 0}});
    EXPECT_EQ(r.num_matches, 2);
    EXPECT_NEAR(r.total_cost, 0.7, 1e-12);
    EXPECT_NEAR(*r.motp, 0.35, 1e-12);
}

TEST(ClearMot, PairExactlyAtTheThresholdMatches) {
    EXPECT_EQ(Eval({{1, 1, 0, 0}}, {{1, 1, 0, 0.25}}, 0.25).num_matches, 1);
    EXPECT_EQ(Eval({{1, 1, 3, 0}}, {{1, 1, 0, 4}}, 5.0).num_matches, 1);
    // 1.1 - 0.7 is 0.40000000000000013 in doubles: still "at" a threshold of 0.4.
    EXPECT_EQ(Eval({{1, 1, 0.7, 0}}, {{1, 1, 1.1, 0}}, 0.4).num_matches, 1);
    const ClearMotResult beyond = Eval({{1, 1, 0, 0}}, {{1, 1, 0.4001, 0}}, 0.4);
    EXPECT_EQ(beyond.num_matches, 0);
    EXPECT_EQ(beyond.num_misses, 1);
    EXPECT_EQ(beyond.num_false_positives, 1);
}

TEST(ClearMot, FramesWithOnlyGroundTruthOrOnlyHypothesesCount) {
    // Frame 2 holds only a hypothesis, frame 5 only ground truth; frames 3 and 4 exist in neither.
    const ClearMotResult r = Eval({{1, 1, 0, 0}, {5, 1, 0, 0}}, {{1, 7, 0, 0}, {2, 7, 0, 0}});
    EXPECT_EQ(r.num_frames, 3);
    EXPECT_EQ(r.num_gt, 2);
    EXPECT_EQ(r.num_matches, 1);
    EXPECT_EQ(r.num_misses, 1);
    EXPECT_EQ(r.num_false_positives, 1);
    EXPECT_NEAR(*r.mota, 0.0, 1e-12);  // 1 - (1 + 1) / 2
}

TEST(ClearMot, NoGroundTruthLeavesMotaAndRatesUndefined) {
    const ClearMotResult r = Eval({}, {{1, 7, 0, 0}, {2, 7, 0, 0}});
    EXPECT_EQ(r.num_gt, 0);
    EXPECT_EQ(r.num_objects, 0);
    EXPECT_EQ(r.num_frames, 2);
    EXPECT_EQ(r.num_false_positives, 2);
    EXPECT_FALSE(r.mota || r.motp || r.fn_rate || r.fp_rate || r.mismatch_rate);
    const ClearMotResult empty = Eval({}, {});
    EXPECT_EQ(empty.num_frames, 0);
    EXPECT_EQ(empty.num_false_positives, 0);
    EXPECT_FALSE(empty.mota || empty.motp);
}

TEST(ClearMot, NoHypothesesAreAllMisses) {
    const ClearMotResult r = Eval({{1, 1, 0, 0}, {1, 2, 3, 0}, {2, 1, 0, 0}}, {});
    EXPECT_EQ(r.num_misses, 3);
    EXPECT_EQ(r.num_matches, 0);
    EXPECT_DOUBLE_EQ(*r.mota, 0.0);
    EXPECT_DOUBLE_EQ(*r.fn_rate, 1.0);
    EXPECT_DOUBLE_EQ(*r.fp_rate, 0.0);
    EXPECT_FALSE(r.motp);
    EXPECT_EQ(r.mostly_lost, 2);
}

TEST(ClearMot, CountsMostlyTrackedPartiallyTrackedMostlyLostAndFragmentations) {
    // Five frames; 'x' = matched. A xxxx. (4/5 = 80 %: MT, no fragmentation), B ..x.. (20 %:
    // ML, none), C x.x.. (40 %: PT, 1), D x.x.x (60 %: PT, 2).
    const char* patterns[] = {"xxxx.", "..x..", "x.x..", "x.x.x"};
    Points gt, hyp;
    for (int k = 0; k < 4; ++k)
        for (int f = 0; f < 5; ++f) {
            gt.push_back({f, k, 10.0 * k, 0});
            if (patterns[k][f] == 'x') hyp.push_back({f, 100 + k, 10.0 * k, 0.1});
        }
    const ClearMotResult r = Eval(gt, hyp);
    EXPECT_EQ(r.mostly_tracked, 1);
    EXPECT_EQ(r.partially_tracked, 2);
    EXPECT_EQ(r.mostly_lost, 1);
    EXPECT_EQ(r.num_fragmentations, 3);
    EXPECT_EQ(r.num_switches, 0);
    EXPECT_EQ(r.num_matches, 10);
}

TEST(ClearMot, IouOfSimpleBoxes) {
    const MotBox a{1, 1, 0, 0, 10, 10};
    EXPECT_DOUBLE_EQ(Iou(a, a), 1.0);
    EXPECT_DOUBLE_EQ(Iou(a, {1, 2, 0, 0, 10, 5}), 0.5);
    EXPECT_DOUBLE_EQ(Iou(a, {1, 2, 5, 0, 10, 10}), 1.0 / 3.0);
    EXPECT_DOUBLE_EQ(Iou(a, {1, 2, 10, 0, 10, 10}), 0.0);  // touching edges
    EXPECT_DOUBLE_EQ(Iou(a, {1, 2, 50, 50, 1, 1}), 0.0);
}

TEST(ClearMot, BoxModeMatchesAtIouAtLeastTheThresholdAndReportsOneMinusIou) {
    // Frame 1: identical boxes (cost 0) and a half-height box (IoU 0.5, cost 0.5, matches).
    // Frame 2: a box shifted by half its width (IoU 1/3): a miss and a false positive.
    const std::vector<MotBox> gt = {
        {1, 1, 0, 0, 10, 10}, {1, 2, 100, 100, 20, 20}, {2, 1, 0, 0, 10, 10}};
    const std::vector<MotBox> hyp = {
        {1, 7, 0, 0, 10, 10}, {1, 8, 100, 100, 20, 10}, {2, 7, 5, 0, 10, 10}};
    const ClearMotResult r = EvaluateBoxes(gt, hyp, ClearMotConfig{});
    EXPECT_EQ(r.num_matches, 2);
    EXPECT_EQ(r.num_misses, 1);
    EXPECT_EQ(r.num_false_positives, 1);
    EXPECT_NEAR(*r.motp, 0.25, 1e-12);
    EXPECT_NEAR(*r.mota, 1.0 / 3.0, 1e-12);
    ClearMotConfig loose;
    loose.min_iou = 0.3;
    const ClearMotResult l = EvaluateBoxes(gt, hyp, loose);
    EXPECT_EQ(l.num_matches, 3);
    EXPECT_NEAR(*l.motp, (0.0 + 0.5 + 2.0 / 3.0) / 3.0, 1e-12);
}

TEST(ClearMot, BoxModeAssignmentPrefersMoreMatchesOverHigherIou) {
    // g1 overlaps h1 best (IoU 0.9) but h1 is also g2's only match; g1 can take h2 (IoU 0.6).
    const std::vector<MotBox> gt = {{1, 1, 0, 0, 10, 10}, {1, 2, 1.5, 0, 10, 10}};
    const std::vector<MotBox> hyp = {{1, 1, 0.5, 0, 10, 10}, {1, 2, -2.5, 0, 10, 10}};
    const ClearMotResult r = EvaluateBoxes(gt, hyp, ClearMotConfig{});
    EXPECT_EQ(r.num_matches, 2);
    EXPECT_EQ(r.num_misses, 0);
}

TEST(ClearMot, AssignmentEqualsBruteForceOnRandomMatrices) {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> size(1, 6), small(0, 3);
    std::uniform_real_distribution<double> real(0.0, 10.0);
    for (int trial = 0; trial < 400; ++trial) {
        const auto rows = static_cast<size_t>(size(rng)), cols = static_cast<size_t>(size(rng));
        std::vector<std::vector<double>> cost(rows, std::vector<double>(cols));
        for (auto& row : cost)  // every other trial has small integers, hence many ties
            for (double& c : row) c = trial % 2 ? real(rng) : small(rng);
        const std::vector<int> col_of_row = SolveAssignment(cost);
        ASSERT_EQ(col_of_row.size(), rows);
        std::vector<bool> used(cols, false);
        double total = 0.0;
        size_t pairs = 0;
        for (size_t r = 0; r < rows; ++r) {
            if (col_of_row[r] < 0) continue;
            const auto c = static_cast<size_t>(col_of_row[r]);
            ASSERT_LT(c, cols);
            ASSERT_FALSE(used[c]) << "column used twice, trial " << trial;
            used[c] = true;
            total += cost[r][c];
            ++pairs;
        }
        EXPECT_EQ(pairs, std::min(rows, cols)) << trial;
        EXPECT_NEAR(total, BruteForceMinimum(cost), 1e-9) << trial;
    }
}

TEST(ClearMot, AssignmentOfEmptyMatrices) {
    EXPECT_TRUE(SolveAssignment({}).empty());
    EXPECT_EQ(SolveAssignment({{}, {}}), (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace dynobs
