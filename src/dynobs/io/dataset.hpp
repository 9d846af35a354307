#pragma once
/// The dataset folder (docs/dataset-format.md): left/ and right/ PNG images, times.txt,
/// calib.yaml and, optionally, poses.txt (without it the frames have no pose and the pipeline
/// estimates them, issue 13). StereoDataset reads it (rectifying unrectified rigs), DatasetWriter
/// writes one (pinhole form). Every bad input throws InputError naming the file and field/line.
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/io/calibration.hpp"
#include "dynobs/io/poses.hpp"
#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs {

struct DatasetOptions {
    /// How far a frame time may lie outside the pose time range and still get the end pose [s].
    double pose_tolerance_s{0.02};
    /// Poses further apart than this are not interpolated across [s].
    double max_pose_gap_s{kDefaultMaxPoseGap_s};
    /// false: a frame without a pose is an InputError; true: it is skipped (and counted).
    bool skip_frames_without_pose{false};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const DatasetOptions& options);

/// Throws InputError "where: stereo.FIELD must be in [..] for WxH images" unless `stereo` can
/// match images of that size (ValidateForImage): before any frame is matched.
void RequireStereoFitsImages(const StereoConfig& stereo, int width, int height,
                             const std::string& where);

class StereoDataset {
public:
    /// Checks the folder layout, counts, times, calibration and poses; reads the first left
    /// image for its size. Throws InputError (also for invalid options).
    static StereoDataset Open(const std::string& dir, const DatasetOptions& options = {});

    /// Number of frames (without the skipped ones).
    size_t size() const { return frames_.size(); }
    /// The time of frame i in [0, size()) without reading its images [s].
    double time_s(size_t i) const { return frames_.at(i).time_s; }
    /// Frame i in [0, size()): rectified images, camera, time and T_world_camera of the
    /// rectified left camera. Throws InputError for an unreadable, truncated or mis-sized image.
    StereoFrame Frame(size_t i) const;
    /// The rectified left camera at full resolution.
    const PinholeCamera& camera() const { return camera_; }
    /// True when the images are remapped (calib.yaml gives an unrectified rig).
    bool rectifies() const { return maps_.has_value(); }
    /// True when the dataset has poses.txt (its frames have has_pose).
    bool has_poses() const { return frames_.empty() || frames_.front().has_pose; }
    /// Frames dropped for lack of a pose (skip_frames_without_pose).
    size_t skipped_frames() const { return skipped_; }
    /// What Open decided, for the CLI to print (rectification, skipped frames).
    const std::vector<std::string>& messages() const { return messages_; }

private:
    struct Entry {
        std::string left, right;  ///< image paths
        double time_s{0.0};
        Eigen::Isometry3d T_world_camera{Eigen::Isometry3d::Identity()};  ///< rectified camera
        bool has_pose{true};  ///< false without poses.txt
    };
    PinholeCamera camera_;
    std::string size_source_;  ///< where camera_'s size came from, for error messages
    std::optional<RectifyMaps> maps_;
    std::vector<Entry> frames_;
    size_t skipped_{0};
    std::vector<std::string> messages_;
};

/// Writes a dataset incrementally: images on Add(), times.txt, poses.txt and calib.yaml (pinhole
/// form) on Finish(). The dataset is complete only after Finish().
class DatasetWriter {
public:
    /// Creates dir/left and dir/right; throws InputError when they already hold PNG images or
    /// when the camera is invalid (it needs a size and a positive baseline).
    DatasetWriter(const std::string& dir, const PinholeCamera& camera);
    /// Writes left/NNNNNN.png and right/NNNNNN.png (CV_8UC1 or CV_8UC3, the camera's size);
    /// times must strictly increase.
    void Add(double time_s, const cv::Mat& left, const cv::Mat& right,
             const Eigen::Isometry3d& T_world_camera);
    /// Writes times.txt, poses.txt and calib.yaml.
    void Finish();
    size_t size() const { return times_.size(); }

private:
    std::string dir_;
    PinholeCamera camera_;
    std::vector<double> times_;
    PoseTrack poses_;
};

}  // namespace dynobs
