#pragma once
/// The live view of `dynobs run --foxglove [PORT]` (docs/ros2.md, "Live view in Foxglove"): a
/// Foxglove WebSocket server (foxglove.websocket.v1) that streams each frame's results as they
/// are produced, in the ROS 2 messages of --out-mcap: tracks, markers, the four cost layers,
/// the classified cloud, the overlay and the camera's tf. A message is built only while a client
/// is subscribed to its topic; a client is kept at most one frame's bytes behind, its frames
/// dropped beyond that, so a slow viewer never slows the pipeline. The header is free of the
/// server; in a build without it (websocketpp, asio or nlohmann-json missing, or no MCAP) the
/// option is refused with the reason.
#include <memory>
#include <string>

#include "args.hpp"
#include "dynobs/io/frame_stream.hpp"
#include "dynobs/report/run_dataset.hpp"

namespace dynobs::cli {

/// The port when --foxglove is given without one (Foxglove's default connection URL).
inline constexpr int kFoxgloveDefaultPort = 8765;

class FoxgloveLiveOutput {
public:
    /// Starts the server when `args` has --foxglove [PORT] (0: any free port), on
    /// --foxglove-address (default 127.0.0.1; another address is served only when given, with a
    /// warning), and prints its URL on stderr. The results are in ResultsWorldFrame's world.
    /// InputError naming the address and port when it cannot listen. Without the option:
    /// nothing.
    FoxgloveLiveOutput(const Args& args, const FrameStream& stream, const PipelineConfig& config);
    /// Stops the server.
    ~FoxgloveLiveOutput();
    /// Empty without --foxglove.
    ResultObserver Observer();
    /// Stops the server; returns a line of what it published and what each client got, or ""
    /// without --foxglove.
    std::string Close();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::cli
