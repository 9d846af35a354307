/// The dynobs program as a user runs it: exit codes, messages naming the bad file or field, and
/// the files a run writes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cli_runner.hpp"
#include "shared_dataset.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

using test::CliResult;
using test::ReadFile;
using test::RunCli;

/// A short rendered dataset shared by the tests of this file (the shared rendering "cli",
/// test_data.hpp; read only) and a folder of this process for what they write.
class Cli : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        root_ = fs::temp_directory_path() / ("dynobs_cli_" + std::to_string(::getpid()));
        fs::create_directories(root_);
        data_ = test::DatasetFolder("cli", root_ / "data");
    }
    static void TearDownTestSuite() { fs::remove_all(root_); }
    static fs::path root_, data_;
};
fs::path Cli::root_, Cli::data_;

TEST_F(Cli, RunWritesTracksGridPicturesAndSummary) {
    const fs::path out = root_ / "out";
    const CliResult r = RunCli("run " + data_.string() + " --out " + out.string() +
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
    const CliResult r = RunCli("run /nonexistent/dynobs_data --out " + (root_ / "o2").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("/nonexistent/dynobs_data"), std::string::npos) << r.output;
}

TEST_F(Cli, CorruptImageIsNamed) {
    const fs::path data = root_ / "corrupt";
    fs::copy(data_, data, fs::copy_options::recursive);  // its own: it truncates an image
    const fs::path image = data / "left" / "000003.png";
    ASSERT_TRUE(fs::exists(image));
    fs::resize_file(image, 40);  // a truncated PNG
    const CliResult r = RunCli("run " + data.string() + " --out " + (root_ / "o3").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("000003.png"), std::string::npos) << r.output;
}

TEST_F(Cli, UnknownConfigKeyIsNamed) {
    const fs::path config = root_ / "bad.yaml";
    std::ofstream(config) << "filter:\n  voxel_sise_m: 0.1\n";
    const CliResult r = RunCli("run " + data_.string() + " --config " + config.string() +
                         " --out " + (root_ / "o4").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("voxel_sise_m"), std::string::npos) << r.output;
}

TEST_F(Cli, OutOfRangeConfigValueIsNamed) {
    const fs::path config = root_ / "range.yaml";
    std::ofstream(config) << "classification:\n  min_dynamic_fraction: 1.5\n";
    const CliResult r = RunCli("config --check " + config.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("min_dynamic_fraction"), std::string::npos) << r.output;
}

TEST_F(Cli, DumpListsEveryKeyWithUnitsAndLoadsBack) {
    const CliResult r = RunCli("config --dump");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("max_depth_m: 5"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("[m/s]"), std::string::npos);
    const fs::path dumped = root_ / "dumped.yaml";
    std::ofstream(dumped) << r.output;
    EXPECT_EQ(RunCli("config --check " + dumped.string()).exit_code, 0);
}

/// A folder of two blank images and a detections CSV for them (file backend input; the scores
/// are exact in float, so the written CSV repeats them digit for digit).
fs::path DetectInput(const fs::path& root) {
    const fs::path images = root / "detect_images";
    fs::create_directories(images);
    for (const char* name : {"a.png", "b.png"})
        cv::imwrite((images / name).string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(90)));
    std::ofstream(root / "boxes.csv") << "image,x,y,w,h,score\n"
                                      << "a.png,1,2,10,20,0.75\n"
                                      << "a.png,30,2,10,20,0.4375\n"
                                      << "b.png,5,6,7,8,0.625\n";
    std::ofstream(root / "other.csv") << "image,x,y,w,h,score\nb.png,9,9,9,9,1\n";
    return images;
}

TEST_F(Cli, DetectTakesTheDetectorFromTheConfigAndTheFlagsOverrideIt) {
    const fs::path images = DetectInput(root_);
    const fs::path config = root_ / "detector.yaml";
    std::ofstream(config) << "people_detector:\n  backend: file\n  model: "
                          << (root_ / "boxes.csv").string() << "\n  confidence_threshold: 0.5\n";
    const fs::path dets = root_ / "dets.csv";
    const CliResult r = RunCli("detect " + images.string() + " --config " + config.string() +
                            " --out " + dets.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // The config's threshold 0.5 drops the 0.4375 box (the default 0.4 would keep it).
    EXPECT_NE(r.output.find("2 people boxes on 2 images"), std::string::npos) << r.output;
    EXPECT_EQ(ReadFile(dets), "image,x,y,w,h,score\na.png,1,2,10,20,0.75\nb.png,5,6,7,8,0.625\n");
    // --model replaces the config's file; the config's backend and threshold stay.
    const CliResult o = RunCli("detect " + images.string() + " --config " + config.string() +
                            " --model " + (root_ / "other.csv").string() + " --out " +
                            dets.string() + " --force");
    ASSERT_EQ(o.exit_code, 0) << o.output;
    EXPECT_EQ(ReadFile(dets), "image,x,y,w,h,score\nb.png,9,9,9,9,1\n");
    // --backend replaces the config's backend: hog needs no model and finds nobody here.
    const CliResult h = RunCli("detect " + images.string() + " --config " + config.string() +
                            " --backend hog --out " + dets.string() + " --force");
    ASSERT_EQ(h.exit_code, 0) << h.output;
    EXPECT_EQ(ReadFile(dets), "image,x,y,w,h,score\n");
}

TEST_F(Cli, DetectNeverOverwritesAFileAndForceMovesItAside) {
    const fs::path images = DetectInput(root_);
    const fs::path mine = root_ / "mine.csv";
    std::ofstream(mine) << "precious\n";
    const std::string detect = "detect " + images.string() + " --backend file --model " +
                               (root_ / "boxes.csv").string() + " --out " + mine.string();
    const CliResult refused = RunCli(detect);
    EXPECT_EQ(refused.exit_code, 1) << refused.output;
    EXPECT_NE(refused.output.find(mine.string() + ": exists"), std::string::npos) << refused.output;
    EXPECT_EQ(ReadFile(mine), "precious\n");
    const CliResult forced = RunCli(detect + " --force");
    ASSERT_EQ(forced.exit_code, 0) << forced.output;
    EXPECT_EQ(ReadFile(mine).rfind("image,x,y,w,h,score\n", 0), 0u);
    const std::string moved = forced.output.substr(forced.output.find("moved aside to ") + 15);
    EXPECT_EQ(ReadFile(moved.substr(0, moved.find('\n'))), "precious\n");
}

TEST_F(Cli, DetectNamesABadConfig) {
    const fs::path images = DetectInput(root_);
    const fs::path out = root_ / "never.csv";
    const CliResult missing = RunCli("detect " + images.string() +
                                  " --config /nonexistent/detector.yaml --out " + out.string());
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.output.find("/nonexistent/detector.yaml"), std::string::npos)
        << missing.output;
    const fs::path typo = root_ / "typo.yaml";
    std::ofstream(typo) << "people_detector:\n  backend: file\n  modle: boxes.csv\n";
    const CliResult bad = RunCli("detect " + images.string() + " --config " + typo.string() +
                              " --out " + out.string());
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.output.find("modle"), std::string::npos) << bad.output;
    EXPECT_NE(bad.output.find(typo.string()), std::string::npos) << bad.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, BadUsageExitsWithTwo) {
    EXPECT_EQ(RunCli("").exit_code, 2);
    EXPECT_EQ(RunCli("fly").exit_code, 2);
    EXPECT_EQ(RunCli("run").exit_code, 2);
    EXPECT_EQ(RunCli("run a --no-such-flag").exit_code, 2);
    EXPECT_EQ(RunCli("run a --max-frames zero").exit_code, 2);
    EXPECT_EQ(RunCli("--help").exit_code, 0);
}

/// Exit code 2 and each of `expected` in the message of `dynobs ARGUMENTS`.
void ExpectUsageError(const std::string& arguments, const std::vector<std::string>& expected) {
    const CliResult r = RunCli(arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    for (const std::string& e : expected)
        EXPECT_NE(r.output.find(e), std::string::npos) << arguments << ": no '" << e << "' in\n"
                                                       << r.output;
}

TEST_F(Cli, UsageErrorsNameTheFlagOrArgumentTheUserTyped) {
    const std::string data = data_.string();
    ExpectUsageError("run " + data + " --out " + (root_ / "o3").string() + " extra_arg",
                     {"expects one DATASET folder", "got 2 arguments", "'extra_arg'"});
    ExpectUsageError("eval " + data + " " + (root_ / "out").string() + " --min-visible 2",
                     {"--min-visible: ", "[0, 1]"});
    ExpectUsageError("eval " + data + " " + (root_ / "out").string() + " --min-speed -0.5",
                     {"--min-speed: ", "min_speed_mps", "[m/s]"});
    const fs::path scenario = root_ / "usage.yaml";
    std::ofstream(scenario) << "name: usage\nduration_s: 0.5\nrig: {width: 96, height: 64}\n";
    ExpectUsageError("sim " + scenario.string() + " --out " + (root_ / "s").string() +
                         " --threads 1000000",
                     {"--threads: ", "[1, 256]"});
    ExpectUsageError("sim " + scenario.string() + " --preview " + (root_ / "p.png").string() +
                         " --preview-frame 1000",
                     {"--preview-frame: ", "past the last frame 9"});
    EXPECT_FALSE(fs::exists(root_ / "p.png"));
}

TEST_F(Cli, SearchRangeBeyondTheImagesIsAnErrorNamingTheKeyAndRange) {
    const fs::path config = root_ / "wide.yaml";
    std::ofstream(config) << "stereo:\n  num_disparities: 1600000\n";
    CliResult r = RunCli("run " + data_.string() + " --config " + config.string() +
                         " --out " + (root_ / "o_wide").string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("stereo.num_disparities must be a multiple of 16 in [16, 1024]"),
              std::string::npos)
        << r.output;
    std::ofstream(config) << "stereo:\n  num_disparities: 1008\n";  // valid, but not here
    r = RunCli("run " + data_.string() + " --config " + config.string() + " --out " +
               (root_ / "o_wide").string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("stereo.num_disparities must be a multiple of 16 in [16, "),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(" images ("), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(root_ / "o_wide" / "tracks.csv"));
}

TEST_F(Cli, EverySubcommandPrintsItsOwnHelpWithOptionsAndDefaults) {
    const std::vector<std::pair<std::string, std::string>> commands = {
        {"run", "--skip-missing-poses"}, {"demo", "--seed N"},         {"sim", "--preview PNG"},
        {"config", "--check FILE"},      {"eval-mot", "--boxes"},      {"eval", "--min-visible F"},
        {"eval-disparity", "--calib"},   {"detect", "--backend NAME"}, {"bench", "--timing"},
        {"eval-odometry", "--delta S"}};
    for (const auto& [command, option] : commands) {
        for (const char* flag : {"--help", "-h"}) {
            const CliResult r = RunCli(command + " " + flag);
            EXPECT_EQ(r.exit_code, 0) << command << " " << flag << ": " << r.output;
            EXPECT_EQ(r.output.rfind("usage: dynobs " + command, 0), 0u) << r.output;
            EXPECT_NE(r.output.find(option), std::string::npos) << command << ": " << r.output;
            EXPECT_NE(r.output.find("--help"), std::string::npos) << r.output;
        }
    }
    const CliResult run = RunCli("run --help");
    EXPECT_NE(run.output.find("--grid-every N"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("(default 10)"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("(default out/run)"), std::string::npos) << run.output;
    EXPECT_NE(RunCli("eval-mot --help").output.find("(default 0.4)"), std::string::npos);
}

TEST_F(Cli, TopLevelUsageListsEveryCommandAndUnknownOptionsPointToHelp) {
    const CliResult help = RunCli("--help");
    EXPECT_EQ(help.exit_code, 0);
    for (const char* command :
         {"run DATASET", "demo", "sim SCENARIO.yaml", "config", "eval-mot", "eval DATASET RUN_DIR",
          "eval-disparity", "eval-odometry GT_POSES EST_POSES", "detect IMAGE_DIR",
          "bench SUITE_DIR"})
        EXPECT_NE(help.output.find(std::string("\n  ") + command), std::string::npos) << command;
    const CliResult bad = RunCli("run --bogus");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.output.find("unknown option --bogus (dynobs run --help lists the options)"),
              std::string::npos)
        << bad.output;
}

}  // namespace
}  // namespace dynobs
