#include "mcap_output.hpp"

#include "bag_io.hpp"
#include "dynobs/io/errors.hpp"

#ifdef DYNOBS_HAVE_MCAP
#include "dynobs_ros2/results_mcap.hpp"
#include "dynobs_ros2/stereo_mcap.hpp"
#endif

namespace dynobs::cli {

#ifdef DYNOBS_HAVE_MCAP

struct ResultsMcapOutput::Impl {
    std::unique_ptr<ros2::ResultsMcap> ros;       ///< --out-mcap
    std::unique_ptr<ros2::ResultsMcap> foxglove;  ///< --out-foxglove
};

ResultsMcapOutput::ResultsMcapOutput(const Args& args, const FrameStream& stream,
                                     const PipelineConfig& config)
    : impl_(std::make_unique<Impl>()) {
    ResultFrames frames;
    frames.world_frame = ResultsWorldFrame(stream, config);
    const bool force = args.Has("force");
    if (args.options.count("out-mcap")) {
        const std::string& path = args.options.at("out-mcap");
        RefuseTheRecording(path, stream, "--out-mcap");
        impl_->ros = std::make_unique<ros2::ResultsMcap>(path, frames, force);
    }
    if (args.options.count("out-foxglove")) {
        const std::string& path = args.options.at("out-foxglove");
        RefuseTheRecording(path, stream, "--out-foxglove");
        impl_->foxglove = std::make_unique<ros2::ResultsMcap>(path, frames, force,
                                                              ros2::ResultSchemas::kFoxglove);
    }
}

ResultObserver ResultsMcapOutput::Observer() {
    if (!impl_->ros && !impl_->foxglove) return {};
    return [this](const StereoFrame& frame, const FrameResult& result, const CostGrid& grid) {
        if (impl_->ros) impl_->ros->Add(frame, result, grid);
        if (impl_->foxglove) impl_->foxglove->Add(frame, result, grid);
    };
}

std::string ResultsMcapOutput::Close() {
    std::string lines;
    const auto line = [&](const std::string& path, size_t frames, const char* schemas) {
        lines += "results recording " + path + ": " + std::to_string(frames) +
                 " frames of results (" + schemas + ")\n";
    };
    if (impl_->ros) {
        impl_->ros->Close();
        line(impl_->ros->path(), impl_->ros->frames(), "ROS 2");
    }
    if (impl_->foxglove) {
        impl_->foxglove->Close();
        line(impl_->foxglove->path(), impl_->foxglove->frames(), "Foxglove schemas");
    }
    return lines;
}

struct SimMcapOutput::Impl {
    ros2::StereoMcapWriter writer;
    ros2::StereoMcapOptions options;
    bool people;
};

SimMcapOutput::SimMcapOutput(const std::string& path, const PinholeCamera& camera, bool compressed,
                             bool people, bool force) {
    ros2::StereoMcapOptions options;
    options.compressed = compressed;
    impl_.reset(new Impl{ros2::StereoMcapWriter(path, camera, options, force), options, people});
}

FrameObserver SimMcapOutput::Observer() {
    return [this](const WrittenFrame& f) {
        impl_->writer.Add(f.rendered->time_s, f.rendered->left, f.rendered->right, f.T_world_camera,
                          impl_->people ? &f.detections : nullptr);
    };
}

std::string SimMcapOutput::Close() {
    impl_->writer.Close();
    return std::to_string(impl_->writer.frames()) + " frames (ROS 2, MCAP): " +
           DescribeRecording(impl_->options, impl_->options.compressed, impl_->people);
}

#else  // no MCAP in this build

namespace {
[[noreturn]] void NoMcap(const std::string& path) {
    throw InputError(path +
                     ": an MCAP file, and this dynobs was built without MCAP support (liblz4 "
                     "and libzstd were not found when it was configured; "
                     "scripts/install-deps.sh installs them, then configure again)");
}
}  // namespace

struct ResultsMcapOutput::Impl {};
ResultsMcapOutput::ResultsMcapOutput(const Args& args, const FrameStream&, const PipelineConfig&) {
    for (const char* flag : {"out-mcap", "out-foxglove"})
        if (args.options.count(flag)) NoMcap(args.options.at(flag));
}
ResultObserver ResultsMcapOutput::Observer() { return {}; }
std::string ResultsMcapOutput::Close() { return ""; }
struct SimMcapOutput::Impl {};
SimMcapOutput::SimMcapOutput(const std::string& path, const PinholeCamera&, bool, bool, bool) {
    NoMcap(path);
}
FrameObserver SimMcapOutput::Observer() { return {}; }
std::string SimMcapOutput::Close() { return ""; }

#endif

ResultsMcapOutput::~ResultsMcapOutput() = default;
SimMcapOutput::~SimMcapOutput() = default;

}  // namespace dynobs::cli
