/// The ctest fixture of the shared test renderings (test_data.hpp):
///   dynobs_test_data render NAME   renders DYNOBS_TEST_DATA_DIR/NAME unless it is current and
///                                  unchanged; under a lock, into a hidden folder renamed when
///                                  whole, so that a second ctest beside it waits and reuses it
///   dynobs_test_data check NAME    exit 1 naming each file that differs from what was rendered
///                                  (a test wrote into the shared copy instead of its own)
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "dynobs/sim_io/sim_writer.hpp"
#include "scene_frames.hpp"
#include "test_data.hpp"

namespace fs = std::filesystem;

namespace dynobs::test {
namespace {

/// The hash of the file's bytes (std::hash: libstdc++'s, not instrumented, fast under ASan).
std::string FileHash(const fs::path& path) {
    std::string bytes(fs::file_size(path), '\0');
    std::ifstream(path, std::ios::binary)
        .read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016zx", std::hash<std::string_view>{}(bytes));
    return hex;
}

/// "SIZE HASH" by path, for each file under `dir` but the stamp.
std::map<std::string, std::string> Manifest(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
        if (!e.is_regular_file()) continue;
        const std::string name = fs::relative(e.path(), dir).generic_string();
        if (name != kStampName)
            files[name] = std::to_string(e.file_size()) + " " + FileHash(e.path());
    }
    return files;
}

/// The manifest in the stamp, after its identity line ("PATH SIZE HASH" per line).
std::map<std::string, std::string> StampedManifest(const fs::path& dir) {
    std::ifstream in(dir / kStampName);
    std::map<std::string, std::string> files;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        const size_t space = line.find(' ');
        files[line.substr(0, space)] = space == std::string::npos ? "" : line.substr(space + 1);
    }
    return files;
}

/// Each file of `dir` that is new, gone or changed since it was stamped; empty when none.
std::vector<std::string> Differences(const fs::path& dir) {
    const std::map<std::string, std::string> now = Manifest(dir), then = StampedManifest(dir);
    std::vector<std::string> out;
    for (const auto& [name, was] : then) {
        const auto it = now.find(name);
        if (it == now.end())
            out.push_back(name + ": removed");
        else if (it->second != was)
            out.push_back(name + ": changed");
    }
    for (const auto& [name, is] : now)
        if (then.count(name) == 0) out.push_back(name + ": new");
    return out;
}

void Render(const SharedData& data, const fs::path& dir) {
    if (data.kind == SharedKind::kDataset) {
        WriteSimulation(data.sim, dir.string());
        return;
    }
    fs::create_directories(dir);
    for (int i = 0; i < data.sim.num_frames(); ++i)
        WriteFrameFile(dir / FrameFileName(i), data.sim.Render(i));
}

int RenderCommand(const std::string& name) {
    const SharedData data = SharedDataNamed(name);
    const fs::path dir = SharedDataDir(name);
    fs::create_directories(dir.parent_path());
    const std::string lock_path = dir.string() + ".lock";
    const int lock = ::open(lock_path.c_str(), O_RDWR | O_CREAT, 0644);
    if (lock < 0 || ::flock(lock, LOCK_EX) != 0) {
        std::cerr << lock_path << ": cannot lock\n";
        return 1;
    }
    const std::string tool = ToolIdentity(DYNOBS_TEST_DATA_TOOL);
    if (!tool.empty() && StampIdentity(dir) == tool && Differences(dir).empty()) {
        std::cout << dir.string() << ": up to date\n";
        return 0;  // the lock goes with the process
    }
    // What a renderer that was killed left (none can be running: this one holds the lock).
    const std::string hidden = "." + name + ".partial-";
    for (const fs::directory_entry& e : fs::directory_iterator(dir.parent_path()))
        if (e.path().filename().string().rfind(hidden, 0) == 0) fs::remove_all(e.path());
    const fs::path partial = dir.parent_path() / (hidden + std::to_string(::getpid()));
    try {
        Render(data, partial);
    } catch (...) {
        fs::remove_all(partial);
        throw;
    }
    std::ofstream stamp(partial / kStampName);
    stamp << tool << "\n";
    for (const auto& [name, file] : Manifest(partial)) stamp << name << " " << file << "\n";
    if (!stamp.flush()) {
        std::cerr << (partial / kStampName).string() << ": cannot write\n";
        return 1;
    }
    fs::remove_all(dir);
    fs::rename(partial, dir);
    std::cout << dir.string() << ": rendered\n";
    return 0;
}

int CheckCommand(const std::string& name) {
    const fs::path dir = SharedDataDir(name);
    if (StampIdentity(dir) != ToolIdentity(DYNOBS_TEST_DATA_TOOL)) {
        std::cerr << dir.string() << ": not rendered by this tool\n";
        return 1;
    }
    const std::vector<std::string> differences = Differences(dir);
    for (const std::string& d : differences) std::cerr << dir.string() << ": " << d << "\n";
    if (!differences.empty()) {
        std::cerr << "a test wrote into the shared copy: it must copy it into its own folder\n";
        return 1;
    }
    std::cout << dir.string() << ": unchanged\n";
    return 0;
}

}  // namespace
}  // namespace dynobs::test

int main(int argc, char** argv) {
    const std::string command = argc == 3 ? argv[1] : "";
    if (command != "render" && command != "check") {
        std::cerr << "usage: dynobs_test_data render|check NAME\n";
        return 2;
    }
    try {
        return command == "render" ? dynobs::test::RenderCommand(argv[2])
                                   : dynobs::test::CheckCommand(argv[2]);
    } catch (const std::exception& e) {
        std::cerr << "dynobs_test_data " << command << " " << argv[2] << ": " << e.what() << "\n";
        return 1;
    }
}
