#include "dynobs/faults/dataset_faults.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <numeric>
#include <random>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "dynobs/io/calibration.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/image_file.hpp"
#include "dynobs/io/poses.hpp"
#include "dynobs/io/writers.hpp"

namespace dynobs {

namespace {

namespace fs = std::filesystem;

bool InUnit(double v) { return std::isfinite(v) && v >= 0.0 && v < 1.0; }

/// The start of a fault: at_s, or the middle of the sequence for a negative at_s.
double StartTime(const FaultConfig& c, const std::vector<double>& times) {
    return c.at_s >= 0.0 ? c.at_s : 0.5 * (times.front() + times.back());
}

/// round(fraction * n) distinct indices of [first, n), sorted; seeded.
std::vector<size_t> RandomFrames(size_t first, size_t n, double fraction, std::uint64_t seed) {
    std::vector<size_t> all(n - first);
    std::iota(all.begin(), all.end(), first);
    std::mt19937_64 rng(seed);
    std::shuffle(all.begin(), all.end(), rng);
    all.resize(std::min(all.size(), static_cast<size_t>(std::lround(fraction * n))));
    std::sort(all.begin(), all.end());
    return all;
}

/// Bursts of `burst` frames, drop_fraction of n in all: one burst at a random place in each of
/// as many equal stretches, so that bursts neither overlap nor touch.
std::vector<size_t> BurstFrames(size_t n, const FaultConfig& c) {
    const size_t burst = static_cast<size_t>(c.burst_frames);
    const size_t count = static_cast<size_t>(std::lround(c.drop_fraction * n / burst));
    std::vector<size_t> dropped;
    if (count == 0) return dropped;
    const size_t stretch = n / count;
    if (stretch < burst + 1) throw InputError("drop-bursts: too few frames for the bursts");
    std::mt19937_64 rng(c.seed);
    for (size_t k = 0; k < count; ++k) {
        std::uniform_int_distribution<size_t> offset(0, stretch - burst - 1);
        const size_t start = k * stretch + offset(rng);
        for (size_t i = start; i < start + burst; ++i) dropped.push_back(i);
    }
    return dropped;
}

/// Every clean frame as it is.
std::vector<FaultFrame> CleanFrames(const std::vector<double>& times) {
    std::vector<FaultFrame> frames(times.size());
    for (size_t i = 0; i < times.size(); ++i) frames[i] = {i, i, i, times[i], 1.0, 1.0};
    return frames;
}

std::vector<FaultFrame> Without(const std::vector<FaultFrame>& frames,
                                const std::vector<size_t>& dropped) {
    std::vector<FaultFrame> kept;
    for (size_t i = 0; i < frames.size(); ++i)
        if (!std::binary_search(dropped.begin(), dropped.end(), i)) kept.push_back(frames[i]);
    return kept;
}

void Jitter(std::vector<FaultFrame>& frames, const FaultConfig& c) {
    std::mt19937_64 rng(c.seed);
    std::uniform_real_distribution<double> error(-c.jitter_s, c.jitter_s);
    for (FaultFrame& f : frames) f.time_s += error(rng);
    for (size_t i = 1; i < frames.size(); ++i)
        if (!(frames[i].time_s > frames[i - 1].time_s))
            throw InputError("jitter: jitter_s must stay below half the frame interval");
}

/// The PNG names of a folder, sorted.
std::vector<std::string> PngNames(const fs::path& folder) {
    if (!fs::is_directory(folder)) throw InputError(folder.string() + ": folder not found");
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(folder))
        if (e.is_regular_file() && e.path().extension() == ".png")
            names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// The clean frames' image names: the same in left/ and right/, one per line of times.txt.
std::vector<std::string> CleanImageNames(const fs::path& clean, size_t num_times) {
    const std::vector<std::string> left = PngNames(clean / "left");
    if (PngNames(clean / "right") != left)
        throw InputError(clean.string() +
                         ": left/ and right/ must hold PNG images of the same names");
    if (left.size() != num_times)
        throw InputError((clean / "times.txt").string() + ": " + std::to_string(num_times) +
                         " timestamps but " + std::to_string(left.size()) + " image pairs");
    return left;
}

std::string FrameName(size_t j) {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.png", j);
    return name;
}

/// Writes `path` whole with a writer that takes a path: into PartialPath(path), then renamed.
void WriteWhole(const fs::path& path, const std::function<void(const std::string&)>& write) {
    const std::string partial = PartialPath(path.string());
    write(partial);
    std::error_code ec;
    fs::rename(partial, path, ec);
    if (ec) throw InputError(path.string() + ": cannot be written: " + ec.message());
}

void CopyFile(const fs::path& from, const fs::path& to) {
    WriteFile(to.string(), ReadFile(from.string()));
}

/// The image `from` with its grey levels times gain (saturated; 0 = black) as the PNG `to`.
void WriteImage(const fs::path& from, const fs::path& to, double gain) {
    if (gain == 1.0) return CopyFile(from, to);
    cv::Mat scaled;
    ReadImageFile(from.string(), cv::IMREAD_UNCHANGED).convertTo(scaled, -1, gain);
    WritePng(to.string(), scaled);
}

/// The lines of a CSV file after its header, grouped by their first field.
struct KeyedCsv {
    std::string header;
    std::map<std::string, std::vector<std::string>> rows;  ///< first field -> the rest, ","
};

KeyedCsv ReadKeyedCsv(const fs::path& path) {
    std::istringstream in(ReadFile(path.string()));
    KeyedCsv csv;
    std::getline(in, csv.header);
    for (std::string line; std::getline(in, line);) {
        const size_t comma = line.find(',');
        if (comma == std::string::npos) continue;
        csv.rows[line.substr(0, comma)].push_back(line.substr(comma));
    }
    return csv;
}

/// The rows of the clean key `source_key(j)` under the key `key(j)` for each faulted frame j.
void WriteRekeyedCsv(const fs::path& from, const fs::path& to, size_t num_frames,
                     const std::function<std::string(size_t)>& source_key,
                     const std::function<std::string(size_t)>& key) {
    const KeyedCsv csv = ReadKeyedCsv(from);
    std::string text = csv.header + "\n";
    for (size_t j = 0; j < num_frames; ++j) {
        const auto rows = csv.rows.find(source_key(j));
        if (rows == csv.rows.end()) continue;
        for (const std::string& rest : rows->second) text += key(j) + rest + "\n";
    }
    WriteFile(to.string(), text);
}

/// poses.txt (or calib.yaml) of the plan: the clean file, or rewritten when the plan changes it.
void WritePosesAndCalibration(const fs::path& clean, const fs::path& out, const FaultPlan& plan) {
    if (plan.pose_jump.isZero()) {
        CopyFile(clean / "poses.txt", out / "poses.txt");
    } else {
        PoseTrack track = LoadPoses((clean / "poses.txt").string());
        for (StampedPose& p : track.poses)
            if (p.time_s >= plan.pose_jump_from_s) p.pose.pretranslate(plan.pose_jump);
        WriteWhole(out / "poses.txt", [&](const std::string& p) { WritePoses(p, track); });
    }
    if (plan.baseline_scale == 1.0) return CopyFile(clean / "calib.yaml", out / "calib.yaml");
    const Calibration calib = LoadCalibration((clean / "calib.yaml").string());
    if (calib.rig || calib.T_body_camera)
        throw InputError((clean / "calib.yaml").string() +
                         ": the baseline fault needs the pinhole form without T_body_camera");
    PinholeCamera camera = calib.camera;
    camera.baseline_m *= plan.baseline_scale;
    WriteWhole(out / "calib.yaml", [&](const std::string& p) { WriteCalibration(p, camera); });
}

/// The ground truth of the faulted frames: objects.csv renumbered, the rest as it is.
void WriteGroundTruth(const fs::path& clean, const fs::path& out, const FaultPlan& plan) {
    const fs::path gt = clean / "gt";
    if (!fs::is_directory(gt)) return;
    fs::create_directories(out / "gt");
    for (const char* name : {"poses_gt.txt", "static_map.ply"})
        if (fs::is_regular_file(gt / name)) CopyFile(gt / name, out / "gt" / name);
    if (!fs::is_regular_file(gt / "objects.csv")) return;
    WriteRekeyedCsv(
        gt / "objects.csv", out / "gt" / "objects.csv", plan.frames.size(),
        [&](size_t j) { return std::to_string(plan.frames[j].truth_source); },
        [](size_t j) { return std::to_string(j); });
}

std::string Describe(const FaultConfig& c, const FaultPlan& plan, size_t clean_frames,
                     const std::vector<double>& times) {
    char text[160];
    const double start_s = StartTime(c, times);
    const size_t dropped = clean_frames - plan.frames.size();
    switch (c.kind) {
        case FaultKind::kDrop:
        case FaultKind::kDropBursts:
            std::snprintf(text, sizeof text, "%zu of %zu frames dropped", dropped, clean_frames);
            break;
        case FaultKind::kDuplicate: {
            size_t repeats = 0;
            for (const FaultFrame& f : plan.frames) repeats += f.left_source != f.truth_source;
            std::snprintf(text, sizeof text, "%zu of %zu frames repeat earlier images", repeats,
                          clean_frames);
            break;
        }
        case FaultKind::kJitter:
            std::snprintf(text, sizeof text, "times off by up to %g s", c.jitter_s);
            break;
        case FaultKind::kPoseJump:
            std::snprintf(text, sizeof text, "poses from %g s shifted %g m along world y", start_s,
                          c.jump_m);
            break;
        case FaultKind::kDesync:
            std::snprintf(text, sizeof text, "right images one frame late from %g s", start_s);
            break;
        case FaultKind::kBaseline:
            std::snprintf(text, sizeof text, "baseline times %g", c.baseline_scale);
            break;
        case FaultKind::kBlackRight:
            std::snprintf(text, sizeof text, "right image black from %g s for %g s", start_s,
                          c.duration_s);
            break;
        case FaultKind::kExposure:
            std::snprintf(text, sizeof text, "%s images times %g from %g s", c.sides.c_str(),
                          c.gain, start_s);
            break;
    }
    return text;
}

/// InputError "fault: message" unless the config is valid.
void ThrowIfInvalidFault(const FaultConfig& c) {
    if (const std::string e = Validate(c); !e.empty()) throw InputError("fault: " + e);
}

}  // namespace

const std::vector<std::string>& FaultKindNames() {
    static const std::vector<std::string> names{"drop",   "drop-bursts", "duplicate",
                                                "jitter", "pose-jump",   "desync",
                                                "baseline", "black-right", "exposure"};
    return names;
}

FaultKind ParseFaultKind(const std::string& name) {
    const std::vector<std::string>& names = FaultKindNames();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it != names.end()) return static_cast<FaultKind>(it - names.begin());
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown fault '" + name + "' (known: " + known + ")");
}

std::string Validate(const FaultConfig& c) {
    if (!InUnit(c.drop_fraction)) return "drop_fraction must be in [0, 1)";
    if (c.burst_frames < 1) return "burst_frames must be >= 1";
    if (!InUnit(c.duplicate_fraction)) return "duplicate_fraction must be in [0, 1)";
    if (!(std::isfinite(c.jitter_s) && c.jitter_s >= 0.0)) return "jitter_s must be >= 0 [s]";
    if (!std::isfinite(c.at_s)) return "at_s must be finite [s]";
    if (!(std::isfinite(c.jump_m) && std::abs(c.jump_m) <= 1000.0))
        return "jump_m must be in [-1000, 1000] [m]";
    if (!(std::isfinite(c.baseline_scale) && c.baseline_scale > 0.0 && c.baseline_scale <= 10.0))
        return "baseline_scale must be in (0, 10]";
    if (!(std::isfinite(c.duration_s) && c.duration_s > 0.0)) return "duration_s must be > 0 [s]";
    if (!(std::isfinite(c.gain) && c.gain >= 0.0 && c.gain <= 100.0))
        return "gain must be in [0, 100]";
    if (c.sides != "left" && c.sides != "right" && c.sides != "both")
        return "sides must be left, right or both";
    return {};
}

FaultPlan PlanFault(const FaultConfig& c, const std::vector<double>& times) {
    if (times.size() < 2) throw InputError("a fault needs a dataset of at least 2 frames");
    FaultPlan plan;
    plan.frames = CleanFrames(times);
    std::vector<FaultFrame>& frames = plan.frames;
    const double start_s = StartTime(c, times);
    switch (c.kind) {
        case FaultKind::kDrop:
            frames = Without(frames, RandomFrames(0, times.size(), c.drop_fraction, c.seed));
            break;
        case FaultKind::kDropBursts:
            frames = Without(frames, BurstFrames(times.size(), c));
            break;
        case FaultKind::kDuplicate:
            // A repeat of a repeat shows the same images again.
            for (const size_t i : RandomFrames(1, times.size(), c.duplicate_fraction, c.seed)) {
                frames[i].left_source = frames[i - 1].left_source;
                frames[i].right_source = frames[i - 1].right_source;
            }
            break;
        case FaultKind::kJitter:
            Jitter(frames, c);
            break;
        case FaultKind::kPoseJump:
            plan.pose_jump_from_s = start_s;
            plan.pose_jump = Eigen::Vector3d(0.0, c.jump_m, 0.0);
            break;
        case FaultKind::kDesync:
            for (size_t i = 1; i < frames.size(); ++i)
                if (times[i] >= start_s) frames[i].right_source = i - 1;
            break;
        case FaultKind::kBaseline:
            plan.baseline_scale = c.baseline_scale;
            break;
        case FaultKind::kBlackRight:
            for (FaultFrame& f : frames)
                if (f.time_s >= start_s && f.time_s < start_s + c.duration_s) f.right_gain = 0.0;
            break;
        case FaultKind::kExposure:
            for (FaultFrame& f : frames) {
                if (f.time_s < start_s) continue;
                if (c.sides != "right") f.left_gain = c.gain;
                if (c.sides != "left") f.right_gain = c.gain;
            }
            break;
    }
    return plan;
}

FaultReport WriteFaultedDataset(const std::string& clean_dir, const std::string& out_dir,
                                const FaultConfig& config) {
    ThrowIfInvalidFault(config);
    const fs::path clean = clean_dir, out = out_dir;
    const std::vector<double> times = LoadTimes((clean / "times.txt").string());
    const std::vector<std::string> names = CleanImageNames(clean, times.size());
    const FaultPlan plan = PlanFault(config, times);
    for (const char* side : {"left", "right"}) fs::create_directories(out / side);
    std::vector<double> out_times;
    for (size_t j = 0; j < plan.frames.size(); ++j) {
        const FaultFrame& f = plan.frames[j];
        WriteImage(clean / "left" / names[f.left_source], out / "left" / FrameName(j),
                   f.left_gain);
        WriteImage(clean / "right" / names[f.right_source], out / "right" / FrameName(j),
                   f.right_gain);
        out_times.push_back(f.time_s);
    }
    WriteWhole(out / "times.txt", [&](const std::string& p) { WriteTimes(p, out_times); });
    WritePosesAndCalibration(clean, out, plan);
    // The boxes a detector finds in the images each frame shows.
    if (fs::is_regular_file(clean / "detections.csv"))
        WriteRekeyedCsv(
            clean / "detections.csv", out / "detections.csv", plan.frames.size(),
            [&](size_t j) { return names[plan.frames[j].left_source]; }, FrameName);
    WriteGroundTruth(clean, out, plan);
    return {static_cast<int>(times.size()), static_cast<int>(plan.frames.size()),
            Describe(config, plan, times.size(), times)};
}

}  // namespace dynobs
