#include "bag_io.hpp"

#include <filesystem>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/file_magic.hpp"
#include "dynobs/messages/result_content.hpp"
#include "dynobs/messages/stereo_content.hpp"

#ifdef DYNOBS_HAVE_ROS
#include "dynobs_ros/bag_stream.hpp"
#include "dynobs_ros/bag_writer.hpp"
#include "dynobs_ros/results_bag.hpp"
#endif

namespace dynobs::cli {
namespace {

#ifndef DYNOBS_HAVE_ROS
[[noreturn]] void NoRos(const std::string& path) {
    throw InputError(path +
                     ": a ROS bag, and this dynobs was built without ROS support (the ROS "
                     "1 packages were not found when it was configured; "
                     "scripts/install-deps.sh installs them, then configure again)");
}
#endif

}  // namespace

bool IsBagPath(const std::string& path) {
    const std::string ext = ".bag";
    if (path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0)
        return true;
    return StartsWithMagic(path, "#ROSBAG V2.0");
}

const std::vector<std::string>& BagInputOptions() {
    static const std::vector<std::string> names{
        "left-topic",   "right-topic", "left-info-topic", "right-info-topic",
        "people-topic", "world-frame", "rectify",         "max-stereo-dt"};
    return names;
}

std::string ResultsWorldFrame(const FrameStream& stream, const PipelineConfig& config) {
    const std::string& source = config.odometry.source;
    const bool external = source == "external" || (source == "auto" && stream.has_poses());
    if (!external) return kOdometryFrame;
#ifdef DYNOBS_HAVE_ROS
    if (const auto* bag = dynamic_cast<const ros1::BagStream*>(&stream))
        return bag->options().world_frame;
#endif
    return ResultFrames{}.world_frame;
}

void RefuseTheRecording(const std::string& path, const FrameStream& stream,
                        const std::string& option) {
    std::error_code ec;
    if (std::filesystem::equivalent(path, stream.name(), ec))
        throw InputError(path + ": is the recording that this run plays; choose another " + option);
}

RecordingOptions RecordingOptionsFrom(const Args& args) {
    RecordingOptions o;
    o.left_topic = args.Get("left-topic", o.left_topic);
    o.right_topic = args.Get("right-topic", o.right_topic);
    o.left_info_topic = args.Get("left-info-topic", o.left_info_topic);
    o.right_info_topic = args.Get("right-info-topic", o.right_info_topic);
    o.people_topic = args.Get("people-topic", o.people_topic);
    o.world_frame = args.Get("world-frame", o.world_frame);
    o.rectify = args.Has("rectify");
    o.skip_frames_without_pose = args.Has("skip-missing-poses");
    OverrideFromFlag(args, "max-stereo-dt", o, o.max_stereo_dt_s);
    return o;
}

#ifdef DYNOBS_HAVE_ROS

std::unique_ptr<FrameStream> OpenBagStream(const std::string& path, const Args& args) {
    return std::make_unique<ros1::BagStream>(path, RecordingOptionsFrom(args));
}

std::string PassSummary(const FrameStream& stream) {
    const auto* bag = dynamic_cast<const ros1::BagStream*>(&stream);
    return bag ? bag->PassSummary() : "";
}

struct ResultsBagOutput::Impl {
    ros1::ResultsBag bag;
};

ResultsBagOutput::ResultsBagOutput(const std::string& path, const FrameStream& stream,
                                   const PipelineConfig& config, bool force) {
    RefuseTheRecording(path, stream, "--out-bag");
    ros1::ResultsBagOptions options;
    options.world_frame = ResultsWorldFrame(stream, config);
    impl_.reset(new Impl{ros1::ResultsBag(path, options, force)});
}

ResultObserver ResultsBagOutput::Observer() {
    return [this](const StereoFrame& frame, const FrameResult& result, const CostGrid& grid) {
        impl_->bag.Add(frame, result, grid);
    };
}

std::string ResultsBagOutput::Close() {
    impl_->bag.Close();
    return impl_->bag.path() + ": " + std::to_string(impl_->bag.frames()) + " frames of results";
}

struct SimBagOutput::Impl {
    ros1::StereoBagWriter writer;
    ros1::StereoBagOptions options;
    bool people;
};

SimBagOutput::SimBagOutput(const std::string& path, const PinholeCamera& camera, bool compressed,
                           bool people, bool force) {
    ros1::StereoBagOptions options;
    options.compressed = compressed;
    impl_.reset(new Impl{ros1::StereoBagWriter(path, camera, options, force), options, people});
}

FrameObserver SimBagOutput::Observer() {
    return [this](const WrittenFrame& f) {
        impl_->writer.Add(f.rendered->time_s, f.rendered->left, f.rendered->right, f.T_world_camera,
                          impl_->people ? &f.detections : nullptr);
    };
}

std::string SimBagOutput::Close() {
    impl_->writer.Close();
    return std::to_string(impl_->writer.frames()) + " frames: " +
           DescribeRecording(impl_->options, impl_->options.compressed, impl_->people);
}

#else  // no ROS in this build

std::unique_ptr<FrameStream> OpenBagStream(const std::string& path, const Args&) { NoRos(path); }
std::string PassSummary(const FrameStream&) { return ""; }
struct ResultsBagOutput::Impl {};
ResultsBagOutput::ResultsBagOutput(const std::string& path, const FrameStream&,
                                   const PipelineConfig&, bool) {
    NoRos(path);
}
ResultObserver ResultsBagOutput::Observer() { return {}; }
std::string ResultsBagOutput::Close() { return ""; }
struct SimBagOutput::Impl {};
SimBagOutput::SimBagOutput(const std::string& path, const PinholeCamera&, bool, bool, bool) {
    NoRos(path);
}
FrameObserver SimBagOutput::Observer() { return {}; }
std::string SimBagOutput::Close() { return ""; }

#endif

ResultsBagOutput::~ResultsBagOutput() = default;
SimBagOutput::~SimBagOutput() = default;

}  // namespace dynobs::cli
