#pragma once
/// A unique folder under the system temp dir for tests that read or write files, removed with
/// everything in it when the TempDir goes out of scope.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace dynobs::test {

struct TempDir {
    std::filesystem::path path;
    explicit TempDir(const std::string& label) {
        static int count = 0;
        path = std::filesystem::temp_directory_path() /
               ("dynobs_test_" + label + "_" + std::to_string(::getpid()) + "_" +
                std::to_string(count++));
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string dir() const { return path.string(); }
    /// Writes `text` to the file `name` in the folder; returns its path.
    std::string Write(const std::string& name, const std::string& text) const {
        std::ofstream((path / name).string()) << text;
        return (path / name).string();
    }
};

}  // namespace dynobs::test
