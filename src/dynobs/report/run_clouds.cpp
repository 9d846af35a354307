#include "dynobs/report/run_clouds.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "dynobs/io/errors.hpp"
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
    std::vector<std::uint8_t> classes(result.filtered.size(), kNoObjectCode);
    for (size_t i = 0; i < colours.size(); ++i) {
        const int label = result.point_labels[i];
        if (label < 0) continue;
        if (static_cast<size_t>(label) >= result.objects.size())
            throw std::invalid_argument(path + ": point label " + std::to_string(label) +
                                        " but only " + std::to_string(result.objects.size()) +
                                        " objects");
        const ObjectClass c = result.objects[static_cast<size_t>(label)].object_class;
        colours[i] = ClassColour(c);
        classes[i] = ClassCode(c);
    }
    WritePly(path, result.filtered, colours, classes);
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
    for (const fs::path& file : files) {
        const PlyCloud ply = ReadPly(file.string());
        if (ply.classes.size() != ply.points.size())
            throw InputError(file.string() +
                             ": the vertex element has no property 'class' (the object class of "
                             "each point, which `dynobs run --ply-every N` writes)");
        clouds.all.insert(clouds.all.end(), ply.points.begin(), ply.points.end());
        for (size_t i = 0; i < ply.classes.size(); ++i)
            if (ply.classes[i] == ClassCode(ObjectClass::kStatic))
                clouds.static_points.push_back(ply.points[i]);
        ++clouds.num_files;
    }
    return clouds;
}

}  // namespace dynobs
