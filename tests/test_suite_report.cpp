/// The suite report's totals are computed from summed counts, not as means of rates; the
/// bench's disparity shared by the variants of a scenario.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <sstream>

#include "dynobs/report/suite_bench.hpp"
#include "dynobs/report/suite_markdown.hpp"

namespace dynobs {
namespace {

/// One selection's scores with the given CLEAR MOT counts and velocity matches, its rates as
/// EvaluateGroundPlane defines them.
SelectionScore Score(int gt, int matches, int fp, int switches, double distance_m,
                     int velocity_matches, double velocity_rmse, int standing = 0) {
    SelectionScore score;
    ClearMotResult& m = score.mot;
    m.num_gt = gt;
    m.num_matches = matches;
    m.num_misses = gt - matches;
    m.num_false_positives = fp;
    m.num_switches = switches;
    m.total_cost = distance_m;
    if (gt > 0) {
        m.mota = 1.0 - double(m.num_misses + fp + switches) / gt;
        m.fn_rate = double(m.num_misses) / gt;
        m.fp_rate = double(fp) / gt;
        m.mismatch_rate = double(switches) / gt;
    }
    if (matches > 0) m.motp = distance_m / matches;
    score.velocity.num_matches = velocity_matches;
    if (velocity_matches > 0) score.velocity.rmse_mps = velocity_rmse;
    score.selection.standing = standing;
    return score;
}

/// A scenario with the given CLEAR MOT counts (both selections alike), static points and
/// velocity matches.
ScenarioResult Scenario(const std::string& name, int gt, int matches, int fp, int switches,
                        double distance_m, int static_points, double static_fraction,
                        int velocity_matches, double velocity_rmse) {
    ScenarioResult s;
    s.name = name;
    s.eval.all_agents = Score(gt, matches, fp, switches, distance_m, velocity_matches,
                              velocity_rmse);
    s.eval.moving_agents = s.eval.all_agents;
    s.eval.selection_config.min_speed_mps = 0.3;
    s.eval.standing_hold_s = 0.6;
    if (static_points > 0) {
        DistanceSummary d;
        d.count = static_points;
        d.fraction_within = static_fraction;
        s.eval.static_precision = d;
    }
    s.run.num_frames = 10;
    s.run.throughput_hz = 40.0;
    return s;
}

/// `s` with other moving-agents scores.
ScenarioResult WithMoving(ScenarioResult s, const SelectionScore& moving) {
    s.eval.moving_agents = moving;
    return s;
}

/// The text of `md` from the heading that starts with `heading` to the next "## " heading.
std::string Section(const std::string& md, const std::string& heading) {
    const size_t start = md.find(heading);
    if (start == std::string::npos) return "";
    return md.substr(start, md.find("\n## ", start + 1) - start);
}

TEST(SuiteReport, TotalIsOverAllGroundTruthPositionsNotAMeanOfRates) {
    // a: 100 positions, 90 matched, 5 FP, 1 switch -> MOTA 0.84; b: 10 positions, 0 matched,
    // 0 FP -> MOTA 0. The mean of rates would be 0.42; over all 110 positions it is
    // 1 - (10 + 10 + 5 + 1) / 110.
    const std::vector<ScenarioResult> s = {
        Scenario("a", 100, 90, 5, 1, 4.5, 1000, 0.99, 90, 0.2),
        Scenario("b", 10, 0, 0, 0, 0.0, 0, 0.0, 0, 0.0),
        Scenario("c", 0, 0, 3, 0, 0.0, 3000, 0.95, 0, 0.0)};  // static only: FPs count
    const SuiteTotal t = SuiteTotalOf(s);
    const TrackingTotal& a = t.all_agents;
    EXPECT_EQ(t.num_scenarios, 3);
    EXPECT_EQ(a.num_gt, 110);
    EXPECT_EQ(a.num_false_positives, 8);
    ASSERT_TRUE(a.mota);
    EXPECT_NEAR(*a.mota, 1.0 - (20.0 + 8.0 + 1.0) / 110.0, 1e-12);
    EXPECT_NEAR(*a.motp, 4.5 / 90.0, 1e-12);
    EXPECT_NEAR(*a.fn_rate, 20.0 / 110.0, 1e-12);
    EXPECT_EQ(t.num_static_points, 4000);
    EXPECT_NEAR(*t.static_precision, (990.0 + 2850.0) / 4000.0, 1e-12);
    EXPECT_NEAR(*a.velocity_rmse_mps, 0.2, 1e-12);
    EXPECT_EQ(t.num_frames, 30);
    EXPECT_DOUBLE_EQ(t.mean_hz, 40.0);
}

TEST(SuiteReport, VelocityRmseWeighsEachMatchOnce) {
    const std::vector<ScenarioResult> s = {Scenario("a", 10, 10, 0, 0, 0.0, 0, 0.0, 30, 0.1),
                                           Scenario("b", 10, 10, 0, 0, 0.0, 0, 0.0, 10, 0.5)};
    EXPECT_NEAR(*SuiteTotalOf(s).all_agents.velocity_rmse_mps, std::sqrt((30 * 0.01 + 10 * 0.25) / 40.0),
                1e-12);
}

TEST(SuiteReport, EmptySuiteLeavesRatesUndefined) {
    const SuiteTotal t = SuiteTotalOf({});
    for (const TrackingTotal* selection : {&t.all_agents, &t.moving_agents}) {
        EXPECT_FALSE(selection->mota);
        EXPECT_FALSE(selection->motp);
        EXPECT_FALSE(selection->velocity_rmse_mps);
    }
    EXPECT_FALSE(t.static_precision);
    EXPECT_EQ(SuiteResultsJson({}), "{\"scenarios\": [], \"total\": null, \"variants\": []}\n");
}

TEST(SuiteReport, MarkdownHasAScenarioRowTotalRowTimingAndSideBySide) {
    const std::vector<SuiteVariant> v = {
        {"detector on", {Scenario("a", 100, 90, 5, 1, 4.5, 1000, 0.99, 90, 0.2)}},
        {"detector off", {Scenario("a", 100, 50, 5, 1, 4.5, 1000, 0.5, 50, 0.2)}}};
    const std::string md = SuiteResultsMarkdown(v, {"dynobs bench x", "cpu", "2026-12-13"});
    EXPECT_NE(md.find("| a | 100 | 84.0 % |"), std::string::npos) << md;
    EXPECT_NE(md.find("| **total** | 100 | 84.0 % |"), std::string::npos);
    EXPECT_NE(md.find("| a | 84.0 % | 44.0 % | 99.0 % | 50.0 % |"), std::string::npos);
    EXPECT_NE(md.find("Point Cloud Generation"), std::string::npos);
    const std::string json = SuiteResultsJson(v);
    EXPECT_NE(json.find("\"name\": \"a\", \"mota\": 0.84"), std::string::npos) << json;
    EXPECT_NE(json.find("\"label\": \"detector off\""), std::string::npos);
}

TEST(SuiteReport, EachSelectionIsTotalledFromItsOwnCounts) {
    // a: of 100 positions 40 stand; b: its only agent stands throughout (no moving position).
    const std::vector<ScenarioResult> s = {
        WithMoving(Scenario("a", 100, 90, 5, 1, 4.5, 1000, 0.99, 90, 0.2),
                   Score(60, 55, 2, 0, 2.2, 55, 0.1, 40)),
        WithMoving(Scenario("b", 10, 0, 0, 0, 0.0, 0, 0.0, 0, 0.0), Score(0, 0, 1, 0, 0, 0, 0, 10))};
    const SuiteTotal t = SuiteTotalOf(s);
    EXPECT_EQ(t.all_agents.num_gt, 110);
    EXPECT_EQ(t.all_agents.num_standing, 0);
    const TrackingTotal& m = t.moving_agents;
    EXPECT_EQ(m.num_gt, 60);
    EXPECT_EQ(m.num_standing, 50);
    EXPECT_EQ(m.num_false_positives, 3);
    ASSERT_TRUE(m.mota);
    EXPECT_NEAR(*m.mota, 1.0 - (5.0 + 3.0 + 0.0) / 60.0, 1e-12);
    EXPECT_NEAR(*m.motp, 2.2 / 55.0, 1e-12);
    EXPECT_NEAR(*m.velocity_rmse_mps, 0.1, 1e-12);
    EXPECT_NEAR(*t.all_agents.mota, 1.0 - (20.0 + 5.0 + 1.0) / 110.0, 1e-12);
}

TEST(SuiteReport, MarkdownHasATablePerSelectionWithSwitchesAndStanding) {
    const std::vector<SuiteVariant> v = {
        {"detector on", {WithMoving(Scenario("a", 100, 90, 5, 1, 4.5, 1000, 0.99, 90, 0.2),
                                    Score(60, 55, 2, 0, 2.2, 55, 0.1, 40))}}};
    const std::string md = SuiteResultsMarkdown(v, {"dynobs bench x", "cpu", "2026-12-13"});
    const std::string all = Section(md, "### All agents"), moving = Section(md, "### Moving agents");
    // GT positions, MOTA, MOTP, FN, FP, mismatch rate, ID switches, static precision, velocity.
    EXPECT_NE(all.find("| a | 100 | 84.0 % | 0.050 | 10.0 % | 5.0 % | 1.0 % | 1 | 99.0 % | 0.200 |"),
              std::string::npos)
        << all;
    // ... and the standing positions after the counted ones.
    EXPECT_NE(moving.find("| a | 60 | 40 | 88.3 % | 0.040 | 8.3 % | 3.3 % | 0.0 % | 0 | 99.0 % | "
                          "0.100 |"),
              std::string::npos)
        << moving;
    EXPECT_NE(moving.find("| **total** | 60 | 40 | 88.3 % |"), std::string::npos) << moving;
    EXPECT_NE(md.find("speed above 0.3 m/s, or within tau = 0.6 s after"), std::string::npos)
        << md;
}

TEST(SuiteReport, WorstThreeAreTheLowestMotaOfAllAgentsWithTheirPlots) {
    std::vector<ScenarioResult> s = {Scenario("a", 10, 9, 0, 0, 0, 0, 0, 0, 0),   // 90 %
                                     Scenario("b", 10, 5, 0, 0, 0, 0, 0, 0, 0),   // 50 %
                                     Scenario("c", 10, 7, 0, 0, 0, 0, 0, 0, 0),   // 70 %
                                     Scenario("d", 10, 6, 0, 0, 0, 0, 0, 0, 0),   // 60 %
                                     Scenario("e", 0, 0, 4, 0, 0, 0, 0, 0, 0)};   // no MOTA
    s[1] = WithMoving(s[1], Score(4, 4, 0, 0, 0, 0, 0, 6));  // all of b's misses stand
    for (ScenarioResult& r : s) r.plot = "plots/" + r.name + ".png";
    const std::string worst =
        Section(SuiteResultsMarkdown({{"detector on", s}}, {"x", "cpu", "today"}), "## The worst");
    ASSERT_NE(worst, "");
    EXPECT_NE(worst.find("| b | 50.0 % | 50.0 % | 0.0 % | 0 | 100.0 % |"), std::string::npos)
        << worst;
    const size_t b = worst.find("![b](plots/b.png)"), d = worst.find("![d](plots/d.png)"),
                 c = worst.find("![c](plots/c.png)");
    ASSERT_NE(b, std::string::npos) << worst;
    ASSERT_NE(d, std::string::npos) << worst;
    ASSERT_NE(c, std::string::npos) << worst;
    EXPECT_LT(b, d);
    EXPECT_LT(d, c);
    EXPECT_EQ(worst.find("| a |"), std::string::npos) << worst;
    EXPECT_EQ(worst.find("| e |"), std::string::npos) << worst;
}

TEST(SuiteReport, JsonPutsTheMovingAgentsBesideTheUnchangedKeysOnTheScenarioLine) {
    const std::vector<SuiteVariant> v = {
        {"detector on", {WithMoving(Scenario("a", 100, 90, 5, 1, 4.5, 1000, 0.99, 90, 0.2),
                                    Score(60, 55, 2, 0, 2.2, 55, 0.1, 40))}}};
    const std::string json = SuiteResultsJson(v);
    std::istringstream lines(json);
    int scenario_lines = 0;
    for (std::string line; std::getline(lines, line);) {
        if (line.find("{\"name\": \"a\",") == std::string::npos) continue;
        ++scenario_lines;
        const size_t moving = line.find(", \"moving\": {\"mota\": 0.8833");
        EXPECT_NE(moving, std::string::npos) << line;
        EXPECT_LT(line.find("\"odometry\": null"), moving) << line;  // after the existing keys
        EXPECT_NE(line.find("\"num_standing\": 40"), std::string::npos) << line;
        EXPECT_NE(line.find("\"num_gt\": 100"), std::string::npos) << line;
        EXPECT_NE(line.find("\"num_gt\": 60"), std::string::npos) << line;
    }
    EXPECT_EQ(scenario_lines, 2);  // the summary list and the variant's
    const size_t total = json.find("\"total\": {\"num_scenarios\": 1");
    ASSERT_NE(total, std::string::npos) << json;
    const std::string total_line = json.substr(total, json.find('\n', total) - total);
    EXPECT_NE(total_line.find("\"moving\": {\"mota\": 0.8833"), std::string::npos) << total_line;
    EXPECT_NE(total_line.find("\"num_standing\": 40"), std::string::npos) << total_line;
}

}  // namespace
}  // namespace dynobs

namespace dynobs {
namespace {

/// A disparity source that counts its computations; the disparity is the left image's mean.
class CountingDisparity final : public DisparitySource {
public:
    explicit CountingDisparity(int* calls) : calls_(calls) {}
    DisparityImage Compute(const cv::Mat& left, const cv::Mat&) override {
        ++*calls_;
        return {1, 1, {static_cast<float>(cv::mean(left)[0])}};
    }
    PinholeCamera CameraAt(const PinholeCamera& camera) const override { return camera; }

private:
    int* calls_;
};

TEST(SharedDisparity, ComputesEachStereoPairOnceForEveryVariantThatSharesIt) {
    const auto memo = std::make_shared<std::unordered_map<std::uint64_t, DisparityImage>>();
    int calls = 0;
    SharedDisparity first(memo, std::make_unique<CountingDisparity>(&calls));
    cv::Mat left(48, 64, CV_8UC1), right(48, 64, CV_8UC1);
    cv::randu(left, 0, 255);
    cv::randu(right, 0, 255);
    const DisparityImage a = first.Compute(left, right);
    // The same bytes in other buffers (and as a non-continuous view): no new computation.
    cv::Mat big(48, 80, CV_8UC1, cv::Scalar(7));
    left.copyTo(big(cv::Rect(8, 0, 64, 48)));
    EXPECT_EQ(first.Compute(big(cv::Rect(8, 0, 64, 48)), right.clone()).values, a.values);
    EXPECT_EQ(calls, 1);
    // Another variant of the same scenario shares the memo.
    SharedDisparity second(memo, std::make_unique<CountingDisparity>(&calls));
    EXPECT_EQ(second.Compute(left, right).values, a.values);
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(second.num_computed(), 0);
    // One pixel of the right image differs: another pair.
    cv::Mat changed = right.clone();
    changed.at<unsigned char>(47, 63) ^= 1;
    second.Compute(left, changed);
    EXPECT_EQ(calls, 2);
    EXPECT_EQ(second.num_computed(), 1);
}

}  // namespace
}  // namespace dynobs
