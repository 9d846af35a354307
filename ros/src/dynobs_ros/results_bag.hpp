#pragma once
/// The results of a run as a ROS 1 bag (`dynobs run ... --out-bag RESULTS.bag`), for RViz or
/// Foxglove: per frame, stamped with the image time and in the world frame, the messages the
/// node publishes (result_messages.hpp) and the camera's pose on /tf (docs/ros.md, "Bags").
#include <string>
#include <vector>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs_ros/bag_file.hpp"
#include "dynobs_ros/result_messages.hpp"

namespace dynobs::ros1 {

/// The world of poses that the stereo odometry made (the node's default ~odometry_frame).
using dynobs::kOdometryFrame;

/// The frames of the results (world, camera) and the trails' time.
using ResultsBagOptions = ResultFrames;

/// The topics of a results bag, in the order written per frame (ResultTopics).
inline const std::vector<std::string>& ResultsBagTopics() { return ResultTopics(); }

class ResultsBag {
public:
    /// Claims `path` as BagFile does (`replace`: --force); chunks LZ4-compressed.
    ResultsBag(const std::string& path, const ResultsBagOptions& options, bool replace);
    /// One frame's results and the cost grid after it: every topic of ResultsBagTopics, /tf
    /// only where the frame has a pose (not a skipped frame, not while the odometry
    /// initialises).
    void Add(const StereoFrame& frame, const FrameResult& result, const CostGrid& grid);
    /// Completes the bag under its name.
    void Close() { file_.Close(); }
    size_t frames() const { return frames_; }
    const std::string& path() const { return file_.path(); }

private:
    BagFile file_;
    ResultsBagOptions options_;
    ResultMarkers markers_;
    size_t frames_{0};
};

}  // namespace dynobs::ros1
