/// Output folders (issue 12): dynobs writes into, and replaces, only what it wrote itself,
/// moves anything else aside on --force, and one run at a time holds a folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/output_folder.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const std::string& dir, const OutputFolderOptions& options) {
    try {
        OutputFolder folder(dir, options);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(OutputFolder, NewFolderIsCreatedWithTheMarker) {
    const test::TempDir tmp("output_folder_new");
    const fs::path dir = tmp.path / "a" / "b";
    const OutputFolder folder(dir.string(), {"dynobs test", false, {}});
    EXPECT_TRUE(fs::is_directory(dir));
    EXPECT_TRUE(IsDynobsOutput(dir.string()));
    EXPECT_TRUE(folder.moved_aside_to().empty());
    std::ifstream marker(dir / OutputFolder::kMarker);
    std::string line;
    std::getline(marker, line);
    EXPECT_NE(line.find("dynobs test"), std::string::npos) << line;
}

TEST(OutputFolder, ForeignNonEmptyFolderIsRefusedAndLeftAlone) {
    const test::TempDir tmp("output_folder_foreign");
    tmp.Write("mine.txt", "precious");
    const std::string error = ErrorOf(tmp.dir(), {"dynobs test", false, {"old.csv"}});
    EXPECT_NE(error.find(tmp.dir()), std::string::npos) << error;
    EXPECT_NE(error.find("--force"), std::string::npos) << error;
    std::string kept;
    std::ifstream(tmp.path / "mine.txt") >> kept;
    EXPECT_EQ(kept, "precious");
    EXPECT_FALSE(fs::exists(tmp.path / OutputFolder::kMarker));
    EXPECT_FALSE(fs::exists(tmp.path / OutputFolder::kLock));
}

TEST(OutputFolder, ForceMovesAForeignFolderAsideAndDeletesNothing) {
    const test::TempDir tmp("output_folder_force");
    const fs::path dir = tmp.path / "out";
    fs::create_directories(dir / "sub");
    std::ofstream(dir / "sub" / "mine.txt") << "precious";
    std::string aside;
    {
        const OutputFolder folder(dir.string(), {"dynobs test", true, {"old.csv"}});
        aside = folder.moved_aside_to();
        EXPECT_TRUE(IsDynobsOutput(dir.string()));
        EXPECT_FALSE(fs::exists(dir / "sub"));
    }
    ASSERT_FALSE(aside.empty());
    EXPECT_EQ(fs::path(aside).filename().string().rfind("out.old-", 0), 0u) << aside;
    EXPECT_TRUE(fs::is_regular_file(fs::path(aside) / "sub" / "mine.txt"));
}

TEST(OutputFolder, OwnFolderIsReusedAndOnlyTheWritersOwnEntriesAreRemoved) {
    const test::TempDir tmp("output_folder_own");
    const fs::path dir = tmp.path / "out";
    { const OutputFolder first(dir.string(), {"dynobs test", false, {}}); }
    std::ofstream(dir / "old.csv") << "1\n";
    fs::create_directories(dir / "left");
    std::ofstream(dir / "left" / "000000.png") << "png";
    std::ofstream(dir / "notes.txt") << "the user's, put in later";
    { const OutputFolder kept(dir.string(), {"dynobs test", false, {}}); }
    EXPECT_TRUE(fs::exists(dir / "old.csv"));
    { const OutputFolder replaced(dir.string(), {"dynobs test", false, {"old.csv", "left", "gt"}}); }
    EXPECT_FALSE(fs::exists(dir / "old.csv"));
    EXPECT_FALSE(fs::exists(dir / "left"));
    EXPECT_TRUE(fs::exists(dir / "notes.txt"));
    EXPECT_TRUE(IsDynobsOutput(dir.string()));
}

TEST(OutputFolder, SecondHolderIsRefusedUntilTheFirstLetsGo) {
    const test::TempDir tmp("output_folder_lock");
    const fs::path dir = tmp.path / "out";
    {
        const OutputFolder first(dir.string(), {"dynobs test", false, {}});
        const std::string error = ErrorOf(dir.string(), {"dynobs test", true, {"old.csv"}});
        EXPECT_NE(error.find(dir.string()), std::string::npos) << error;
        EXPECT_NE(error.find("another dynobs run holds"), std::string::npos) << error;
    }
    EXPECT_EQ(ErrorOf(dir.string(), {"dynobs test", false, {}}), "");
}

TEST(OutputFolder, AFileInPlaceOfTheFolderIsNamed) {
    const test::TempDir tmp("output_folder_file");
    const std::string file = tmp.Write("out", "a file");
    const std::string error = ErrorOf(file, {"dynobs test", true, {}});
    EXPECT_NE(error.find(file), std::string::npos) << error;
    EXPECT_NE(error.find("not a folder"), std::string::npos) << error;
}

TEST(OutputFile, NewPathIsClaimedAndAnExistingFileIsRefusedOrMovedAside) {
    const test::TempDir tmp("output_file");
    const std::string path = (tmp.path / "dets.csv").string();
    EXPECT_EQ(ClaimOutputFile(path, false), "");
    tmp.Write("dets.csv", "precious");
    try {
        ClaimOutputFile(path, false);
        ADD_FAILURE() << "an existing file was claimed";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path + ": exists"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
    }
    const std::string aside = ClaimOutputFile(path, true);
    EXPECT_FALSE(fs::exists(path));
    EXPECT_EQ(fs::path(aside).filename().string().rfind("dets.csv.old-", 0), 0u) << aside;
    std::string kept;
    std::ifstream(aside) >> kept;
    EXPECT_EQ(kept, "precious");
    fs::create_directories(tmp.path / "folder");
    EXPECT_THROW(ClaimOutputFile((tmp.path / "folder").string(), true), InputError);
}

}  // namespace
}  // namespace dynobs
