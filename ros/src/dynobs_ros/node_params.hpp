#pragma once
/// The node's parameters. Every config key of the one key table (config/README.md) is a private
/// parameter of the same path, sections as namespaces: stereo.num_disparities is
/// ~stereo/num_disparities, so that `<rosparam command="load" file="config.yaml"/>` in a launch
/// file loads a dynobs config file unchanged. They are checked by the CLI's own loader
/// (LoadConfigFromString): the same types, ranges, unknown-key suggestions and messages. The
/// node's own parameters (topics, frames, synchronisation) are NodeOptions.
#include <XmlRpcValue.h>

#include <string>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs::ros1 {

/// What the node does beyond the pipeline; each field is the private parameter of its name.
struct NodeOptions {
    /// tf frame the poses are looked up in (world_frame -> the left image's optical frame at
    /// the image stamp). Empty: no tf; the pipeline's stereo odometry estimates the poses.
    std::string world_frame;
    /// Frame of the outputs when world_frame is empty: the stereo odometry's world (ground
    /// plane below the first camera), broadcast as output_frame -> camera on /tf.
    std::string odometry_frame{"dynobs_odom"};
    double tf_timeout_s{0.1};  ///< how long a frame waits for its transform [s]
    bool rectify{false};       ///< the images are raw: rectify with camera_info's K, D, R, P
    bool compressed{false};    ///< subscribe to <image>/compressed (sensor_msgs/CompressedImage)
    /// Pair left and right by the nearest stamps within max_stereo_dt_s (message_filters'
    /// ApproximateTime); false: equal stamps only (ExactTime).
    bool approximate_sync{false};
    double max_stereo_dt_s{0.005};  ///< ApproximateTime's largest stamp difference [s]
    int queue_size{5};              ///< queue of each synchronised subscriber [messages]
    /// Subscribe to `people` (dynobs_msgs/ImageBoxArray) and use those boxes, matched to the
    /// left image by stamp, instead of the config's detector.
    bool use_people_topic{false};
    double trail_s{5.0};  ///< the markers' trails cover this time [s]
};

/// Empty string if valid, else "~field: message".
std::string Validate(const NodeOptions& options);

/// The node's options and config from the private parameters `tree` (the value of the node's
/// private namespace, a struct; ros::NodeHandle("~").getParam("", tree) or empty).
/// `node_name` names the parameters in messages. A config key not given keeps its default,
/// except cost_grid.rolling, which the node sets to "on". Throws InputError naming the
/// parameter for a wrong type, a bad value or an unknown parameter (with the closest key).
struct NodeParams {
    NodeOptions options;
    PipelineConfig config;
};
NodeParams ParamsFromTree(const XmlRpc::XmlRpcValue& tree, const std::string& node_name);

}  // namespace dynobs::ros1
