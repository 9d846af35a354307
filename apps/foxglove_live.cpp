#include "foxglove_live.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <utility>

#include "bag_io.hpp"
#include "dynobs/core/config_error.hpp"
#include "dynobs/io/errors.hpp"

#if defined(DYNOBS_HAVE_FOXGLOVE) && defined(DYNOBS_HAVE_MCAP)
#include "dynobs_foxglove/ws_server.hpp"
#include "dynobs_ros2/results_mcap.hpp"
#endif

namespace dynobs::cli {

namespace {

/// The port of --foxglove (Args' optional value: absent gives the default).
int FoxglovePort(const Args& args) {
    return args.options.count("foxglove") ? args.GetInt("foxglove", kFoxgloveDefaultPort, 0)
                                          : kFoxgloveDefaultPort;
}

bool HasFoxglove(const Args& args) {
    return args.Has("foxglove") || args.options.count("foxglove") > 0;
}

}  // namespace

#if defined(DYNOBS_HAVE_FOXGLOVE) && defined(DYNOBS_HAVE_MCAP)

namespace {

/// A frame's messages never get a send queue below this [bytes]: the first frames, before one
/// frame's size is known, and frames of small topics only.
constexpr std::size_t kMinSendQueueBytes = 256u << 10;

/// The results' ROS 2 messages into the server's channels, one channel per topic, advertised
/// before the first frame so that clients can subscribe to any of them.
class ServerSink : public ros2::MessageSink {
public:
    explicit ServerSink(foxglove::FoxgloveServer& server) : server_(server) {
        for (const ros2::ResultChannel& c : ros2::ResultChannels(ros2::ResultSchemas::kRos2))
            ids_[c.topic] =
                server_.AddChannel({c.topic, c.type.message_encoding, c.type.schema_name,
                                    c.type.SchemaText(), c.type.schema_encoding});
    }
    bool Wants(const std::string& topic) const override {
        return server_.HasSubscribers(ids_.at(topic));
    }
    void WriteBytes(const std::string& topic, const ros2::MessageType&, std::uint64_t time_ns,
                    std::string bytes, bool) override {
        frame_bytes_ += bytes.size();
        server_.Publish(ids_.at(topic), time_ns, std::move(bytes));
    }
    /// The bytes written since the last call.
    std::size_t TakeFrameBytes() { return std::exchange(frame_bytes_, 0); }

private:
    foxglove::FoxgloveServer& server_;
    std::map<std::string, int> ids_;
    std::size_t frame_bytes_{0};
};

foxglove::FoxgloveServerOptions ServerOptions(const Args& args) {
    foxglove::FoxgloveServerOptions options;
    options.port = FoxglovePort(args);
    if (args.options.count("foxglove-address")) {
        options.address = args.options.at("foxglove-address");
        options.allow_remote_clients = true;  // asked for by name: served, with the warning
    }
    options.send_queue_limit_bytes = kMinSendQueueBytes;
    return options;
}

}  // namespace

struct FoxgloveLiveOutput::Impl {
    Impl(const Args& args, const ResultFrames& frames)
        : server(ServerOptions(args)), sink(server), messages(frames, ros2::ResultSchemas::kRos2) {}

    foxglove::FoxgloveServer server;
    ServerSink sink;
    ros2::ResultMessages messages;
    std::size_t frames{0};
    std::size_t bytes{0};
    bool closed{false};
};

FoxgloveLiveOutput::FoxgloveLiveOutput(const Args& args, const FrameStream& stream,
                                       const PipelineConfig& config) {
    if (!HasFoxglove(args)) {
        if (args.options.count("foxglove-address"))
            throw UsageError("--foxglove-address is an option of --foxglove");
        return;
    }
    ResultFrames frames;
    frames.world_frame = ResultsWorldFrame(stream, config);
    try {
        impl_ = std::make_unique<Impl>(args, frames);
    } catch (const ConfigError& e) {
        throw UsageError(std::string("--foxglove: ") + e.what());
    }
    impl_->server.Start();
    std::fprintf(stderr,
                 "dynobs run: Foxglove live view on %s (in Foxglove: Open connection, Foxglove "
                 "WebSocket; docs/ros2.md)\n",
                 impl_->server.Url().c_str());
}

ResultObserver FoxgloveLiveOutput::Observer() {
    if (!impl_) return {};
    return [this](const StereoFrame& frame, const FrameResult& result, const CostGrid& grid) {
        Impl& live = *impl_;
        live.messages.Add(live.sink, frame, result, grid,
                          "--foxglove: frame " + std::to_string(live.frames));
        const std::size_t frame_bytes = live.sink.TakeFrameBytes();
        // A client is kept within one frame (of every subscribed topic) of the newest.
        live.server.SetSendQueueLimit(std::max(frame_bytes, kMinSendQueueBytes));
        live.bytes += frame_bytes;
        ++live.frames;
    };
}

std::string FoxgloveLiveOutput::Close() {
    if (!impl_ || impl_->closed) return "";
    std::string line = "foxglove live view: " + std::to_string(impl_->frames) + " frames, " +
                       std::to_string(impl_->bytes) + " bytes published";
    const std::vector<foxglove::FoxgloveClientStats> clients = impl_->server.Clients();
    for (const foxglove::FoxgloveClientStats& c : clients)
        line += "; client " + c.remote + ": " + std::to_string(c.frames_sent) + " messages sent, " +
                std::to_string(c.frames_dropped) + " dropped";
    impl_->server.Stop();
    impl_->closed = true;
    return line + "\n";
}

#else  // no Foxglove server in this build

struct FoxgloveLiveOutput::Impl {};
FoxgloveLiveOutput::FoxgloveLiveOutput(const Args& args, const FrameStream&,
                                       const PipelineConfig&) {
    if (HasFoxglove(args) || args.options.count("foxglove-address"))
        throw UsageError(
            "--foxglove: this dynobs was built without the Foxglove server (websocketpp, "
            "standalone asio, nlohmann-json, liblz4 and libzstd are needed when it is "
            "configured; scripts/install-deps.sh installs them, then configure again)");
}
ResultObserver FoxgloveLiveOutput::Observer() { return {}; }
std::string FoxgloveLiveOutput::Close() { return ""; }

#endif

FoxgloveLiveOutput::~FoxgloveLiveOutput() = default;

}  // namespace dynobs::cli
