#pragma once
/// The renderings that several test processes read. ctest renders each once into
/// DYNOBS_TEST_DATA_DIR/NAME (the fixture TestData.Render.NAME of tests/CMakeLists.txt, by
/// test_data_tool.cpp) and checks after its tests that none changed it (TestData.Unchanged.NAME).
/// A copy is current when its stamp names the tool binary built now (every test binary that
/// reads a copy depends on the tool, so a change to the simulator rebuilds it). A test binary
/// run without ctest renders its own where the copy is not current; under ctest
/// (DYNOBS_TEST_DATA_REQUIRED set) a copy that is not current is an error, never a slow pass.
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include "dynobs/sim/renderer.hpp"

namespace dynobs::test {

/// A dataset folder (WriteSimulation, shared_dataset.hpp) or exact frame files (scene_frames.hpp).
enum class SharedKind { kDataset, kFrames };

struct SharedData {
    SharedKind kind;
    sim::Simulator sim;
};

/// The shared renderings by name; std::invalid_argument for an unknown one.
inline SharedData SharedDataNamed(const std::string& name) {
    sim::Scene scene = sim::EndToEndScene();
    if (name == "cli") {  // test_cli: one second at the full 752x480
        scene.duration_s = 1.0;
        return {SharedKind::kDataset, sim::Simulator(scene, 5)};
    }
    if (name == "crossing_376x240") {  // test_cli_output, test_cli_faults: 4 s, 80 frames
        scene.rig.width = 376;
        scene.rig.height = 240;
        return {SharedKind::kDataset, sim::Simulator(scene, 5)};
    }
    if (name == "end_to_end_3")  // test_pipeline, test_pipelined_runner: with exact depth
        return {SharedKind::kFrames, sim::Simulator(scene, 3)};
    throw std::invalid_argument("no shared test data named '" + name + "'");
}

inline std::filesystem::path SharedDataDir(const std::string& name) {
    return std::filesystem::path(DYNOBS_TEST_DATA_DIR) / name;
}

/// The stamp in a copy's folder: its first line the tool's identity, then one line per file.
inline constexpr const char* kStampName = ".test-data";

/// "tool SIZE MTIME" of the binary at `tool` (modification time in s and ns); "" if missing.
inline std::string ToolIdentity(const std::string& tool) {
    struct stat st {};
    if (::stat(tool.c_str(), &st) != 0) return "";
    return "tool " + std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
           std::to_string(st.st_mtim.tv_nsec);
}

/// The first line of the stamp in `dir`; "" when there is none.
inline std::string StampIdentity(const std::filesystem::path& dir) {
    std::ifstream in(dir / kStampName);
    std::string line;
    std::getline(in, line);
    return line;
}

/// The shared copy of `name` when it is current, else nullopt; under ctest std::runtime_error.
inline std::optional<std::filesystem::path> CurrentSharedCopy(const std::string& name) {
    const std::filesystem::path dir = SharedDataDir(name);
    const std::string tool = ToolIdentity(DYNOBS_TEST_DATA_TOOL);
    if (!tool.empty() && StampIdentity(dir) == tool) return dir;
    if (std::getenv("DYNOBS_TEST_DATA_REQUIRED") != nullptr)
        throw std::runtime_error(dir.string() + " is missing or was not rendered by " +
                                 DYNOBS_TEST_DATA_TOOL + " as built now: the ctest fixture " +
                                 "TestData.Render." + name + " renders it");
    return std::nullopt;
}

}  // namespace dynobs::test
