/// The suite report's totals are computed from summed counts, not as means of rates.
#include "dynobs/report/suite_report.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace dynobs {
namespace {

/// A scenario with the given CLEAR MOT counts, static points and velocity matches.
ScenarioResult Scenario(const std::string& name, int gt, int matches, int fp, int switches,
                        double distance_m, int static_points, double static_fraction,
                        int velocity_matches, double velocity_rmse) {
    ScenarioResult s;
    s.name = name;
    ClearMotResult& m = s.eval.mot;
    m.num_gt = gt;
    m.num_matches = matches;
    m.num_misses = gt - matches;
    m.num_false_positives = fp;
    m.num_switches = switches;
    m.total_cost = distance_m;
    if (gt > 0) m.mota = 1.0 - double(m.num_misses + fp + switches) / gt;
    if (static_points > 0) {
        DistanceSummary d;
        d.count = static_points;
        d.fraction_within = static_fraction;
        s.eval.static_precision = d;
    }
    s.eval.velocity.num_matches = velocity_matches;
    if (velocity_matches > 0) s.eval.velocity.rmse_mps = velocity_rmse;
    s.run.num_frames = 10;
    s.run.throughput_hz = 40.0;
    return s;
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
    EXPECT_EQ(t.num_scenarios, 3);
    EXPECT_EQ(t.num_gt, 110);
    EXPECT_EQ(t.num_false_positives, 8);
    ASSERT_TRUE(t.mota);
    EXPECT_NEAR(*t.mota, 1.0 - (20.0 + 8.0 + 1.0) / 110.0, 1e-12);
    EXPECT_NEAR(*t.motp, 4.5 / 90.0, 1e-12);
    EXPECT_NEAR(*t.fn_rate, 20.0 / 110.0, 1e-12);
    EXPECT_EQ(t.num_static_points, 4000);
    EXPECT_NEAR(*t.static_precision, (990.0 + 2850.0) / 4000.0, 1e-12);
    EXPECT_NEAR(*t.velocity_rmse_mps, 0.2, 1e-12);
    EXPECT_EQ(t.num_frames, 30);
    EXPECT_DOUBLE_EQ(t.mean_hz, 40.0);
}

TEST(SuiteReport, VelocityRmseWeighsEachMatchOnce) {
    const std::vector<ScenarioResult> s = {Scenario("a", 10, 10, 0, 0, 0.0, 0, 0.0, 30, 0.1),
                                           Scenario("b", 10, 10, 0, 0, 0.0, 0, 0.0, 10, 0.5)};
    EXPECT_NEAR(*SuiteTotalOf(s).velocity_rmse_mps, std::sqrt((30 * 0.01 + 10 * 0.25) / 40.0),
                1e-12);
}

TEST(SuiteReport, EmptySuiteLeavesRatesUndefined) {
    const SuiteTotal t = SuiteTotalOf({});
    EXPECT_FALSE(t.mota);
    EXPECT_FALSE(t.motp);
    EXPECT_FALSE(t.static_precision);
    EXPECT_FALSE(t.velocity_rmse_mps);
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

}  // namespace
}  // namespace dynobs
