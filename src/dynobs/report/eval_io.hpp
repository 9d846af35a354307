#pragma once
/// The input files of `dynobs eval` and `dynobs eval-disparity` (docs/evaluation.md): PLY point
/// clouds, PFM disparity, Middlebury calib.txt, a run's tracks.csv and a simulated dataset's
/// gt/objects.csv. Every reader throws InputError "file:line: ..." (or "file: ...") for bad input.
#include <array>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "dynobs/core/stereo.hpp"
#include "dynobs/eval/run_metrics.hpp"

namespace dynobs {

/// A PFM disparity image (one channel float, at most kMaxTableBytes); non-finite and
/// non-positive values are invalid, as in DisparityImage.
DisparityImage LoadPfmDisparity(const std::string& path);

/// LoadPfmDisparity of the file's bytes: the header ("Pf", width, height, scale) must match the
/// pixel data after it, then cv::imdecode (IMREAD_UNCHANGED) decodes it; `name` stands for the
/// file in messages.
DisparityImage DecodePfmDisparity(const std::string& bytes, const std::string& name);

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
/// LoadMiddleburyCalib of a stream; `name` stands for the file in messages.
MiddleburyCalib ReadMiddleburyCalib(std::istream& in, const std::string& name);

/// A run's tracks.csv with the header TracksCsvWriter::kHeader.
std::vector<TrackRow> LoadTrackRows(const std::string& path);
/// LoadTrackRows of a stream; `name` stands for the file in messages.
std::vector<TrackRow> ReadTrackRows(std::istream& in, const std::string& name);

/// A simulated dataset's gt/objects.csv with the header
/// `frame,time,id,class,x,y,z,vx,vy,visible_fraction,in_fov`.
std::vector<GtAgentRow> LoadGtAgents(const std::string& path);
/// LoadGtAgents of a stream; `name` stands for the file in messages.
std::vector<GtAgentRow> ReadGtAgents(std::istream& in, const std::string& name);

}  // namespace dynobs
