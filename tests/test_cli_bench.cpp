/// `dynobs bench` as a user runs it on a tiny suite: what it writes, that it renders only what
/// is missing, and its errors.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <unistd.h>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "dynobs/core/motion_classifier.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

using test::CliResult;
using test::ReadFile;
using test::RunCli;

/// One second of a person walking across a small room, at a quarter of the suite's size.
constexpr const char* kScenario = R"(name: tiny_crossing
duration_s: 1.5
rig: {width: 376, height: 240}
world:
  - {type: room, min: [-1, -3], max: [6, 3]}
agents:
  - path: {waypoints: [[3, -2], [3, 2]], speed_mps: 1.2}
)";

class CliBench : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("dynobs_cli_bench_" + std::to_string(::getpid()));
        fs::create_directories(root_ / "suite");
        std::ofstream(root_ / "suite" / "tiny.yaml") << kScenario;
    }
    void TearDown() override { fs::remove_all(root_); }
    std::string Bench(const std::string& more) const {
        return "bench " + (root_ / "suite").string() + " --out " + (root_ / "report").string() +
               " --data " + (root_ / "data").string() + " " + more;
    }
    fs::path root_;
};

TEST_F(CliBench, WritesTheReportJsonAndPlotsAndRendersOnlyWhatIsMissing) {
    const CliResult first = RunCli(Bench(""));
    ASSERT_EQ(first.exit_code, 0) << first.output;
    EXPECT_NE(first.output.find("bench: rendered tiny_crossing"), std::string::npos);
    const std::string md = ReadFile(root_ / "report" / "RESULTS.md");
    EXPECT_NE(md.find("| tiny | "), std::string::npos) << md;
    EXPECT_NE(md.find("| **total** | "), std::string::npos);
    EXPECT_NE(md.find("## Side by side"), std::string::npos);
    EXPECT_TRUE(fs::is_regular_file(root_ / "report" / "plots" / "tiny.png"));
    const std::string json = ReadFile(root_ / "report" / "results.json");
    for (const char* key : {"\"scenarios\"", "\"total\"", "\"name\": \"tiny\"", "\"mota\"",
                            "\"motp\"", "\"static_precision\"", "\"velocity_rmse\"", "\"hz\""})
        EXPECT_NE(json.find(key), std::string::npos) << key;
    // The rendering is reused; an edited scenario is rendered again.
    const CliResult second = RunCli(Bench("--detector off --json"));
    ASSERT_EQ(second.exit_code, 0) << second.output;
    EXPECT_EQ(second.output.find("bench: rendered"), std::string::npos);
    EXPECT_NE(second.output.find("\"label\": \"detector off\""), std::string::npos);
    std::ofstream(root_ / "suite" / "tiny.yaml", std::ios::app) << "seed: 2\n";
    EXPECT_NE(RunCli(Bench("--detector on")).output.find("bench: rendered"), std::string::npos);
}

/// The number after `"key": ` at the first occurrence of `key` after `from` in `json`.
double JsonValue(const std::string& json, const std::string& key, size_t from = 0) {
    const size_t at = json.find("\"" + key + "\": ", from);
    return at == std::string::npos ? std::nan("") : std::stod(json.substr(at + key.size() + 4));
}

TEST_F(CliBench, EvalScoresTheMovingAgentsHeldForTheTauOfTheRunsConfig) {
    std::ofstream(root_ / "suite" / "tiny.yaml", std::ios::app) << "  - path: {waypoints: [[4, 2], "
                                                                   "[4, -2]], speed_mps: 1.0, "
                                                                   "start_delay_s: 0.5}\n";
    ASSERT_EQ(RunCli(Bench("--detector off")).exit_code, 0);
    const std::string md = ReadFile(root_ / "report" / "RESULTS.md");
    EXPECT_NE(md.find("### Moving agents"), std::string::npos) << md;
    EXPECT_NE(md.find("## The worst scenario"), std::string::npos) << md;
    const std::string data = (root_ / "data" / "tiny").string();
    const std::string eval = "eval " + data + " " + data + "/run_detector_off --json";
    const CliResult plain = RunCli(eval);
    ASSERT_EQ(plain.exit_code, 0) << plain.output;
    const size_t moving = plain.output.find("\"moving\": {");
    ASSERT_NE(moving, std::string::npos) << plain.output;
    EXPECT_DOUBLE_EQ(JsonValue(plain.output, "hold_s", moving), ClassifierConfig{}.tau_s);
    EXPECT_GT(JsonValue(plain.output, "standing", moving), 0.0) << plain.output;  // the delay
    std::ofstream(root_ / "tau.yaml") << "classification:\n  tau_s: 1.5\n";
    const CliResult held = RunCli(eval + " --config " + (root_ / "tau.yaml").string());
    ASSERT_EQ(held.exit_code, 0) << held.output;
    EXPECT_DOUBLE_EQ(JsonValue(held.output, "hold_s", held.output.find("\"moving\": {")), 1.5);
    std::ofstream(root_ / "bad.yaml") << "classification:\n  tau_s: -1\n";
    const CliResult bad = RunCli(eval + " --config " + (root_ / "bad.yaml").string());
    EXPECT_EQ(bad.exit_code, 1) << bad.output;
    EXPECT_NE(bad.output.find("tau_s"), std::string::npos) << bad.output;
}

TEST_F(CliBench, AStaleDataFolderItDidNotWriteIsRefusedAndKept) {
    const fs::path stale = root_ / "data" / "tiny";  // where the scenario would be rendered
    fs::create_directories(stale);
    std::ofstream(stale / "mine.txt") << "precious";
    const CliResult r = RunCli(Bench(""));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(stale.string() + ": not empty"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
    EXPECT_EQ(ReadFile(stale / "mine.txt"), "precious");
}

TEST_F(CliBench, TimingWritesTheModuleTimesAsJson) {
    const CliResult r = RunCli(Bench("--timing --json"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* key : {"\"timing_ms\"", "\"point_cloud_generation\"", "\"people_detector\"",
                            "\"filtering\"", "\"classification\"", "\"remaining\"", "\"core\"",
                            "\"total\"", "\"throughput_hz\"", "\"latency_ms\"", "\"pcl_core_ms\"",
                            "\"dynobs_core_ms\"", "\"pcl_ratio\"", "\"matcher\": \"sgbm\"",
                            "\"cpu_ms_per_frame\""})
        EXPECT_NE(r.output.find(key), std::string::npos) << key;
    EXPECT_TRUE(fs::is_regular_file(root_ / "report" / "timing.json"));
    // The process's CPU time per frame: positive, and at most what the cores could give over
    // the run (frames / throughput seconds, times the cores).
    const auto number_after = [&](const std::string& key) {
        const size_t at = r.output.find("\"" + key + "\": ");
        return at == std::string::npos ? -1.0 : std::stod(r.output.substr(at + key.size() + 4));
    };
    const double cpu_ms = number_after("cpu_ms_per_frame"), hz = number_after("throughput_hz");
    EXPECT_GT(cpu_ms, 0.0) << r.output;
    ASSERT_GT(hz, 0.0) << r.output;
    EXPECT_LE(cpu_ms, 1000.0 / hz * std::thread::hardware_concurrency() * 1.05) << r.output;
}

TEST_F(CliBench, BadInputIsNamed) {
    const CliResult usage = RunCli(Bench("--detector maybe"));
    EXPECT_EQ(usage.exit_code, 2);
    EXPECT_NE(usage.output.find("--detector"), std::string::npos);
    const CliResult missing = RunCli("bench " + (root_ / "nowhere").string() + " --out x");
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.output.find("nowhere"), std::string::npos);
    std::ofstream(root_ / "suite" / "tiny.yaml") << "duration_s: -1\n";
    const CliResult bad = RunCli(Bench(""));
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.output.find("tiny.yaml"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace dynobs
