#pragma once
/// Result writers: per-frame tracks as CSV, cost-grid layers as ROS map_server maps and as a raw
/// layer format, and point clouds as PLY (read back by ply_reader.hpp). Every writer throws
/// InputError naming the file when it cannot be created or written.
#include <array>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs {

/// Writes `bytes` to `path` (replacing it) whole or not at all: into the hidden `.NAME.partial`
/// in the same folder, renamed to `path` once complete, so that a process killed at any moment
/// leaves the old file or the new one. InputError naming the file when it cannot.
void WriteFile(const std::string& path, const std::string& bytes);
/// Where WriteFile puts `path`'s bytes until they are complete.
std::string PartialPath(const std::string& path);
/// Writes all of `bytes` to the open file `fd` in as few write(2) calls as the kernel allows (one
/// for a regular file); InputError naming `path` when it cannot.
void WriteAll(int fd, const std::string& path, const std::string& bytes);
/// Writes `image` as the PNG `path` (cv::imencode `params`), whole or not at all (WriteFile).
void WritePng(const std::string& path, const cv::Mat& image, const std::vector<int>& params = {});
/// The whole content of `path`; InputError naming the file when it cannot be read.
std::string ReadFile(const std::string& path);

/// A file that grows by whole chunks (a frame's rows), each appended in one write(2): a run
/// killed at any moment leaves whole lines only.
class AppendOnlyFile {
public:
    /// Creates (or truncates) `path` and writes `header`; InputError naming it when it cannot.
    AppendOnlyFile(std::string path, const std::string& header);
    ~AppendOnlyFile();
    AppendOnlyFile(const AppendOnlyFile&) = delete;
    AppendOnlyFile& operator=(const AppendOnlyFile&) = delete;
    void Append(const std::string& text);
    const std::string& path() const { return path_; }

private:
    std::string path_;
    int fd_{-1};
};

/// DIR/tracks.csv with one row per TrackedObject and frame; values in the world frame [m, m/s].
class TracksCsvWriter {
public:
    /// The columns, in order (the first line of the file).
    static constexpr const char* kHeader =
        "frame,time,track_id,class,x,y,z,vx,vy,num_points,min_x,min_y,min_z,max_x,max_y,max_z";
    /// Creates (or truncates) DIR/tracks.csv and writes the header; DIR must exist.
    explicit TracksCsvWriter(const std::string& dir);
    /// One row per object of `result`: x, y are the Kalman-filtered position for moving objects
    /// (dynamic, person) and the centroid otherwise; z is the centroid height. A frame's rows
    /// are appended in one write(2), so a killed run leaves whole lines only.
    void Write(int frame_index, const FrameResult& result);
    const std::string& path() const { return file_.path(); }

private:
    AppendOnlyFile file_;
    std::ostringstream rows_;  ///< one frame's rows, '.' decimals, 4 digits
};

/// The PGM pixel of a never-observed cell: map_server's (and map_saver's) unknown.
inline constexpr std::uint8_t kUnknownPixel = 205;

/// ROS map_server map: stem.pgm (P5, image row 0 = the highest y, pixel = 255 - cost * 255 / 254
/// so free is white and lethal black; a never-observed cell without cost is kUnknownPixel, and
/// cost 50, which would round to 205, is written 204) and stem.yaml (image, resolution, origin,
/// mode: trinary, negate: 0, occupied_thresh: 0.65, free_thresh: 0.196). map_server reads
/// p = (255 - pixel) / 255: occupied if p > 0.65 (costs 165..254), free if p < 0.196 (costs
/// 0..49), else unknown: 205 (p = 0.19608) and costs 50..164. Costs above 254 are written lethal.
void WriteGridMap(const std::string& stem, const GridLayer& layer);

/// Raw layer, little-endian: a 40-byte header, magic "DGRD", uint32 version (1), uint32 width,
/// uint32 height, float64 resolution_m, float64 origin_x_m, float64 origin_y_m; then
/// width * height uint8 costs, row-major with row 0 = iy 0 (the lowest y), as GridLayer::cost.
void WriteGridRaw(const std::string& path, const GridLayer& layer);
/// Reads a file of WriteGridRaw; throws InputError for a wrong magic, version or size.
GridLayer ReadGridRaw(const std::string& path);

/// Binary little-endian PLY of vertices (float x, y, z; uchar red, green, blue; with `classes`
/// also uchar class). `colours` has one entry per point, or is empty for white points;
/// `classes` one per point, or is empty for no class property (else std::invalid_argument).
void WritePly(const std::string& path, const Cloud& points,
              const std::vector<std::array<std::uint8_t, 3>>& colours,
              const std::vector<std::uint8_t>& classes = {});

}  // namespace dynobs
