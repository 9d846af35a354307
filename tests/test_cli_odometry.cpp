/// `dynobs eval-odometry` as a user runs it on two small TUM files: the JSON result and the
/// errors for a bad file and for too few poses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "cli_runner.hpp"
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

}  // namespace
}  // namespace dynobs
