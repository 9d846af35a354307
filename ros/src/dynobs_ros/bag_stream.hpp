#pragma once
/// A ROS 1 bag read directly with librosbag (no roscore) as a FrameStream: `dynobs run X.bag`
/// plays it as it plays a dataset folder (docs/ros.md, "Bags"). Left and right images are
/// paired by header stamp while the bag streams by in record order; camera_info gives the
/// camera, /tf and /tf_static the poses, an optional topic the people boxes.
#include <memory>
#include <string>
#include <vector>

#include "dynobs/io/dataset.hpp"
#include "dynobs/io/frame_stream.hpp"
#include "dynobs/io/stereo_recording.hpp"

namespace dynobs::ros1 {

/// The options of a bag (stereo_recording.hpp, shared with ROS 2 recordings); Validate(options)
/// is dynobs::Validate.
using BagOptions = RecordingOptions;

class BagStream final : public FrameStream {
public:
    /// Opens the bag, checks its topics and their types, reads both camera_info, /tf,
    /// /tf_static and the people boxes, and reads up to the first stereo pair. Throws
    /// InputError "BAG: ..." naming the topic: a missing, unreadable or corrupt file, a topic
    /// that is not in the bag (the message lists its image topics) or has the wrong type, no
    /// camera_info, inconsistent camera_info, images that never pair, an image whose size is
    /// not its camera_info's, a first frame without a pose.
    BagStream(const std::string& bag_path, const BagOptions& options);
    ~BagStream() override;

    std::optional<StereoFrame> Next() override;
    void Rewind() override;
    /// The left topic's message count: frames whose images do not pair are not played.
    size_t expected_frames() const override;
    const PinholeCamera& camera() const override;
    bool has_poses() const override;
    std::vector<std::string> messages() const override;
    const std::string& name() const override;
    /// What the pass so far left out: images without a partner, frames without a pose.
    std::string PassSummary() const;
    const BagOptions& options() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::ros1
