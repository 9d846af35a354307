/// `dynobs eval`'s table and JSON: both ground-truth selections, the all-agents keys as before.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "dynobs/report/eval_report.hpp"

namespace dynobs {
namespace {

/// A selection's scores: `counted` positions, each matched but `misses`, `fp` false positives.
SelectionScore Score(int counted, int misses, int fp, int standing, int ignored) {
    SelectionScore s;
    s.selection.num_rows = 20;
    s.selection.out_of_fov = 1;
    s.selection.too_far = 2;
    s.selection.occluded = 3;
    s.selection.standing = standing;
    s.selection.points.resize(static_cast<size_t>(counted));
    s.ignored_hypotheses = ignored;
    s.mot.num_gt = counted;
    s.mot.num_matches = counted - misses;
    s.mot.num_misses = misses;
    s.mot.num_false_positives = fp;
    s.mot.mota = 1.0 - double(misses + fp) / counted;
    s.velocity.num_matches = counted - misses;
    s.velocity.rmse_mps = 0.25;
    return s;
}

/// An evaluation whose moving agents differ from all agents in every count.
RunEvaluation Evaluation() {
    RunEvaluation e;
    e.selection_config.min_speed_mps = 0.3;
    e.standing_hold_s = 0.5;
    e.all_agents = Score(14, 4, 2, 0, 1);
    e.moving_agents = Score(8, 1, 0, 6, 5);
    e.cloud_note = "skipped: no clouds";
    return e;
}

TEST(EvalReport, JsonKeepsTheAllAgentsKeysAndAddsTheMovingAgents) {
    const YAML::Node j = YAML::Load(RunEvaluationJson(Evaluation()));  // JSON is YAML
    EXPECT_EQ(j["mot"]["num_gt"].as<int>(), 14);
    EXPECT_EQ(j["mot"]["num_misses"].as<int>(), 4);
    EXPECT_EQ(j["gt_rows"].as<int>(), 20);
    EXPECT_EQ(j["excluded"]["occluded"].as<int>(), 3);
    EXPECT_FALSE(j["excluded"]["standing"]);  // all agents exclude no one for standing
    EXPECT_EQ(j["ignored_hypotheses"].as<int>(), 1);
    EXPECT_EQ(j["velocity_matches"].as<int>(), 10);
    const YAML::Node m = j["moving"];
    ASSERT_TRUE(m.IsMap());
    EXPECT_EQ(m["mot"]["num_gt"].as<int>(), 8);
    EXPECT_DOUBLE_EQ(m["mot"]["mota"].as<double>(), 1.0 - 1.0 / 8.0);
    EXPECT_EQ(m["excluded"]["standing"].as<int>(), 6);
    EXPECT_EQ(m["excluded"]["too_far"].as<int>(), 2);
    EXPECT_EQ(m["ignored_hypotheses"].as<int>(), 5);
    EXPECT_EQ(m["velocity_matches"].as<int>(), 7);
    EXPECT_DOUBLE_EQ(m["velocity_rmse_mps"].as<double>(), 0.25);
    EXPECT_DOUBLE_EQ(m["min_speed_mps"].as<double>(), 0.3);
    EXPECT_DOUBLE_EQ(m["hold_s"].as<double>(), 0.5);
}

TEST(EvalReport, TableShowsBothSelectionsAndTheMovingRule) {
    const std::string t = RunEvaluationTable(Evaluation());
    const size_t all = t.find("all agents"), moving = t.find(
                                                 "moving agents (speed > 0.3 m/s, "
                                                 "or within tau = 0.5 s after)");
    ASSERT_NE(all, std::string::npos) << t;
    ASSERT_NE(moving, std::string::npos) << t;
    EXPECT_LT(all, moving);
    const size_t standing = t.find("excluded: standing");
    EXPECT_GT(standing, moving) << t;  // only the moving agents have the reason
    EXPECT_NE(t.find("14 counted"), std::string::npos) << t;
    EXPECT_GT(t.find("8 counted"), moving) << t;
    EXPECT_NE(t.find("point clouds: skipped: no clouds"), std::string::npos) << t;
}

}  // namespace
}  // namespace dynobs
