/// `dynobs eval-odometry` as a user runs it on two small TUM files: the JSON result and the
/// errors for a bad file and for too few poses; `dynobs run` on a dataset without poses.txt.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include <filesystem>

#include "cli_runner.hpp"
#include "dynobs/sim_io/sim_writer.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

using test::CliResult;
using test::RunCli;
using test::TempDir;

/// A TUM file of poses along x at 1 m/s from 0 to 5 s every 0.1 s, x scaled by `scale`.
std::string LineTum(double scale) {
    std::ostringstream out;
    out << "# time tx ty tz qx qy qz qw\n";
    for (int k = 0; k <= 50; ++k) out << k * 0.1 << ' ' << scale * k * 0.1 << " 0 0 0 0 0 1\n";
    return out.str();
}

/// The number after "key": in `json`; NaN when the key is missing.
double JsonValue(const std::string& json, const std::string& key) {
    const size_t at = json.find("\"" + key + "\": ");
    if (at == std::string::npos) return std::nan("");
    return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

TEST(CliOdometry, JsonHasTheAteAndRpeOfAScaleDrift) {
    const TempDir dir("cli_odometry");
    const std::string gt = dir.Write("gt.txt", LineTum(1.0));
    const std::string est = dir.Write("est.txt", LineTum(1.02));
    const CliResult r = RunCli("eval-odometry " + gt + " " + est + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* key :
         {"matched", "path_length_m", "rotation_deg", "ate_rmse_m", "ate_mean_m", "ate_median_m",
          "ate_max_m", "ate_percent_of_path", "rpe_delta_s", "rpe_pairs", "rpe_trans_rmse_m",
          "rpe_trans_percent", "rpe_rot_deg_per_s"})
        EXPECT_NE(r.output.find("\"" + std::string(key) + "\": "), std::string::npos) << key;
    EXPECT_EQ(JsonValue(r.output, "matched"), 51);
    EXPECT_EQ(JsonValue(r.output, "rpe_pairs"), 41);
    EXPECT_NEAR(JsonValue(r.output, "path_length_m"), 5.0, 1e-9);
    EXPECT_NEAR(JsonValue(r.output, "rpe_trans_percent"), 2.0, 1e-6);
    EXPECT_NEAR(JsonValue(r.output, "rpe_trans_rmse_m"), 0.02, 1e-9);
    EXPECT_NEAR(JsonValue(r.output, "ate_max_m"), 0.05, 1e-9);
    // --delta 2: pairs from 0 to 3 s; the table by default.
    const CliResult two = RunCli("eval-odometry " + gt + " " + est + " --json --delta 2");
    EXPECT_EQ(JsonValue(two.output, "rpe_pairs"), 31) << two.output;
    const CliResult table = RunCli("eval-odometry " + gt + " " + est);
    EXPECT_EQ(table.exit_code, 0) << table.output;
    EXPECT_NE(table.output.find("ATE rmse"), std::string::npos) << table.output;
}

TEST(CliOdometry, BadFileAndTooFewPosesAreErrorsNamingTheFile) {
    const TempDir dir("cli_odometry");
    const std::string gt = dir.Write("gt.txt", LineTum(1.0));
    const std::string bad = dir.Write("bad.txt", "0 0 0 0 0 0 0 1\n0.1 0.1 0 0\n");
    const CliResult r = RunCli("eval-odometry " + gt + " " + bad + " --json");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(bad + ":2:"), std::string::npos) << r.output;
    const std::string two = dir.Write("two.txt", "0 0 0 0 0 0 0 1\n0.1 0.1 0 0 0 0 0 1\n");
    const CliResult few = RunCli("eval-odometry " + gt + " " + two);
    EXPECT_EQ(few.exit_code, 1) << few.output;
    EXPECT_NE(few.output.find(two), std::string::npos) << few.output;
    EXPECT_NE(few.output.find("at least 3"), std::string::npos) << few.output;
    EXPECT_EQ(RunCli("eval-odometry " + gt + " " + gt + " --delta 0").exit_code, 2);
    EXPECT_EQ(RunCli("eval-odometry " + gt).exit_code, 2);
}

/// The lines of a TUM file that are poses.
int PoseLines(const std::string& text) {
    std::istringstream in(text);
    int n = 0;
    for (std::string line; std::getline(in, line);) n += !line.empty() && line[0] != '#';
    return n;
}

TEST(CliOdometry, RunWithoutPosesEstimatesThemAndWritesThemBesideTheTracks) {
    namespace fs = std::filesystem;
    const TempDir dir("cli_odometry_run");
    const fs::path data = fs::path(dir.dir()) / "data";
    sim::Scene scene = sim::EndToEndScene();
    scene.duration_s = 1.5;
    WriteSimulation(sim::Simulator(scene, 5), data.string());
    // With poses.txt: the external poses are what the run used, and it says so.
    const fs::path with = fs::path(dir.dir()) / "with_poses";
    CliResult r = RunCli("run " + data.string() + " --out " + with.string() + " --pictures-every 0");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(test::ReadFile(with / "summary.json").find("\"source\": \"external\""), std::string::npos);
    EXPECT_EQ(PoseLines(test::ReadFile(with / "poses_estimated.txt")), 30);
    EXPECT_FALSE(fs::exists(with / "odometry.csv"));
    // Without it: the stereo odometry's.
    fs::remove(data / "poses.txt");
    const fs::path own = fs::path(dir.dir()) / "own_poses";
    r = RunCli("run " + data.string() + " --out " + own.string() + " --pictures-every 0");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("the poses come from the stereo odometry"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("stereo odometry: 30 frames, 0 flagged"), std::string::npos) << r.output;
    const std::string summary = test::ReadFile(own / "summary.json");
    EXPECT_NE(summary.find("\"source\": \"stereo\""), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"ground_fit\": {\"ok\": true"), std::string::npos) << summary;
    EXPECT_EQ(PoseLines(test::ReadFile(own / "poses_estimated.txt")), 30);
    EXPECT_TRUE(fs::exists(own / "odometry.csv"));
    r = RunCli("eval-odometry " + (data / "gt" / "poses_gt.txt").string() + " " +
               (own / "poses_estimated.txt").string() + " --json --delta 0.5");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_LT(JsonValue(r.output, "ate_rmse_m"), 0.02) << r.output;
    // A source that needs poses the dataset lacks is refused, naming the key.
    const std::string config = dir.Write("external.yaml", "odometry:\n  source: external\n");
    r = RunCli("run " + data.string() + " --out " + (fs::path(dir.dir()) / "x").string() +
               " --config " + config);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("odometry.source"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dynobs
