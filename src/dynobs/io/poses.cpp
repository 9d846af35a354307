#include "dynobs/io/poses.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "dynobs/io/csv.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/input_limits.hpp"
#include "dynobs/io/number_text.hpp"

namespace dynobs {
namespace {

const char* const kTumFields[] = {"time", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
/// Largest |translation| of a pose [m]: 1000 km is beyond any map a robot builds; a larger
/// value is a unit or column mistake (it once gave an empty result and exit 0).
constexpr double kMaxTranslation_m = 1e6;

using Fields = std::vector<std::string>;

/// The whitespace-separated tokens of a line, without a '#' comment.
std::vector<std::string> Tokens(const std::string& line) {
    std::istringstream in(line.substr(0, line.find('#')));
    std::vector<std::string> tokens;
    for (std::string t; in >> t;) tokens.push_back(t);
    return tokens;
}

/// Calls fn(tokens, "name:line") for each non-empty, non-comment line of the stream.
template <typename Fn>
void ForEachDataLine(std::istream& in, const std::string& name, Fn fn) {
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::vector<std::string> tokens = Tokens(line);
        if (!tokens.empty()) fn(tokens, name + ":" + std::to_string(number));
    }
    if (in.bad()) throw InputError(name + ": read error");
}

void CheckIncreasing(double previous, double time, const std::string& where) {
    if (!(time > previous))
        throw InputError(where + ": time " + ShortestText(time) + " s does not strictly increase " +
                         "(previous " + ShortestText(previous) + " s)");
}

/// Parses "time tx ty tz qx qy qz qw" into a pose with a unit quaternion.
StampedPose ParsePoseLine(const std::vector<std::string>& tokens, const std::string& where) {
    if (tokens.size() != 8)
        throw InputError(where + ": expected 8 fields (time tx ty tz qx qy qz qw), got " +
                         std::to_string(tokens.size()));
    double v[8];
    for (int i = 0; i < 8; ++i)
        v[i] = ParseNumberField(tokens[static_cast<size_t>(i)], where, kTumFields[i]);
    for (int i = 1; i <= 3; ++i)
        if (!(std::abs(v[i]) <= kMaxTranslation_m))
            throw InputError(where + ": field '" + kTumFields[i] +
                             "' must be in [-1e6, 1e6] metres, got " + ShortestText(v[i]));
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // Eigen's constructor order is (w, x, y, z)
    const double norm = q.norm();
    if (!(norm >= 0.9 && norm <= 1.1))
        throw InputError(where + ": quaternion (qx qy qz qw) has norm " + std::to_string(norm) +
                         ", expected 1 (values with norm in [0.9, 1.1] are normalised)");
    q.normalize();
    StampedPose stamped;
    stamped.time_s = v[0];
    stamped.pose.linear() = q.toRotationMatrix();
    stamped.pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    return stamped;
}

}  // namespace

PoseTrack ReadPoses(std::istream& in, const std::string& name) {
    PoseTrack track;
    ForEachDataLine(in, name, [&](const Fields& tokens, const std::string& where) {
        StampedPose pose = ParsePoseLine(tokens, where);
        if (!track.poses.empty()) CheckIncreasing(track.poses.back().time_s, pose.time_s, where);
        track.poses.push_back(pose);
    });
    return track;
}

PoseTrack LoadPoses(const std::string& path) {
    return ReadCappedFile(path, kMaxTextBytes, ReadPoses);
}

std::string PoseLine(const StampedPose& p) {
    const Eigen::Quaterniond q(p.pose.rotation());
    const Eigen::Vector3d& t = p.pose.translation();
    std::string line = ShortestText(p.time_s);
    for (const double v : {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()})
        line += ' ' + ShortestText(v);
    return line + '\n';
}

void WritePoses(const std::string& path, const PoseTrack& track) {
    std::ofstream out(path);
    if (!out) throw InputError(path + ": cannot open file for writing");
    out << kPosesHeader;
    for (const StampedPose& p : track.poses) out << PoseLine(p);
    out.flush();
    if (!out) throw InputError(path + ": write error");
}

std::vector<double> ReadTimes(std::istream& in, const std::string& name) {
    std::vector<double> times;
    ForEachDataLine(in, name, [&](const Fields& tokens, const std::string& where) {
        if (tokens.size() != 1)
            throw InputError(where + ": expected 1 timestamp per line, got " +
                             std::to_string(tokens.size()) + " fields");
        const double time = ParseNumberField(tokens[0], where, "time");
        if (!times.empty()) CheckIncreasing(times.back(), time, where);
        times.push_back(time);
    });
    return times;
}

std::vector<double> LoadTimes(const std::string& path) {
    return ReadCappedFile(path, kMaxTextBytes, ReadTimes);
}

void WriteTimes(const std::string& path, const std::vector<double>& times) {
    std::ofstream out(path);
    if (!out) throw InputError(path + ": cannot open file for writing");
    for (const double t : times) out << ShortestText(t) << '\n';
    out.flush();
    if (!out) throw InputError(path + ": write error");
}

}  // namespace dynobs
