#include "dynobs/report/eval_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "dynobs/io/csv.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/ground_truth.hpp"
#include "dynobs/io/input_limits.hpp"
#include "dynobs/io/writers.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;
using Fields = std::vector<std::string>;

/// Calls row(fields, "name:line") for each non-blank line after the header, which must equal
/// `header`.
template <typename Row>
void ForEachCsvRow(std::istream& in, const std::string& name, const std::string& header, Row row) {
    const size_t num_fields = SplitFields(header, ',').size();
    std::string line;
    bool header_seen = false;
    for (int number = 1; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        const std::string where = name + ":" + std::to_string(number);
        if (!header_seen) {
            if (line != header)
                throw InputError(where + ": expected the header '" + header + "', got '" +
                                 Excerpt(line) + "'");
            header_seen = true;
            continue;
        }
        const Fields f = SplitFields(line, ',');
        if (f.size() != num_fields)
            throw InputError(where + ": expected " + std::to_string(num_fields) + " fields, got " +
                             std::to_string(f.size()));
        row(f, where);
    }
    if (!header_seen)
        throw InputError(name + ": empty file (expected the header '" + header + "')");
}

/// Checks the PFM header of `bytes` ("Pf" or "PF", width, height, scale) against the pixel data
/// after it. cv::imdecode allocates the declared size before it reads (a 30-byte file once asked
/// for 2.4 GB: fuzz/corpus/pfm/oom-huge-size.pfm), and it would decode any other image format.
void CheckPfmHeader(const std::string& bytes, const std::string& name) {
    const auto fail = [&](const std::string& what) {
        throw InputError(name + ": not a PFM image: " + what);
    };
    std::istringstream in(bytes);
    std::string magic, width, height, scale;
    in >> magic >> width >> height >> scale;
    if (magic != "Pf" && magic != "PF") fail("it does not start with 'Pf' or 'PF'");
    const auto side = [&](const std::string& text) {
        if (text.empty() || text.size() > 6 || text.find_first_not_of("0123456789") != text.npos ||
            std::stoul(text) == 0)
            fail("width and height must be integers in [1, 999999], got '" + Excerpt(text) + "'");
        return std::stoul(text);
    };
    const size_t pixels = side(width) * side(height);
    if (ParseNumberField(scale, name + ": PFM header", "scale") == 0.0) fail("the scale is 0");
    if (!in.good()) fail("no pixel data after the header");
    const size_t data_bytes = pixels * (magic == "PF" ? 3 : 1) * sizeof(float);
    const size_t header_bytes = static_cast<size_t>(in.tellg()) + 1;  // one blank after the scale
    if (bytes.size() < header_bytes + data_bytes)
        fail("the header declares " + width + " x " + height + " pixels (" +
             std::to_string(data_bytes) + " bytes), the file holds " +
             std::to_string(bytes.size() - std::min(bytes.size(), header_bytes)));
}

}  // namespace

DisparityImage LoadPfmDisparity(const std::string& path) {
    if (!fs::is_regular_file(path)) throw InputError(path + ": cannot open file (missing)");
    return ReadCappedFile(
        path, kMaxTableBytes,
        [](std::istream& in, const std::string& name) {
            std::ostringstream bytes;
            bytes << in.rdbuf();
            return DecodePfmDisparity(bytes.str(), name);
        },
        std::ios::binary);
}

DisparityImage DecodePfmDisparity(const std::string& bytes, const std::string& name) {
    CheckPfmHeader(bytes, name);
    const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1,
                         const_cast<char*>(bytes.data()));  // imdecode only reads it
    cv::Mat image;
    try {  // OpenCV throws for some malformed images (fuzz_pfm: a negative width): bad input
        image = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
        throw InputError(name + ": not a readable PFM image (OpenCV: " + Excerpt(e.err) + ")");
    }
    if (image.empty() || image.type() != CV_32FC1)
        throw InputError(name + ": not a one-channel float PFM image");
    DisparityImage d;
    d.width = image.cols;
    d.height = image.rows;
    d.values.reserve(static_cast<size_t>(image.total()));
    for (int v = 0; v < image.rows; ++v)
        for (int u = 0; u < image.cols; ++u) {
            const float value = image.at<float>(v, u);
            d.values.push_back(std::isfinite(value) && value > 0.f ? value : 0.f);
        }
    return d;
}

MiddleburyCalib ReadMiddleburyCalib(std::istream& in, const std::string& path) {
    std::map<std::string, std::pair<std::string, std::string>> values;  // key -> value, where
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const std::string where = path + ":" + std::to_string(number);
        const size_t eq = line.find('=');
        if (eq == std::string::npos) throw InputError(where + ": expected 'key=value'");
        values[SplitFields(line.substr(0, eq), '\n').at(0)] = {SplitFields(line.substr(eq + 1), '\n').at(0),
                                                         where};
    }
    for (const char* key : {"cam0", "baseline"})
        if (!values.count(key)) throw InputError(path + ": missing key '" + key + "'");
    MiddleburyCalib c;
    const auto& [cam0, cam0_where] = values.at("cam0");
    std::string numbers = cam0;
    std::replace_if(
        numbers.begin(), numbers.end(), [](char ch) { return ch == '[' || ch == ']' || ch == ';'; },
        ' ');
    std::istringstream k(numbers);
    double m[9];
    for (double& x : m)
        if (!(k >> x) || !std::isfinite(x))
            throw InputError(cam0_where +
                             ": field 'cam0' must be 9 numbers [fx 0 cx; 0 fy cy; 0 0 1]");
    c.fx = m[0], c.cx = m[2], c.fy = m[4], c.cy = m[5];
    if (!(c.fx > 0.0 && c.fy > 0.0))
        throw InputError(cam0_where + ": field 'cam0': focal lengths must be positive");
    const auto& [baseline, baseline_where] = values.at("baseline");
    c.baseline_m = 1e-3 * ParseNumberField(baseline, baseline_where, "baseline");
    if (!(c.baseline_m > 0.0))
        throw InputError(baseline_where + ": field 'baseline' must be > 0 mm");
    if (values.count("doffs"))
        c.doffs_px = ParseNumberField(values["doffs"].first, values["doffs"].second, "doffs");
    for (auto [key, target] : {std::pair<const char*, int*>{"width", &c.width},
                               {"height", &c.height},
                               {"ndisp", &c.ndisp}})
        if (values.count(key)) *target = ParseIntField(values[key].first, values[key].second, key);
    return c;
}

MiddleburyCalib LoadMiddleburyCalib(const std::string& path) {
    return ReadCappedFile(path, kMaxTextBytes, ReadMiddleburyCalib);
}

std::vector<TrackRow> ReadTrackRows(std::istream& in, const std::string& name) {
    std::vector<TrackRow> rows;
    ForEachCsvRow(
        in, name, TracksCsvWriter::kHeader, [&](const Fields& f, const std::string& where) {
            TrackRow r;
            r.frame = ParseIntField(f[0], where, "frame");
            r.time_s = ParseNumberField(f[1], where, "time");
            r.track_id = ParseIntField(f[2], where, "track_id");
            r.object_class = f[3];
            r.position = {ParseNumberField(f[4], where, "x"), ParseNumberField(f[5], where, "y"),
                          ParseNumberField(f[6], where, "z")};
            r.velocity = {ParseNumberField(f[7], where, "vx"), ParseNumberField(f[8], where, "vy")};
            r.num_points = ParseIntField(f[9], where, "num_points");
            rows.push_back(r);
        });
    return rows;
}

std::vector<TrackRow> LoadTrackRows(const std::string& path) {
    return ReadCappedFile(path, kMaxTableBytes, ReadTrackRows);
}

std::vector<GtAgentRow> ReadGtAgents(std::istream& in, const std::string& name) {
    std::vector<GtAgentRow> rows;
    ForEachCsvRow(in, name, kObjectsCsvHeader, [&](const Fields& f, const std::string& where) {
        GtAgentRow r;
        r.frame = ParseIntField(f[0], where, "frame");
        r.time_s = ParseNumberField(f[1], where, "time");
        r.id = ParseIntField(f[2], where, "id");
        r.kind = f[3];
        r.position = {ParseNumberField(f[4], where, "x"), ParseNumberField(f[5], where, "y"),
                      ParseNumberField(f[6], where, "z")};
        r.velocity = {ParseNumberField(f[7], where, "vx"), ParseNumberField(f[8], where, "vy")};
        r.visible_fraction = ParseNumberField(f[9], where, "visible_fraction");
        const int in_fov = ParseIntField(f[10], where, "in_fov");
        if (in_fov != 0 && in_fov != 1)
            throw InputError(where + ": field 'in_fov' must be 0 or 1, got '" + Excerpt(f[10]) +
                             "'");
        r.in_fov = in_fov == 1;
        rows.push_back(r);
    });
    return rows;
}

std::vector<GtAgentRow> LoadGtAgents(const std::string& path) {
    return ReadCappedFile(path, kMaxTableBytes, ReadGtAgents);
}

}  // namespace dynobs
