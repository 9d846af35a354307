/// What `dynobs run`, `demo` and `sim` do to their output folders (issue 12): nothing they did
/// not write is deleted, one run at a time holds a folder, SIGINT ends a run cleanly with its
/// summary, and a run killed at any moment leaves only files that read back whole.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"
#include "shared_dataset.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

using test::ReadFile;
using test::RunCli;

/// A 4 s dataset (80 frames of 376x240, an object crossing) shared by the tests of this file
/// (the shared rendering "crossing_376x240", test_data.hpp; read only) and a folder of this
/// process for what they write.
class CliOutput : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        root_ = fs::temp_directory_path() / ("dynobs_cli_output_" + std::to_string(::getpid()));
        fs::create_directories(root_);
        data_ = test::DatasetFolder("crossing_376x240", root_ / "data");
    }
    static void TearDownTestSuite() { fs::remove_all(root_); }
    static std::string Run(const fs::path& out, const std::string& more) {
        return "run " + data_.string() + " --out " + out.string() + " " + more;
    }
    static fs::path root_, data_;
};
fs::path CliOutput::root_, CliOutput::data_;

bool WaitFor(const fs::path& path, double timeout_s = 60.0) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!fs::exists(path)) {
        if (std::chrono::steady_clock::now() > end) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
}

/// Every line of a CSV file is whole: it ends in a newline and has the header's `fields`.
void ExpectWholeLines(const fs::path& csv, long fields = 16) {
    const std::string text = ReadFile(csv);
    ASSERT_FALSE(text.empty()) << csv;
    EXPECT_EQ(text.back(), '\n') << csv;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
        EXPECT_EQ(std::count(line.begin(), line.end(), ','), fields - 1) << csv << ": " << line;
}

/// The rows of a CSV file after its header, split at commas.
std::vector<std::vector<std::string>> CsvRows(const fs::path& csv) {
    std::istringstream lines(ReadFile(csv));
    std::vector<std::vector<std::string>> rows;
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line)) {
        rows.emplace_back();
        std::istringstream fields(line);
        for (std::string f; std::getline(fields, f, ',');) rows.back().push_back(f);
    }
    return rows;
}

/// A P5 PGM whose pixels are all there.
void ExpectWholePgm(const fs::path& path) {
    const std::string bytes = ReadFile(path);
    std::istringstream in(bytes);
    std::string magic;
    int width = 0, height = 0, max_value = 0;
    in >> magic >> width >> height >> max_value;
    ASSERT_EQ(magic, "P5") << path;
    in.get();
    EXPECT_EQ(bytes.size() - static_cast<size_t>(in.tellg()),
              static_cast<size_t>(width) * static_cast<size_t>(height))
        << path;
}

/// Each file of the run folder reads back: tracks.csv whole lines, summary.json and the grid
/// YAMLs parse (each with its PGM), PGMs, raw layers and PNGs complete. Hidden files (.dynobs,
/// the lock, .NAME.partial of a write cut short) are not outputs.
void ExpectEveryFileReadsBack(const fs::path& out) {
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(out)) {
        const fs::path& p = e.path();
        if (!e.is_regular_file() || p.filename().string().front() == '.') continue;
        const std::string ext = p.extension().string();
        if (p.filename() == "tracks.csv") {
            ExpectWholeLines(p);
        } else if (p.filename() == "memory.csv") {
            ExpectWholeLines(p, 4);
        } else if (p.filename() == "summary.json") {
            EXPECT_TRUE(YAML::LoadFile(p.string())["num_frames"].IsDefined()) << p;
        } else if (ext == ".yaml") {
            const YAML::Node yaml = YAML::LoadFile(p.string());
            ExpectWholePgm(p.parent_path() / yaml["image"].as<std::string>());
            EXPECT_EQ(yaml["free_thresh"].as<double>(), 0.196) << p;  // the last key written
        } else if (ext == ".pgm") {
            ExpectWholePgm(p);
        } else if (ext == ".raw") {
            const std::string bytes = ReadFile(p);
            ASSERT_GE(bytes.size(), 40u) << p;
            const auto u32 = [&](size_t at) {
                std::uint32_t v = 0;
                for (size_t i = 0; i < 4; ++i)
                    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i]))
                         << (8 * i);
                return v;
            };
            EXPECT_EQ(bytes.size(), 40u + std::uint64_t{u32(8)} * u32(12)) << p;
        } else if (ext == ".png") {
            EXPECT_FALSE(cv::imread(p.string(), cv::IMREAD_UNCHANGED).empty()) << p;
        }
    }
}

TEST_F(CliOutput, DemoRefusesFoldersItDidNotWriteAndDeletesNothing) {
    const fs::path out = root_ / "demo";
    fs::create_directories(out / "dataset");
    std::ofstream(out / "dataset" / "mine.txt") << "precious";
    const test::CliResult parent = RunCli("demo --out " + out.string());
    EXPECT_EQ(parent.exit_code, 1) << parent.output;
    EXPECT_NE(parent.output.find(out.string() + ": not empty"), std::string::npos) << parent.output;
    std::ofstream(out / ".dynobs") << "written by dynobs demo\n";  // an earlier demo's folder
    const test::CliResult dataset = RunCli("demo --out " + out.string());
    EXPECT_EQ(dataset.exit_code, 1) << dataset.output;
    EXPECT_NE(dataset.output.find((out / "dataset").string() + ": not empty"), std::string::npos)
        << dataset.output;
    EXPECT_EQ(ReadFile(out / "dataset" / "mine.txt"), "precious");
}

TEST_F(CliOutput, ForceMovesAForeignOutFolderAside) {
    const fs::path out = root_ / "foreign";
    fs::create_directories(out);
    std::ofstream(out / "mine.txt") << "precious";
    const test::CliResult refused = RunCli(Run(out, "--max-frames 2"));
    EXPECT_EQ(refused.exit_code, 1) << refused.output;
    EXPECT_NE(refused.output.find("--force"), std::string::npos) << refused.output;
    const test::CliResult forced = RunCli(Run(out, "--max-frames 2 --force"));
    ASSERT_EQ(forced.exit_code, 0) << forced.output;
    EXPECT_NE(forced.output.find("moved aside to " + out.string() + ".old-"), std::string::npos)
        << forced.output;
    EXPECT_TRUE(fs::is_regular_file(out / "tracks.csv"));
    int kept = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(root_))
        if (e.path().filename().string().rfind("foreign.old-", 0) == 0)
            kept += ReadFile(e.path() / "mine.txt") == "precious";
    EXPECT_EQ(kept, 1);
}

TEST_F(CliOutput, SecondRunIntoAHeldFolderIsRefused) {
    const fs::path out = root_ / "held";
    fs::create_directories(out);
    std::ofstream(out / ".dynobs") << "written by dynobs run\n";
    const int fd = ::open((out / ".dynobs.lock").c_str(), O_RDWR | O_CREAT, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // as a first run holds it
    const test::CliResult second = RunCli(Run(out, "--max-frames 2"));
    ::close(fd);
    EXPECT_EQ(second.exit_code, 1) << second.output;
    EXPECT_NE(second.output.find(out.string() + ": another dynobs run holds"), std::string::npos)
        << second.output;
    EXPECT_FALSE(fs::exists(out / "tracks.csv"));
}

TEST_F(CliOutput, SigintFinishesTheFrameWritesTheSummaryAndExits130) {
    const fs::path out = root_ / "sigint";
    const pid_t pid = test::StartCli(Run(out, "--grid-every 1"), root_ / "sigint.log");
    ASSERT_TRUE(WaitFor(out / "grid" / "aggregate_000003.yaml")) << ReadFile(root_ / "sigint.log");
    ::kill(pid, SIGINT);
    ASSERT_EQ(test::WaitCli(pid), 130) << ReadFile(root_ / "sigint.log");
    const YAML::Node summary = YAML::LoadFile((out / "summary.json").string());
    const int frames = summary["num_frames"].as<int>();
    EXPECT_GE(frames, 4);
    EXPECT_LT(frames, 80);
    EXPECT_TRUE(summary["interrupted"].as<bool>());
    ExpectWholeLines(out / "tracks.csv");
    ExpectEveryFileReadsBack(out);
}

TEST_F(CliOutput, SigkillAtAnyMomentLeavesFilesThatReadBack) {
    for (const int frame : {1, 4, 9}) {
        const fs::path out = root_ / ("sigkill_" + std::to_string(frame));
        const pid_t pid =
            test::StartCli(Run(out, "--grid-every 1 --pictures-every 1"), root_ / "sigkill.log");
        char grid[32];
        std::snprintf(grid, sizeof grid, "aggregate_%06d.yaml", frame);
        ASSERT_TRUE(WaitFor(out / "grid" / grid)) << ReadFile(root_ / "sigkill.log");
        std::this_thread::sleep_for(std::chrono::microseconds(1500 * frame));
        ::kill(pid, SIGKILL);
        ASSERT_EQ(test::WaitCli(pid), 1000 + SIGKILL);
        SCOPED_TRACE(out.string());
        ExpectEveryFileReadsBack(out);
    }
}

TEST_F(CliOutput, LoopPlaysTheDatasetAgainLaterInTimeAndLogsItsMemory) {
    const fs::path out = root_ / "loop";
    const test::CliResult run = RunCli(Run(out, "--loop 2 --grid-every 0 --pictures-every 0"));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_EQ(YAML::LoadFile((out / "summary.json").string())["num_frames"].as<int>(), 160);
    double last_time = -1.0;
    int last_frame = -1;
    for (const auto& row : CsvRows(out / "tracks.csv")) {
        EXPECT_GE(std::stod(row[1]), last_time) << "frame " << row[0];
        last_time = std::stod(row[1]);
        last_frame = std::stoi(row[0]);
    }
    EXPECT_GE(last_frame, 150);
    EXPECT_GT(last_time, 7.5);  // the second pass of the 4 s dataset
    const auto memory = CsvRows(out / "memory.csv");
    ASSERT_EQ(memory.size(), 2u);  // frames 0 and 100
    EXPECT_EQ(memory[1][0], "100");
    EXPECT_GT(std::stoll(memory[1][2]), 0);
    EXPECT_GE(std::stoll(memory[1][3]), std::stoll(memory[1][2]));  // peak >= resident now
    EXPECT_GT(YAML::LoadFile((out / "summary.json").string())["peak_rss_mb"].as<double>(), 0.0);
}

TEST_F(CliOutput, ARollingGridWritesItsOwnOriginAndTheSummarySaysItRolled) {
    const fs::path config = root_ / "rolling.yaml";
    std::ofstream(config) << "cost_grid:\n  rolling: on\n";
    const fs::path fixed = root_ / "fixed", rolling = root_ / "rolling";
    for (const auto& [out, more] :
         {std::pair{fixed, std::string()}, std::pair{rolling, " --config " + config.string()}}) {
        const test::CliResult run = RunCli(Run(out, "--grid-every 0 --pictures-every 0" + more));
        ASSERT_EQ(run.exit_code, 0) << run.output;
    }
    EXPECT_FALSE(
        YAML::LoadFile((fixed / "summary.json").string())["cost_grid"]["rolling"].as<bool>());
    EXPECT_TRUE(
        YAML::LoadFile((rolling / "summary.json").string())["cost_grid"]["rolling"].as<bool>());
    // The camera drives along x at 0.25 m/s: at the last frame (3.95 s) the grid is centred on
    // it, to within a cell.
    const YAML::Node origin_fixed =
        YAML::LoadFile((fixed / "grid" / "static_000079.yaml").string())["origin"];
    const YAML::Node origin =
        YAML::LoadFile((rolling / "grid" / "static_000079.yaml").string())["origin"];
    EXPECT_DOUBLE_EQ(origin_fixed[0].as<double>(), -10.0);
    EXPECT_NEAR(origin[0].as<double>(), 0.25 * 3.95 - 10.0, 0.05);
    EXPECT_NEAR(origin[1].as<double>(), -10.0, 0.05);
}

TEST_F(CliOutput, SimReplacesOnlyItsOwnEntriesAndKeepsWhatAUserOrARunPutThere) {
    const fs::path scenario = root_ / "tiny.yaml";
    std::ofstream(scenario) << "name: tiny\nduration_s: 0.2\nrig: {width: 96, height: 64}\n"
                               "writer: {write_gt_images: false, static_map_spacing_m: 0}\n";
    const fs::path data = root_ / "sim_again";
    ASSERT_EQ(RunCli("sim " + scenario.string() + " --out " + data.string()).exit_code, 0);
    std::ofstream(data / "notes.txt") << "mine";
    const test::CliResult again = RunCli("sim " + scenario.string() + " --out " + data.string());
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_EQ(ReadFile(data / "notes.txt"), "mine");
    EXPECT_TRUE(fs::is_regular_file(data / "times.txt"));
    // A run folder that sim writes into keeps the run's files.
    const fs::path run = root_ / "run_then_sim";
    ASSERT_EQ(RunCli(Run(run, "--max-frames 2")).exit_code, 0);
    const test::CliResult sim = RunCli("sim " + scenario.string() + " --out " + run.string());
    ASSERT_EQ(sim.exit_code, 0) << sim.output;
    EXPECT_TRUE(fs::is_regular_file(run / "tracks.csv"));
    EXPECT_TRUE(fs::is_regular_file(run / "summary.json"));
}

}  // namespace
}  // namespace dynobs
