#include "dynobs/report/run_clouds.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "dynobs/io/ply_reader.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs/viz/palette.hpp"

namespace dynobs {

namespace fs = std::filesystem;

void WriteClassifiedPly(const std::string& path, const FrameResult& result) {
    if (result.point_labels.size() != result.filtered.size())
        throw std::invalid_argument(path + ": " + std::to_string(result.point_labels.size()) +
                                    " labels for " + std::to_string(result.filtered.size()) +
                                    " filtered points");
    std::vector<std::array<std::uint8_t, 3>> colours(result.filtered.size(), kNoObjectColour);
    for (size_t i = 0; i < colours.size(); ++i) {
        const int label = result.point_labels[i];
        if (label < 0) continue;
        if (static_cast<size_t>(label) >= result.objects.size())
            throw std::invalid_argument(path + ": point label " + std::to_string(label) +
                                        " but only " + std::to_string(result.objects.size()) +
                                        " objects");
        colours[i] = ClassColour(result.objects[static_cast<size_t>(label)].object_class);
    }
    WritePly(path, result.filtered, colours);
}

RunClouds LoadRunClouds(const std::string& run_dir) {
    RunClouds clouds;
    const fs::path dir = fs::path(run_dir) / "clouds";
    if (!fs::is_directory(dir)) return clouds;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("cloud_", 0) == 0 && entry.path().extension() == ".ply")
            files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    const auto static_colour = ClassColour(ObjectClass::kStatic);
    for (const fs::path& file : files) {
        const PlyCloud ply = ReadPly(file.string());
        clouds.all.insert(clouds.all.end(), ply.points.begin(), ply.points.end());
        for (size_t i = 0; i < ply.colours.size(); ++i)
            if (ply.colours[i] == static_colour) clouds.static_points.push_back(ply.points[i]);
        ++clouds.num_files;
    }
    return clouds;
}

}  // namespace dynobs
