#include "dynobs/sim_io/scenario_suite.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/output_folder.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs/sim_io/scenario_yaml.hpp"
#include "dynobs/sim_io/sim_writer.hpp"

namespace dynobs {

namespace fs = std::filesystem;

std::vector<std::string> ScenarioFiles(const std::string& suite_dir) {
    if (!fs::is_directory(suite_dir)) throw InputError(suite_dir + ": not a folder");
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(suite_dir))
        if (entry.is_regular_file() && entry.path().extension() == ".yaml")
            files.push_back(entry.path().string());
    if (files.empty()) throw InputError(suite_dir + ": no scenario files (*.yaml)");
    std::sort(files.begin(), files.end());
    return files;
}

void EnsureRendered(const std::string& scenario_file, const std::string& dataset_dir,
                    bool force) {
    const fs::path dataset = dataset_dir;
    const std::string yaml = ReadFile(scenario_file);
    const OutputFolder folder(dataset_dir, {"dynobs bench (a rendered scenario)", force, {}});
    ReportMovedAside(folder, "bench");
    const fs::path stamp = dataset / "scenario.yaml";
    if (fs::is_regular_file(stamp) && fs::is_regular_file(dataset / "gt" / "objects.csv") &&
        ReadFile(stamp.string()) == yaml)
        return;
    folder.Remove(SimulationEntries());  // a stale rendering of ours
    const Scenario s = ParseScenario(yaml, scenario_file);
    const sim::Simulator sim(s.scene, s.seed, s.render);
    SimWriterOptions writer = s.writer;
    writer.write_gt_images = false;  // nothing of the bench reads them: a fifth of the rendering
    const double hz = WriteSimulation(sim, dataset.string(), writer, [](int, int) {});
    WriteFile(stamp.string(), yaml);
    std::fprintf(stderr, "bench: rendered %s, %d frames at %.1f frames/s\n", s.name.c_str(),
                 sim.num_frames(), hz);
}

}  // namespace dynobs
