/// The dynobs program as a user runs it: exit codes, messages naming the bad file or field, and
/// the files a run writes.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "dynobs/io/sim_writer.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

struct Result {
    int exit_code{-1};
    std::string output;  ///< stdout and stderr together
};

Result RunCli(const std::string& arguments) {
    const std::string command = std::string(DYNOBS_CLI) + " " + arguments + " 2>&1";
    Result r;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) return r;
    std::array<char, 4096> buffer{};
    size_t n = 0;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

/// A short rendered dataset shared by the tests of this file (written once).
class Cli : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        root_ = fs::temp_directory_path() / ("dynobs_cli_" + std::to_string(::getpid()));
        sim::Scene scene = sim::EndToEndScene();
        scene.duration_s = 1.0;
        WriteSimulation(sim::Simulator(scene, 5), (root_ / "data").string());
    }
    static void TearDownTestSuite() { fs::remove_all(root_); }
    static fs::path root_;
};
fs::path Cli::root_;

std::string ReadFile(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(Cli, RunWritesTracksGridPicturesAndSummary) {
    const fs::path out = root_ / "out";
    const Result r = RunCli("run " + (root_ / "data").string() + " --out " + out.string() +
                         " --pictures-every 5 --ply-every 10");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("Point Cloud Generation"), std::string::npos) << r.output;
    const std::string tracks = ReadFile(out / "tracks.csv");
    EXPECT_EQ(tracks.rfind("frame,time,track_id,class,x,y,z,vx,vy,num_points,", 0), 0u);
    EXPECT_TRUE(fs::exists(out / "summary.json"));
    EXPECT_TRUE(fs::exists(out / "grid" / "aggregate_000000.pgm"));
    EXPECT_TRUE(fs::exists(out / "grid" / "aggregate_000000.yaml"));
    EXPECT_TRUE(fs::exists(out / "images" / "overlay_000005.png"));
    EXPECT_TRUE(fs::exists(out / "images" / "birds_eye_000005.png"));
    EXPECT_TRUE(fs::exists(out / "clouds" / "cloud_000010.ply"));
}

TEST_F(Cli, MissingDatasetFolderIsNamed) {
    const Result r = RunCli("run /nonexistent/dynobs_data --out " + (root_ / "o2").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("/nonexistent/dynobs_data"), std::string::npos) << r.output;
}

TEST_F(Cli, CorruptImageIsNamed) {
    const fs::path data = root_ / "corrupt";
    fs::copy(root_ / "data", data, fs::copy_options::recursive);
    const fs::path image = data / "left" / "000003.png";
    ASSERT_TRUE(fs::exists(image));
    fs::resize_file(image, 40);  // a truncated PNG
    const Result r = RunCli("run " + data.string() + " --out " + (root_ / "o3").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("000003.png"), std::string::npos) << r.output;
}

TEST_F(Cli, UnknownConfigKeyIsNamed) {
    const fs::path config = root_ / "bad.yaml";
    std::ofstream(config) << "filter:\n  voxel_sise_m: 0.1\n";
    const Result r = RunCli("run " + (root_ / "data").string() + " --config " + config.string() +
                         " --out " + (root_ / "o4").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("voxel_sise_m"), std::string::npos) << r.output;
}

TEST_F(Cli, OutOfRangeConfigValueIsNamed) {
    const fs::path config = root_ / "range.yaml";
    std::ofstream(config) << "classification:\n  min_dynamic_fraction: 1.5\n";
    const Result r = RunCli("config --check " + config.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("min_dynamic_fraction"), std::string::npos) << r.output;
}

TEST_F(Cli, DumpListsEveryKeyWithUnitsAndLoadsBack) {
    const Result r = RunCli("config --dump");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("max_depth_m: 5"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("[m/s]"), std::string::npos);
    const fs::path dumped = root_ / "dumped.yaml";
    std::ofstream(dumped) << r.output;
    EXPECT_EQ(RunCli("config --check " + dumped.string()).exit_code, 0);
}

TEST_F(Cli, BadUsageExitsWithTwo) {
    EXPECT_EQ(RunCli("").exit_code, 2);
    EXPECT_EQ(RunCli("fly").exit_code, 2);
    EXPECT_EQ(RunCli("run").exit_code, 2);
    EXPECT_EQ(RunCli("run a --no-such-flag").exit_code, 2);
    EXPECT_EQ(RunCli("run a --max-frames zero").exit_code, 2);
    EXPECT_EQ(RunCli("--help").exit_code, 0);
}

}  // namespace
}  // namespace dynobs
