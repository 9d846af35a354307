#include "detect_command.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <opencv2/imgcodecs.hpp>

#include "args.hpp"
#include "command_specs.hpp"
#include "dynobs/config/config_yaml.hpp"
#include "dynobs/io/detections_csv.hpp"
#include "dynobs/io/detector_factory.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/image_file.hpp"
#include "dynobs/io/output_folder.hpp"
#include "dynobs/io/writers.hpp"

namespace dynobs::cli {
namespace {

bool IsImage(const std::filesystem::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    for (const char* e : {".png", ".jpg", ".jpeg", ".bmp", ".pgm", ".ppm", ".tif", ".tiff"})
        if (ext == e) return true;
    return false;
}

/// The image files of a folder, sorted by name; InputError when there is none.
std::vector<std::filesystem::path> ImagesIn(const std::string& dir) {
    if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": not a folder");
    std::vector<std::filesystem::path> images;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.is_regular_file() && IsImage(entry.path())) images.push_back(entry.path());
    if (images.empty()) throw InputError(dir + ": no image files (.png, .jpg, ...)");
    std::sort(images.begin(), images.end(),
              [](const auto& a, const auto& b) { return a.filename() < b.filename(); });
    return images;
}

/// The people_detector section of --config (the defaults of DetectorConfig without it), with
/// the flags applied on top.
DetectorConfig ConfigFrom(const Args& args) {
    DetectorConfig config = args.options.count("config")
                                ? LoadConfig(args.options.at("config")).people_detector
                                : DetectorConfig{};
    config.backend = args.Get("backend", config.backend);
    config.model = args.Get("model", config.model);
    config.weights = args.Get("weights", config.weights);
    return config;
}

}  // namespace

int DetectCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, DetectSpec());
    args.RequirePositional(1, "one IMAGE_DIR folder");
    if (!args.options.count("out")) throw UsageError("needs --out DETS.csv");
    const std::string out_path = args.options.at("out");
    const std::vector<std::filesystem::path> images = ImagesIn(args.positional[0]);
    if (const std::string moved = ClaimOutputFile(out_path, args.Has("force")); !moved.empty())
        std::fprintf(stderr, "dynobs detect: %s existed: moved aside to %s\n", out_path.c_str(),
                     moved.c_str());
    const std::unique_ptr<PeopleDetector> detector = MakePeopleDetector(ConfigFrom(args));
    std::vector<ImageBox> rows;
    double detect_s = 0.0;
    for (const std::filesystem::path& path : images) {
        const cv::Mat image = ReadImageFile(path.string(), cv::IMREAD_COLOR);
        const std::string name = path.filename().string();
        const auto start = std::chrono::steady_clock::now();
        const std::vector<Box2D> boxes = detector->DetectNamed(image, name);
        detect_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        for (const Box2D& b : boxes) rows.push_back({name, b});
    }
    std::ostringstream csv;
    WriteDetections(csv, rows);
    WriteFile(out_path, csv.str());
    std::printf("%zu people boxes on %zu images (%.1f ms per image) -> %s\n", rows.size(),
                images.size(), 1000.0 * detect_s / static_cast<double>(images.size()),
                out_path.c_str());
    return 0;
}

}  // namespace dynobs::cli
