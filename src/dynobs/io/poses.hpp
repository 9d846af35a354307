#pragma once
/// Time-stamped text files of a dataset: the TUM pose format (poses.txt) and the frame times
/// (times.txt). Both files allow '#' comments and blank lines. The track type and PoseAt are
/// core/pose_track.hpp.
#include <istream>
#include <string>
#include <vector>

#include "dynobs/core/pose_track.hpp"

namespace dynobs {

/// Reads a TUM file, one pose per line: `time tx ty tz qx qy qz qw` (seconds, metres, unit
/// quaternion, Hamilton, x y z w). Quaternions with norm in [0.9, 1.1] are normalised (printed
/// values lose digits); any other norm, NaN/inf, a wrong field count or times that do not strictly
/// increase throw InputError "path:line: ...".
PoseTrack LoadPoses(const std::string& path);

/// LoadPoses of a stream; `name` stands for the file in messages.
PoseTrack ReadPoses(std::istream& in, const std::string& name);

/// The first line of a TUM file as dynobs writes it.
inline constexpr const char* kPosesHeader = "# time tx ty tz qx qy qz qw\n";

/// One pose as a TUM line (`time tx ty tz qx qy qz qw\n`) with round-trip precision.
std::string PoseLine(const StampedPose& pose);

/// Writes a track in the TUM format with round-trip precision (InputError if it cannot write).
void WritePoses(const std::string& path, const PoseTrack& track);

/// Reads times.txt: one timestamp [s] per line, strictly increasing (InputError "path:line: ...").
std::vector<double> LoadTimes(const std::string& path);

/// LoadTimes of a stream; `name` stands for the file in messages.
std::vector<double> ReadTimes(std::istream& in, const std::string& name);

/// Writes times.txt, one time per line with round-trip precision (InputError if it cannot write).
void WriteTimes(const std::string& path, const std::vector<double>& times);

}  // namespace dynobs
