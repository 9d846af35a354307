#include "dynobs/io/writers.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <fcntl.h>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/number_text.hpp"

namespace dynobs {
namespace {

constexpr char kRawMagic[4] = {'D', 'G', 'R', 'D'};
constexpr std::uint32_t kRawVersion = 1;
constexpr size_t kRawHeaderBytes = 40;

std::string CannotWrite(const std::string& path) {
    return "cannot write '" + path + "': " + std::strerror(errno);
}

/// Appends the bytes of an unsigned integer, least significant first, whatever the host order.
template <typename U>
void AppendLittleEndian(std::string& bytes, U value) {
    for (size_t i = 0; i < sizeof(U); ++i)
        bytes.push_back(static_cast<char>((value >> (8 * i)) & 0xFFu));
}

void AppendFloat(std::string& bytes, float v) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof(bits));
    AppendLittleEndian(bytes, bits);
}

void AppendDouble(std::string& bytes, double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof(bits));
    AppendLittleEndian(bytes, bits);
}

template <typename U>
U ReadLittleEndian(const std::string& bytes, size_t offset) {
    U value = 0;
    for (size_t i = 0; i < sizeof(U); ++i)
        value |= static_cast<U>(static_cast<unsigned char>(bytes[offset + i])) << (8 * i);
    return value;
}

double ReadDouble(const std::string& bytes, size_t offset) {
    const std::uint64_t bits = ReadLittleEndian<std::uint64_t>(bytes, offset);
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof(v));
    return v;
}

/// Shortest text that parses back to exactly v.
std::string FormatDouble(double v) {
    std::string text = ShortestText(v);
    if (std::isfinite(v) && text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
}

void CheckLayer(const std::string& path, const GridLayer& layer) {
    const size_t cells = static_cast<size_t>(std::max(layer.width, 0)) *
                         static_cast<size_t>(std::max(layer.height, 0));
    if (layer.width <= 0 || layer.height <= 0 || layer.cost.size() != cells ||
        (!layer.observed.empty() && layer.observed.size() != cells))
        throw std::invalid_argument(path + ": grid layer of " + std::to_string(layer.width) +
                                    " x " + std::to_string(layer.height) + " cells has " +
                                    std::to_string(layer.cost.size()) + " costs");
}

/// map_server reads occupancy p = (255 - pixel) / 255, so pixel = 255 - cost * 255 / 254 makes
/// p = cost / 254: 0 free (white), 254 lethal (black). kUnknownPixel is kept for never-observed
/// cells: the one cost that rounds to it (50) is written a level darker, 204, which
/// map_server's trinary mode reads as unknown too (p = 0.2 lies between the thresholds).
std::uint8_t CostToPixel(std::uint8_t cost) {
    const int c = std::min<int>(cost, kLethalCost);
    const auto pixel = static_cast<std::uint8_t>(255 - (c * 255 + kLethalCost / 2) / kLethalCost);
    return pixel == kUnknownPixel ? kUnknownPixel - 1 : pixel;
}

/// The pixel of cell i: unknown where it was never observed and has no cost (a dynamic or
/// uncertain cost predicted into unseen space is a cost, not unknown).
std::uint8_t CellPixel(const GridLayer& layer, size_t i) {
    return layer.cost[i] == 0 && !IsObserved(layer, i) ? kUnknownPixel : CostToPixel(layer.cost[i]);
}

}  // namespace

void WriteAll(int fd, const std::string& path, const std::string& bytes) {
    for (size_t done = 0; done < bytes.size();) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw InputError(CannotWrite(path));
        done += static_cast<size_t>(n);
    }
}

std::string PartialPath(const std::string& path) {
    const std::filesystem::path p(path);
    return (p.parent_path() / ("." + p.filename().string() + ".partial")).string();
}

void WriteFile(const std::string& path, const std::string& bytes) {
    const std::string partial = PartialPath(path);
    const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw InputError(CannotWrite(path));
    try {
        WriteAll(fd, path, bytes);
    } catch (...) {
        ::close(fd);
        ::unlink(partial.c_str());
        throw;
    }
    if (::close(fd) != 0 || std::rename(partial.c_str(), path.c_str()) != 0) {
        const std::string message = CannotWrite(path);
        ::unlink(partial.c_str());
        throw InputError(message);
    }
}

void WritePng(const std::string& path, const cv::Mat& image, const std::vector<int>& params) {
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", image, png, params)) throw InputError(path + ": cannot encode the picture");
    WriteFile(path, std::string(png.begin(), png.end()));
}

std::string ReadFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot open '" + path + "': " + std::strerror(errno));
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (in.bad()) throw InputError("cannot read '" + path + "'");
    return bytes.str();
}

AppendOnlyFile::AppendOnlyFile(std::string path, const std::string& header)
    : path_(std::move(path)),
      fd_(::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644)) {
    if (fd_ < 0) throw InputError("cannot create '" + path_ + "': " + std::strerror(errno));
    Append(header);
}

AppendOnlyFile::~AppendOnlyFile() { ::close(fd_); }

void AppendOnlyFile::Append(const std::string& text) { WriteAll(fd_, path_, text); }

TracksCsvWriter::TracksCsvWriter(const std::string& dir)
    : file_((std::filesystem::path(dir) / "tracks.csv").string(), std::string(kHeader) + '\n') {
    rows_.imbue(std::locale::classic());  // '.' decimals whatever the global locale
    rows_ << std::fixed << std::setprecision(4);
}

void TracksCsvWriter::Write(int frame_index, const FrameResult& result) {
    if (result.objects.empty()) return;
    rows_.str("");
    for (const TrackedObject& o : result.objects) {
        const Cluster& c = o.cluster;
        const bool moving = IsMoving(o.object_class);
        const double x = moving ? o.filtered_position.x() : c.centroid.x();
        const double y = moving ? o.filtered_position.y() : c.centroid.y();
        rows_ << frame_index << ',' << result.time_s << ',' << o.track_id << ','
              << ToString(o.object_class) << ',' << x << ',' << y << ',' << c.centroid.z() << ','
              << o.velocity.x() << ',' << o.velocity.y() << ',' << c.indices.size();
        for (const Eigen::Vector3f* corner : {&c.min, &c.max})
            for (int i = 0; i < 3; ++i) rows_ << ',' << (*corner)[i];
        rows_ << '\n';
    }
    file_.Append(rows_.str());
}

void WriteGridMap(const std::string& stem, const GridLayer& layer) {
    const std::string pgm_path = stem + ".pgm";
    CheckLayer(pgm_path, layer);
    std::string pgm =
        "P5\n" + std::to_string(layer.width) + " " + std::to_string(layer.height) + "\n255\n";
    const size_t header = pgm.size();
    pgm.resize(header + layer.cost.size());
    const auto width = static_cast<size_t>(layer.width);
    for (int row = 0; row < layer.height; ++row) {
        // Image rows go down, world y goes up: image row 0 is cell row iy = height - 1.
        const size_t iy = static_cast<size_t>(layer.height - 1 - row);
        for (size_t ix = 0; ix < width; ++ix)
            pgm[header + static_cast<size_t>(row) * width + ix] =
                static_cast<char>(CellPixel(layer, iy * width + ix));
    }
    WriteFile(pgm_path, pgm);
    // origin: the world pose of the lower-left pixel, which is the corner of cell (0, 0).
    const std::string yaml = "image: " + std::filesystem::path(pgm_path).filename().string() +
                             "\nresolution: " + FormatDouble(layer.resolution_m) + "\norigin: [" +
                             FormatDouble(layer.origin_x_m) + ", " +
                             FormatDouble(layer.origin_y_m) +
                             ", 0.0]\nmode: trinary\nnegate: 0\noccupied_thresh: 0.65\n"
                             "free_thresh: 0.196\n";
    WriteFile(stem + ".yaml", yaml);
}

void WriteGridRaw(const std::string& path, const GridLayer& layer) {
    CheckLayer(path, layer);
    std::string bytes(kRawMagic, sizeof(kRawMagic));
    AppendLittleEndian(bytes, kRawVersion);
    AppendLittleEndian(bytes, static_cast<std::uint32_t>(layer.width));
    AppendLittleEndian(bytes, static_cast<std::uint32_t>(layer.height));
    AppendDouble(bytes, layer.resolution_m);
    AppendDouble(bytes, layer.origin_x_m);
    AppendDouble(bytes, layer.origin_y_m);
    bytes.append(layer.cost.begin(), layer.cost.end());
    WriteFile(path, bytes);
}

GridLayer ReadGridRaw(const std::string& path) {
    const std::string bytes = ReadFile(path);
    if (bytes.size() < kRawHeaderBytes || bytes.compare(0, 4, kRawMagic, 4) != 0)
        throw InputError(path + ": not a raw grid layer (no \"DGRD\" header)");
    if (ReadLittleEndian<std::uint32_t>(bytes, 4) != kRawVersion)
        throw InputError(path + ": unsupported raw grid version " +
                         std::to_string(ReadLittleEndian<std::uint32_t>(bytes, 4)));
    const std::uint32_t width = ReadLittleEndian<std::uint32_t>(bytes, 8);
    const std::uint32_t height = ReadLittleEndian<std::uint32_t>(bytes, 12);
    const std::uint64_t cells = std::uint64_t{width} * height;
    if (width == 0 || height == 0 || width > 1u << 20 || height > 1u << 20 ||
        bytes.size() - kRawHeaderBytes != cells)
        throw InputError(path + ": header says " + std::to_string(width) + " x " +
                         std::to_string(height) + " cells but the file holds " +
                         std::to_string(bytes.size() - kRawHeaderBytes) + " cost bytes");
    GridLayer layer;
    layer.width = static_cast<int>(width);
    layer.height = static_cast<int>(height);
    layer.resolution_m = ReadDouble(bytes, 16);
    layer.origin_x_m = ReadDouble(bytes, 24);
    layer.origin_y_m = ReadDouble(bytes, 32);
    if (!(std::isfinite(layer.resolution_m) && layer.resolution_m > 0.0))
        throw InputError(path + ": field 'resolution_m' must be a positive number of metres");
    if (!std::isfinite(layer.origin_x_m) || !std::isfinite(layer.origin_y_m))
        throw InputError(path + ": fields 'origin_x_m' and 'origin_y_m' must be finite");
    layer.cost.assign(bytes.begin() + kRawHeaderBytes, bytes.end());
    return layer;
}

void WritePly(const std::string& path, const Cloud& points,
              const std::vector<std::array<std::uint8_t, 3>>& colours,
              const std::vector<std::uint8_t>& classes) {
    for (const auto& [name, size] : {std::pair<const char*, size_t>{"colours", colours.size()},
                                     {"classes", classes.size()}})
        if (size != 0 && size != points.size())
            throw std::invalid_argument(path + ": " + std::to_string(size) + " " + name +
                                        " for " + std::to_string(points.size()) + " points");
    std::string bytes =
        "ply\nformat binary_little_endian 1.0\ncomment dynobs, world frame [m]\n"
        "element vertex " +
        std::to_string(points.size()) +
        "\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\n" +
        (classes.empty() ? "" : "property uchar class\n") + "end_header\n";
    bytes.reserve(bytes.size() + (classes.empty() ? 15 : 16) * points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        for (int k = 0; k < 3; ++k) AppendFloat(bytes, points[i][k]);
        const std::array<std::uint8_t, 3> rgb =
            colours.empty() ? std::array<std::uint8_t, 3>{255, 255, 255} : colours[i];
        for (const std::uint8_t channel : rgb) bytes.push_back(static_cast<char>(channel));
        if (!classes.empty()) bytes.push_back(static_cast<char>(classes[i]));
    }
    WriteFile(path, bytes);
}

}  // namespace dynobs
