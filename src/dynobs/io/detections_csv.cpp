#include "dynobs/io/detections_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "dynobs/io/csv.hpp"
#include "dynobs/io/errors.hpp"

namespace dynobs {
namespace {

constexpr const char* kHeader = "image,x,y,w,h,score";



ImageBox ParseRow(const std::vector<std::string>& f, const std::string& where) {
    if (f.size() != 6)
        throw InputError(where + ": expected 6 fields (" + kHeader + "), got " +
                         std::to_string(f.size()));
    if (f[0].empty()) throw InputError(where + ": field 'image' is empty");
    ImageBox row{f[0], {}};
    row.box.x = static_cast<float>(ParseNumberField(f[1], where, "x"));
    row.box.y = static_cast<float>(ParseNumberField(f[2], where, "y"));
    row.box.w = static_cast<float>(ParseNumberField(f[3], where, "w"));
    row.box.h = static_cast<float>(ParseNumberField(f[4], where, "h"));
    row.box.score = static_cast<float>(ParseNumberField(f[5], where, "score"));
    if (row.box.w <= 0.f || row.box.h <= 0.f)
        throw InputError(where + ": w and h must be > 0, got " + Excerpt(f[3]) + " x " +
                         Excerpt(f[4]));
    if (row.box.score < 0.f || row.box.score > 1.f)
        throw InputError(where + ": field 'score' must be in [0, 1], got " + Excerpt(f[5]));
    return row;
}

}  // namespace

std::vector<ImageBox> ReadDetections(std::istream& in, const std::string& name) {
    std::vector<ImageBox> rows;
    std::string line;
    bool header = false;
    for (int number = 1; std::getline(in, line); ++number) {
        if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const std::string where = name + ":" + std::to_string(number);
        const std::vector<std::string> fields = SplitFields(line);
        if (!header) {
            if (fields != SplitFields(kHeader))
                throw InputError(where + ": expected the header '" + kHeader + "', got '" +
                                 Excerpt(line) + "'");
            header = true;
            continue;
        }
        rows.push_back(ParseRow(fields, where));
    }
    if (in.bad()) throw InputError(name + ": read error");
    return rows;
}

std::vector<ImageBox> LoadDetections(const std::string& path) {
    CheckFileSize(path, kMaxTableBytes);
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open the detections file");
    return ReadDetections(in, path);
}

void WriteDetections(std::ostream& out, const std::vector<ImageBox>& rows) {
    out << kHeader << '\n';
    char line[160];
    for (const ImageBox& r : rows) {
        if (r.image.empty() || r.image.find_first_of(",\r\n") != std::string::npos)
            throw InputError("image name '" + r.image + "' cannot be written to a detections CSV");
        std::snprintf(line, sizeof line, ",%.9g,%.9g,%.9g,%.9g,%.9g\n", r.box.x, r.box.y, r.box.w,
                      r.box.h, r.box.score);
        out << r.image << line;
    }
}

FileDetector::FileDetector(const std::vector<ImageBox>& rows, double confidence_threshold) {
    for (const ImageBox& r : rows)
        if (r.box.score >= confidence_threshold) boxes_[r.image].push_back(r.box);
}

std::vector<Box2D> FileDetector::Detect(const cv::Mat& /*image*/) {
    throw std::logic_error("the file detector backend needs the image name (DetectNamed)");
}

std::vector<Box2D> FileDetector::DetectNamed(const cv::Mat& /*image*/, const std::string& name) {
    const auto it = boxes_.find(std::filesystem::path(name).filename().string());
    return it == boxes_.end() ? std::vector<Box2D>{} : it->second;
}

}  // namespace dynobs
