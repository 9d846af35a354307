#pragma once
/// `dynobs fault` (issue 12): a clean dataset folder (docs/dataset-format.md) rewritten with one
/// fault of the camera, the stereo pairing, the clock or the localisation, into a new folder
/// with its ground truth carried over, so that the pipeline's degradation can be scored against
/// the clean run with `dynobs eval`.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace dynobs {

enum class FaultKind {
    kDrop,        ///< drop_fraction of the frames, at random
    kDropBursts,  ///< bursts of burst_frames frames, drop_fraction in all
    kDuplicate,   ///< duplicate_fraction of the frames repeat the images of the one before
    kJitter,      ///< times.txt off by a uniform error in [-jitter_s, jitter_s]
    kPoseJump,    ///< poses.txt shifted by jump_m along world y from at_s on (relocalisation)
    kDesync,      ///< the right images one frame late from at_s on (the pairing slipped)
    kBaseline,    ///< calib.yaml's baseline times baseline_scale
    kBlackRight,  ///< the right image black for duration_s from at_s
    kExposure,    ///< the images of `sides` times gain from at_s on (an exposure step)
};

/// The names of `dynobs fault DATASET KIND`, in FaultKind's order.
const std::vector<std::string>& FaultKindNames();
/// The kind of a name; InputError naming the known ones when there is none.
FaultKind ParseFaultKind(const std::string& name);

struct FaultConfig {
    FaultKind kind{FaultKind::kDrop};
    std::uint64_t seed{1};  ///< of the random choices (drop, drop-bursts, duplicate, jitter)
    double drop_fraction{0.10};       ///< of the frames dropped [-]
    int burst_frames{5};              ///< frames per dropped burst
    double duplicate_fraction{0.05};  ///< of the frames that repeat the previous images [-]
    double jitter_s{0.005};           ///< half-width of the timestamp error [s]
    double at_s{-1.0};  ///< when the fault starts; < 0: the middle of the sequence [s]
    double jump_m{0.5};             ///< the relocalisation's shift [m]
    double baseline_scale{1.02};    ///< the calibration's baseline error, as a factor [-]
    double duration_s{1.0};         ///< of the black right image [s]
    double gain{1.6};               ///< the exposure step [-]
    std::string sides{"both"};      ///< the exposure step's images: left, right or both
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const FaultConfig& config);

/// One frame of the faulted dataset, taken from frames of the clean one.
struct FaultFrame {
    size_t left_source{0};   ///< the clean frame whose left image it shows
    size_t right_source{0};  ///< the clean frame whose right image it shows
    size_t truth_source{0};  ///< the clean frame whose ground truth (and time) it is
    double time_s{0.0};      ///< its line of times.txt [s]
    double left_gain{1.0};   ///< grey levels times this (0: black) [-]
    double right_gain{1.0};
};

/// What the fault does to the dataset.
struct FaultPlan {
    std::vector<FaultFrame> frames;
    double pose_jump_from_s{0.0};  ///< poses at or after this time are shifted [s]
    Eigen::Vector3d pose_jump{Eigen::Vector3d::Zero()};  ///< world [m]
    double baseline_scale{1.0};
};

/// The plan of a valid `config` for a clean dataset with these frame times (strictly
/// increasing); InputError when the fault does not fit it (too few frames, a jitter that would
/// reorder frames).
FaultPlan PlanFault(const FaultConfig& config, const std::vector<double>& times);

/// What WriteFaultedDataset did, for the command's report.
struct FaultReport {
    int clean_frames{0};
    int faulted_frames{0};
    std::string description;  ///< e.g. "24 of 240 frames dropped"
};

/// Writes the faulted dataset of `clean_dir` into `out_dir` (an empty folder, or one that
/// OutputFolder holds): left/, right/, times.txt, poses.txt, calib.yaml, detections.csv when
/// the clean one has it, and gt/ (objects.csv renumbered, poses_gt.txt and static_map.ply as
/// they are; the per-frame gt/depth and gt/instance images are not carried). The clean dataset
/// must pair left and right images by the same file name; the faulted one is numbered afresh.
/// Every file is written whole (WriteFile). InputError for bad input, naming the file.
FaultReport WriteFaultedDataset(const std::string& clean_dir, const std::string& out_dir,
                                const FaultConfig& config);

}  // namespace dynobs
