#pragma once
/// The input files of `dynobs eval` and `dynobs eval-disparity` (docs/evaluation.md): PLY point
/// clouds, PFM disparity, Middlebury calib.txt, a run's tracks.csv and a simulated dataset's
/// gt/objects.csv. Every reader throws InputError "file:line: ..." (or "file: ...") for bad input.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dynobs/core/stereo.hpp"
#include "dynobs/eval/run_metrics.hpp"

namespace dynobs {

/// Points of a PLY file with their colours (empty when the file has none).
struct PlyCloud {
    Cloud points;
    std::vector<std::array<std::uint8_t, 3>> colours;
};

/// Reads a PLY as written by WritePly and WritePointsPly: `format binary_little_endian 1.0` or
/// `ascii 1.0`, a first element `vertex` with scalar properties including x, y, z (any scalar
/// type) and optionally uchar red, green, blue. Elements after `vertex` are ignored.
PlyCloud ReadPly(const std::string& path);

/// A PFM disparity image (cv::imread IMREAD_UNCHANGED, one channel float); non-finite and
/// non-positive values are invalid, as in DisparityImage.
DisparityImage LoadPfmDisparity(const std::string& path);

/// Middlebury / ETH3D calib.txt: `key=value` lines, cam0=[fx 0 cx; 0 fy cy; 0 0 1].
struct MiddleburyCalib {
    double fx{0.0}, fy{0.0}, cx{0.0}, cy{0.0};  ///< left camera (cam0) [px]
    double doffs_px{0.0};                       ///< x difference of the principal points [px]
    double baseline_m{0.0};                     ///< file: millimetres
    int width{0}, height{0};                    ///< 0 when absent [px]
    int ndisp{0};                               ///< a bound on the disparity; 0 when absent [px]
};

/// Reads calib.txt; cam0 and baseline are required, unknown keys are ignored.
MiddleburyCalib LoadMiddleburyCalib(const std::string& path);

/// A run's tracks.csv with the header TracksCsvWriter::kHeader.
std::vector<TrackRow> LoadTrackRows(const std::string& path);

/// A simulated dataset's gt/objects.csv with the header
/// `frame,time,id,class,x,y,z,vx,vy,visible_fraction,in_fov`.
std::vector<GtAgentRow> LoadGtAgents(const std::string& path);

/// The classified clouds of a run, RUN_DIR/clouds/cloud_*.ply, accumulated (world frame).
struct RunClouds {
    int num_files{0};
    Cloud all;            ///< every point
    Cloud static_points;  ///< points coloured ClassColour(kStatic)
};

/// Reads every clouds/cloud_*.ply of `run_dir` in name order; no folder gives num_files = 0.
RunClouds LoadRunClouds(const std::string& run_dir);

}  // namespace dynobs
