#pragma once
/// Time-stamped text files of a dataset: the TUM pose format (poses.txt) and the frame times
/// (times.txt), plus pose interpolation by time. Both files allow '#' comments and blank lines.
#include <Eigen/Geometry>
#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace dynobs {

/// One pose of a track at a time [s].
struct StampedPose {
    double time_s{0.0};
    Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  ///< T_world_x (x = camera or body)
};

/// Poses sorted by strictly increasing time.
struct PoseTrack {
    std::vector<StampedPose> poses;
};

/// Largest time between the two poses bracketing t that PoseAt interpolates across [s].
inline constexpr double kDefaultMaxPoseGap_s = 0.5;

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

/// The pose at time t: linear in translation and slerp in rotation between the bracketing poses.
/// A t up to tolerance_s before the first or after the last pose gets that end pose; nullopt when
/// t lies further outside, when the track is empty, or when the bracketing poses are more than
/// max_gap_s apart and t is not within tolerance_s of one of them (that one is returned then).
std::optional<Eigen::Isometry3d> PoseAt(const PoseTrack& track, double t, double tolerance_s,
                                        double max_gap_s = kDefaultMaxPoseGap_s);

/// Every pose right-multiplied by T_body_camera: T_world_camera = T_world_body * T_body_camera.
PoseTrack ComposeTrack(const PoseTrack& T_world_body, const Eigen::Isometry3d& T_body_camera);

/// Reads times.txt: one timestamp [s] per line, strictly increasing (InputError "path:line: ...").
std::vector<double> LoadTimes(const std::string& path);

/// LoadTimes of a stream; `name` stands for the file in messages.
std::vector<double> ReadTimes(std::istream& in, const std::string& name);

/// Writes times.txt, one time per line with round-trip precision (InputError if it cannot write).
void WriteTimes(const std::string& path, const std::vector<double>& times);

}  // namespace dynobs
