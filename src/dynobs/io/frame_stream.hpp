#pragma once
/// A recorded stereo sequence read front to back: a dataset folder (DatasetStream) or, where
/// dynobs is built with ROS, a ROS bag (ros/, BagStream). `dynobs run` plays either the same way.
#include <optional>
#include <string>
#include <vector>

#include "dynobs/io/dataset.hpp"

namespace dynobs {

class FrameStream {
public:
    virtual ~FrameStream() = default;
    /// The next frame in time order (rectified, with its pose where the recording has one), or
    /// nullopt at the end. Throws InputError naming the file and what is wrong in it.
    virtual std::optional<StereoFrame> Next() = 0;
    /// Back to the first frame, for a looped run.
    virtual void Rewind() = 0;
    /// Frames in one pass (an upper bound where pairing may drop some), for the progress bar.
    virtual size_t expected_frames() const = 0;
    /// The rectified left camera at full resolution.
    virtual const PinholeCamera& camera() const = 0;
    /// True when the frames carry external poses (poses.txt, tf).
    virtual bool has_poses() const = 0;
    /// What opening decided (rectification, skipped frames, topics), for the front end to print.
    virtual std::vector<std::string> messages() const = 0;
    /// The folder or file, for messages.
    virtual const std::string& name() const = 0;
};

/// A dataset folder (docs/dataset-format.md) as a FrameStream.
class DatasetStream : public FrameStream {
public:
    /// StereoDataset::Open (throws InputError).
    DatasetStream(const std::string& dir, const DatasetOptions& options)
        : dir_(dir), dataset_(StereoDataset::Open(dir, options)) {}
    std::optional<StereoFrame> Next() override {
        if (next_ >= dataset_.size()) return std::nullopt;
        return dataset_.Frame(next_++);
    }
    void Rewind() override { next_ = 0; }
    size_t expected_frames() const override { return dataset_.size(); }
    const PinholeCamera& camera() const override { return dataset_.camera(); }
    bool has_poses() const override { return dataset_.has_poses(); }
    std::vector<std::string> messages() const override { return dataset_.messages(); }
    const std::string& name() const override { return dir_; }

private:
    std::string dir_;
    StereoDataset dataset_;
    size_t next_{0};
};

}  // namespace dynobs
