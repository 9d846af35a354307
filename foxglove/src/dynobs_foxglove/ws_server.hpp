#pragma once
/// A Foxglove WebSocket server (subprotocol foxglove.websocket.v1) for the live view of
/// `dynobs run --foxglove`: it advertises channels and streams what the pipeline publishes to
/// every subscribed client. The sockets run on the server's own thread; Publish only hands a
/// frame to that thread, so a slow or stalled client never slows the pipeline (its frames are
/// dropped above its send-queue limit, and counted).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dynobs_foxglove/protocol.hpp"

namespace dynobs::foxglove {

struct FoxgloveServerOptions {
    std::string address{"127.0.0.1"};  ///< numeric IPv4/IPv6 address to listen on
    int port{8765};                    ///< TCP port, 0..65535; 0: any free port (see Port())
    std::string name{"dynobs"};        ///< the serverInfo name clients show
    /// Bytes queued for one client above which its frames are dropped [bytes].
    std::size_t send_queue_limit_bytes{8u << 20};
    /// Listening on a non-loopback address opens an unauthenticated stream to the network:
    /// allowed only when set (the server then logs a warning).
    bool allow_remote_clients{false};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const FoxgloveServerOptions& options);

/// What one connected client has been sent and what it missed.
struct FoxgloveClientStats {
    std::string remote;               ///< "address:port" of the client
    std::uint64_t frames_sent{0};     ///< messageData frames queued to its socket
    std::uint64_t frames_dropped{0};  ///< frames left out: its send queue was over the limit
};

/// Where the server's warnings and notices go; by default stderr, "foxglove: ..." lines.
using FoxgloveLog = std::function<void(const std::string& line)>;

class FoxgloveServer {
public:
    /// Throws ConfigError when Validate(options) fails. Binds nothing until Start().
    explicit FoxgloveServer(FoxgloveServerOptions options, FoxgloveLog log = {});
    /// Stop().
    ~FoxgloveServer();
    FoxgloveServer(const FoxgloveServer&) = delete;
    FoxgloveServer& operator=(const FoxgloveServer&) = delete;

    /// Binds and starts the server thread. Throws InputError naming the address and port when
    /// it cannot listen (port in use, address not on this host). Once per server.
    void Start();
    /// The port bound (the free port chosen for options.port 0); 0 before Start().
    int Port() const;
    /// "ws://ADDRESS:PORT" (an IPv6 address in brackets) with the port bound, for clients.
    std::string Url() const;
    /// Advertises a channel to the connected clients and to every later one; returns its id.
    /// Throws ConfigError when Validate(channel) fails. Any thread, before or after Start().
    int AddChannel(const Channel& channel);
    /// Queues one message for each client subscribed to the channel; never waits on a socket.
    /// Any thread. Ignored before Start() and after Stop(). timestamp_ns: receive time [ns].
    void Publish(int channel_id, std::uint64_t timestamp_ns, const void* data, std::size_t size);
    /// The same, taking the bytes over instead of copying them.
    void Publish(int channel_id, std::uint64_t timestamp_ns, std::string&& bytes);
    void Publish(int channel_id, std::uint64_t timestamp_ns, const std::string& bytes) {
        Publish(channel_id, timestamp_ns, bytes.data(), bytes.size());
    }
    /// True when a connected client is subscribed to the channel: what is published on a channel
    /// nobody watches need not be built. Any thread; it lags a subscribe by the server thread's
    /// handling of it.
    bool HasSubscribers(int channel_id) const;
    /// Changes options.send_queue_limit_bytes (> 0) for the frames published from now on; any
    /// thread. The live view keeps it at one frame's bytes, so a client is at most that far
    /// behind.
    void SetSendQueueLimit(std::size_t bytes);
    /// The clients connected now (after their handshake), in order of connection.
    std::vector<FoxgloveClientStats> Clients() const;
    /// Closes every connection and joins the server thread. Idempotent.
    void Stop();

private:
    class Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::foxglove
