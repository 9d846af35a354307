/// `dynobs fault` and the run's input checks end to end (issue 12): a faulted dataset runs
/// without a crash, its summary.json counts the fault, and `dynobs eval` scores it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "cli_runner.hpp"
#include "shared_dataset.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

using test::ReadFile;
using test::RunCli;

/// A 4 s dataset (80 frames of 376x240, an object crossing), shared by the tests of this file
/// (the shared rendering "crossing_376x240", test_data.hpp; read only: `dynobs fault` writes
/// the faulted datasets into this process's folder).
class CliFaults : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        root_ = fs::temp_directory_path() / ("dynobs_cli_faults_" + std::to_string(::getpid()));
        fs::create_directories(root_);
        clean_ = test::DatasetFolder("crossing_376x240", root_ / "clean");
    }
    static void TearDownTestSuite() { fs::remove_all(root_); }
    /// Faults the clean dataset with `fault` into NAME, runs it into NAME_run; the summary.json.
    static std::string FaultAndRun(const std::string& name, const std::string& fault) {
        const fs::path data = root_ / name, run = root_ / (name + "_run");
        const test::CliResult f = RunCli("fault " + clean_.string() + " " + fault +
                                         " --out " + data.string());
        EXPECT_EQ(f.exit_code, 0) << f.output;
        const test::CliResult r = RunCli("run " + data.string() + " --out " + run.string() +
                                         " --grid-every 0 --pictures-every 0");
        EXPECT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find("input checks (frames):"), std::string::npos) << r.output;
        return ReadFile(run / "summary.json");
    }
    static fs::path root_, clean_;
};
fs::path CliFaults::root_, CliFaults::clean_;

/// The count of `key` in summary.json's input_faults, -1 when absent.
int Count(const std::string& summary, const std::string& key) {
    std::smatch m;
    if (!std::regex_search(summary, m, std::regex("\"" + key + "\": ([0-9]+)"))) return -1;
    return std::stoi(m[1]);
}

TEST_F(CliFaults, APoseJumpIsCountedOnceAndTheRunIsScored) {
    const std::string summary = FaultAndRun("jump", "pose-jump");
    EXPECT_EQ(Count(summary, "pose_jumps"), 1) << summary;
    EXPECT_EQ(Count(summary, "skipped_frames"), 0) << summary;
    EXPECT_EQ(Count(summary, "time_gaps"), 0) << summary;
    const test::CliResult eval =
        RunCli("eval " + (root_ / "jump").string() + " " + (root_ / "jump_run").string());
    EXPECT_EQ(eval.exit_code, 0) << eval.output;
    EXPECT_NE(eval.output.find("MOTA"), std::string::npos) << eval.output;
}

TEST_F(CliFaults, ABlackRightImageIsSkippedEveryFrameOfIt) {
    const std::string summary = FaultAndRun("black", "black-right --at 2 --duration 0.5");
    EXPECT_EQ(Count(summary, "blank_images"), 10) << summary;
    EXPECT_EQ(Count(summary, "skipped_frames"), 10) << summary;
    EXPECT_EQ(Count(summary, "pose_jumps"), 0) << summary;
    EXPECT_NE(summary.find("\"num_frames\": 80"), std::string::npos) << summary;
}

TEST_F(CliFaults, BurstsOfDroppedFramesAreTimeGaps) {
    const std::string summary = FaultAndRun("bursts", "drop-bursts --fraction 0.125");
    EXPECT_EQ(Count(summary, "time_gaps"), 2) << summary;  // 10 of 80 frames, bursts of 5
    EXPECT_NE(summary.find("\"num_frames\": 70"), std::string::npos) << summary;
}

TEST_F(CliFaults, RefusesAFolderItDidNotWrite) {
    const fs::path foreign = root_ / "foreign";
    fs::create_directories(foreign);
    { std::ofstream(foreign / "notes.txt") << "mine"; }
    const test::CliResult r = RunCli("fault " + clean_.string() +
                                     " drop --out " + foreign.string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(ReadFile(foreign / "notes.txt"), "mine");
}

TEST_F(CliFaults, UnknownKindNamesTheKnownOnes) {
    const test::CliResult r =
        RunCli("fault " + clean_.string() + " gremlins --out " +
               (root_ / "x").string());
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("drop-bursts"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dynobs
