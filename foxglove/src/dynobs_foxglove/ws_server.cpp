#include "dynobs_foxglove/ws_server.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "dynobs/core/config_error.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs_foxglove/subscriptions.hpp"

namespace dynobs::foxglove {
namespace {

using WsServer = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;

/// Client text messages are a few hundred bytes; anything near this is not a Foxglove client.
constexpr std::size_t kMaxClientMessageBytes = 1u << 20;
/// How long Stop() waits for the close handshakes before it stops the sockets outright.
constexpr auto kStopGrace = std::chrono::seconds(2);

/// One connected client, seen only on the server thread.
struct Client {
    std::uint64_t key{0};  ///< order of connection: the key of its stats
    std::string remote;
    ClientSubscriptions subscriptions;
    bool warned_dropping{false};
};

}  // namespace

std::string Validate(const FoxgloveServerOptions& options) {
    asio::error_code ec;
    asio::ip::make_address(options.address, ec);
    if (ec) return "address: '" + options.address + "' is not a numeric IPv4 or IPv6 address";
    if (options.port < 0 || options.port > 65535)
        return "port: must be in 0..65535 (0: any free port), got " + std::to_string(options.port);
    if (options.name.empty()) return "name: must not be empty";
    if (options.send_queue_limit_bytes == 0) return "send_queue_limit_bytes: must be > 0";
    if (!asio::ip::make_address(options.address, ec).is_loopback() && !options.allow_remote_clients)
        return "address: " + options.address +
               " is not loopback: set allow_remote_clients to serve other machines";
    return "";
}

class FoxgloveServer::Impl {
public:
    Impl(FoxgloveServerOptions options, FoxgloveLog log);
    void Start();
    int Port() const { return port_.load(); }
    int AddChannel(const Channel& channel);
    /// Queues `size` bytes for the channel's subscribers; `take` gives them, called only when
    /// they are not dropped at once.
    void Publish(int channel_id, std::uint64_t timestamp_ns, std::size_t size,
                 const std::function<std::string()>& take);
    std::string Url() const;
    bool HasSubscribers(int channel_id) const;
    void SetSendQueueLimit(std::size_t bytes);
    std::vector<FoxgloveClientStats> Clients() const;
    void Stop();

private:
    // Server thread only, from here to the members marked otherwise.
    bool OnValidate(Hdl hdl);
    void OnOpen(Hdl hdl);
    void OnClose(Hdl hdl);
    void OnMessage(Hdl hdl, const WsServer::message_ptr& message);
    void Refuse(Hdl hdl, StatusLevel level, const std::vector<std::string>& refusals);
    void Deliver(std::uint32_t channel_id, std::uint64_t timestamp_ns,
                 const std::shared_ptr<const std::string>& payload, std::size_t size);
    bool SendFrame(WsServer::connection_type& connection, std::uint32_t subscription_id,
                   std::uint64_t timestamp_ns, const std::string& payload);
    void SendText(Hdl hdl, const std::string& text);
    void SendStatus(Hdl hdl, StatusLevel level, const std::string& message);
    void CloseAll();
    void CountFrame(const Client& client, bool dropped);
    void UpdateSubscribed();
    std::string Where() const;

    FoxgloveServerOptions options_;
    FoxgloveLog log_;
    WsServer server_;
    std::map<std::uint32_t, Channel> channels_;
    std::map<Hdl, Client, std::owner_less<Hdl>> clients_;
    std::uint64_t next_client_key_{0};
    bool stopping_{false};

    // Any thread.
    std::thread thread_;
    std::atomic<bool> started_{false};
    std::atomic<bool> running_{false};
    std::atomic<int> port_{0};
    std::atomic<std::uint32_t> next_channel_id_{1};
    /// Payload bytes handed to the server thread that it has not yet queued to the clients.
    std::atomic<std::size_t> pending_bytes_{0};
    std::atomic<std::size_t> send_queue_limit_bytes_;
    mutable std::mutex subscribed_mutex_;
    std::set<std::uint32_t> subscribed_;  ///< channels with at least one subscriber
    mutable std::mutex stats_mutex_;
    std::map<std::uint64_t, FoxgloveClientStats> stats_;
    std::mutex done_mutex_;
    std::condition_variable done_;
    bool thread_done_{false};
};

FoxgloveServer::Impl::Impl(FoxgloveServerOptions options, FoxgloveLog log)
    : options_(std::move(options)),
      log_(std::move(log)),
      send_queue_limit_bytes_(options_.send_queue_limit_bytes) {
    ThrowIfInvalid("foxglove", Validate(options_));
    // websocketpp's _htonll decides the byte order into a function-static int on its first call,
    // unsynchronised (zaphoyd/websocketpp issue 1027, open; ThreadSanitizer reports it where two
    // threads frame their first long message at once, here the server's and a client's in the
    // tests). Its first call is made here, before any thread of the server or of a client exists.
    websocketpp::lib::net::_htonll(0);
    if (!log_)
        log_ = [](const std::string& line) {
            std::fprintf(stderr, "foxglove: %s\n", line.c_str());
        };
    server_.clear_access_channels(websocketpp::log::alevel::all);
    server_.clear_error_channels(websocketpp::log::elevel::all);
    server_.init_asio();
    server_.set_reuse_addr(true);
    server_.set_max_message_size(kMaxClientMessageBytes);
    server_.set_open_handshake_timeout(2000);
    server_.set_close_handshake_timeout(1000);
    server_.set_socket_init_handler([](Hdl, asio::ip::tcp::socket& socket) {
        asio::error_code ec;
        socket.set_option(asio::ip::tcp::no_delay(true), ec);  // a live view: latency first
    });
    server_.set_validate_handler([this](Hdl hdl) { return OnValidate(hdl); });
    server_.set_open_handler([this](Hdl hdl) { OnOpen(hdl); });
    server_.set_close_handler([this](Hdl hdl) { OnClose(hdl); });
    server_.set_message_handler(
        [this](Hdl hdl, WsServer::message_ptr message) { OnMessage(hdl, message); });
}

std::string FoxgloveServer::Impl::Where() const {
    const bool v6 = options_.address.find(':') != std::string::npos;
    return (v6 ? "[" + options_.address + "]" : options_.address) + ":" +
           std::to_string(port_.load() != 0 ? port_.load() : options_.port);
}

std::string FoxgloveServer::Impl::Url() const { return "ws://" + Where(); }

void FoxgloveServer::Impl::Start() {
    if (started_.exchange(true)) throw std::logic_error("FoxgloveServer::Start called twice");
    asio::error_code ec;
    const asio::ip::address address = asio::ip::make_address(options_.address);
    server_.listen(asio::ip::tcp::endpoint(address, static_cast<unsigned short>(options_.port)),
                   ec);
    if (!ec) server_.start_accept(ec);
    if (ec) throw InputError("foxglove server " + Where() + ": cannot listen: " + ec.message());
    port_ = server_.get_local_endpoint(ec).port();
    if (!address.is_loopback())
        log_("warning: listening on " + Where() +
             ": any machine that reaches it can watch, there is no authentication");
    running_ = true;
    thread_ = std::thread([this] {
        try {
            server_.run();
        } catch (const std::exception& e) {
            log_(std::string("error: the server thread stopped: ") + e.what());
        }
        std::lock_guard<std::mutex> lock(done_mutex_);
        thread_done_ = true;
        done_.notify_all();
    });
}

int FoxgloveServer::Impl::AddChannel(const Channel& channel) {
    ThrowIfInvalid("foxglove", Validate(channel));
    const std::uint32_t id = next_channel_id_++;
    asio::post(server_.get_io_service(), [this, id, channel] {
        channels_[id] = channel;
        const std::string advertise = EncodeAdvertise({{id, channel}});
        for (const auto& [hdl, client] : clients_) SendText(hdl, advertise);
    });
    return static_cast<int>(id);
}

void FoxgloveServer::Impl::Publish(int channel_id, std::uint64_t timestamp_ns, std::size_t size,
                                   const std::function<std::string()>& take) {
    if (channel_id < 1 || static_cast<std::uint32_t>(channel_id) >= next_channel_id_.load())
        throw std::out_of_range("FoxgloveServer::Publish: no channel " +
                                std::to_string(channel_id));
    if (!running_.load()) return;
    // A null payload tells the server thread to count a drop for each subscriber: the thread
    // is this far behind, so the bytes are not even taken.
    std::shared_ptr<const std::string> payload;
    if (pending_bytes_.load() <= send_queue_limit_bytes_.load()) {
        payload = std::make_shared<const std::string>(take());
        pending_bytes_ += size;
    }
    const auto channel = static_cast<std::uint32_t>(channel_id);
    asio::post(server_.get_io_service(), [this, channel, timestamp_ns, payload, size] {
        Deliver(channel, timestamp_ns, payload, size);
    });
}

std::vector<FoxgloveClientStats> FoxgloveServer::Impl::Clients() const {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    std::vector<FoxgloveClientStats> clients;
    for (const auto& [key, stats] : stats_) clients.push_back(stats);
    return clients;
}

void FoxgloveServer::Impl::Stop() {
    if (!running_.exchange(false)) return;
    asio::post(server_.get_io_service(), [this] { CloseAll(); });
    std::unique_lock<std::mutex> lock(done_mutex_);
    if (!done_.wait_for(lock, kStopGrace, [this] { return thread_done_; })) {
        log_("warning: clients did not close within 2 s: their connections are cut");
        server_.stop();
    }
    lock.unlock();
    thread_.join();
}

void FoxgloveServer::Impl::CloseAll() {
    stopping_ = true;
    asio::error_code ec;
    server_.stop_listening(ec);
    for (const auto& [hdl, client] : clients_)
        server_.close(hdl, websocketpp::close::status::going_away, "server stopping", ec);
}

bool FoxgloveServer::Impl::OnValidate(Hdl hdl) {
    const WsServer::connection_ptr connection = server_.get_con_from_hdl(hdl);
    for (const std::string& protocol : connection->get_requested_subprotocols()) {
        if (protocol != kSubprotocol) continue;
        connection->select_subprotocol(protocol);
        return true;
    }
    log_("refused " + connection->get_remote_endpoint() + ": it did not offer subprotocol " +
         kSubprotocol);
    connection->set_body(std::string("this server speaks only ") + kSubprotocol + "\n");
    return false;
}

void FoxgloveServer::Impl::OnOpen(Hdl hdl) {
    const WsServer::connection_ptr connection = server_.get_con_from_hdl(hdl);
    asio::error_code ec;
    if (stopping_) {
        connection->close(websocketpp::close::status::going_away, "server stopping", ec);
        return;
    }
    Client client;
    client.key = next_client_key_++;
    client.remote = connection->get_remote_endpoint();
    {
        std::lock_guard<std::mutex> lock(stats_mutex_);
        stats_[client.key].remote = client.remote;
    }
    clients_.emplace(hdl, client);
    std::vector<AdvertisedChannel> channels;
    for (const auto& [id, channel] : channels_) channels.push_back({id, channel});
    SendText(hdl, EncodeServerInfo(options_.name));
    SendText(hdl, EncodeAdvertise(channels));  // "at least one Advertise" on connection
}

void FoxgloveServer::Impl::OnClose(Hdl hdl) {
    const auto it = clients_.find(hdl);
    if (it == clients_.end()) return;
    FoxgloveClientStats stats;
    {
        std::lock_guard<std::mutex> lock(stats_mutex_);
        stats = stats_[it->second.key];
        stats_.erase(it->second.key);
    }
    if (stats.frames_dropped > 0)
        log_("client " + stats.remote + " left: " + std::to_string(stats.frames_sent) +
             " frames sent, " + std::to_string(stats.frames_dropped) +
             " dropped (it read too slowly)");
    clients_.erase(it);
    UpdateSubscribed();
}

void FoxgloveServer::Impl::OnMessage(Hdl hdl, const WsServer::message_ptr& message) {
    const auto it = clients_.find(hdl);
    if (it == clients_.end()) return;
    if (message->get_opcode() != websocketpp::frame::opcode::text) {
        SendStatus(hdl, StatusLevel::kWarning,
                   "binary client messages are not supported (no clientPublish, no services)");
        return;
    }
    const ClientRequest request = DecodeClientRequest(message->get_payload());
    switch (request.kind) {
        case ClientRequest::Kind::kSubscribe:
            Refuse(hdl, StatusLevel::kError,
                   it->second.subscriptions.Subscribe(request.subscriptions, channels_));
            UpdateSubscribed();
            break;
        case ClientRequest::Kind::kUnsubscribe:
            Refuse(hdl, StatusLevel::kWarning,
                   it->second.subscriptions.Unsubscribe(request.subscription_ids));
            UpdateSubscribed();
            break;
        case ClientRequest::Kind::kUnsupported:
            SendStatus(hdl, StatusLevel::kWarning, "unsupported op '" + request.op + "' ignored");
            break;
        case ClientRequest::Kind::kInvalid:
            SendStatus(hdl, StatusLevel::kError, "message ignored: " + request.error);
            break;
    }
}

void FoxgloveServer::Impl::Refuse(Hdl hdl, StatusLevel level,
                                  const std::vector<std::string>& refusals) {
    for (const std::string& refusal : refusals) SendStatus(hdl, level, refusal);
}

void FoxgloveServer::Impl::Deliver(std::uint32_t channel_id, std::uint64_t timestamp_ns,
                                   const std::shared_ptr<const std::string>& payload,
                                   std::size_t size) {
    if (payload) pending_bytes_ -= size;
    for (auto& [hdl, client] : clients_) {
        const std::optional<std::uint32_t> subscription =
            client.subscriptions.SubscriptionFor(channel_id);
        asio::error_code ec;
        const WsServer::connection_ptr connection = server_.get_con_from_hdl(hdl, ec);
        if (!subscription || ec || connection->get_state() != websocketpp::session::state::open)
            continue;    // closing: the frame is neither sent nor dropped
        if (!payload) {  // dropped in Publish: this thread was that far behind
            CountFrame(client, true);
            continue;
        }
        const std::size_t limit = send_queue_limit_bytes_.load();
        if (connection->get_buffered_amount() > limit) {
            CountFrame(client, true);
            if (!client.warned_dropping)
                log_("warning: client " + client.remote + " reads too slowly: dropping frames " +
                     "(over " + std::to_string(limit) + " bytes queued)");
            client.warned_dropping = true;
            continue;
        }
        CountFrame(client, !SendFrame(*connection, *subscription, timestamp_ns, *payload));
    }
}

bool FoxgloveServer::Impl::SendFrame(WsServer::connection_type& connection,
                                     std::uint32_t subscription_id, std::uint64_t timestamp_ns,
                                     const std::string& payload) {
    const auto header = EncodeMessageDataHeader(subscription_id, timestamp_ns);
    const WsServer::message_ptr message =
        connection.get_message(websocketpp::frame::opcode::binary, header.size() + payload.size());
    message->append_payload(header.data(), header.size());
    message->append_payload(payload);
    return !connection.send(message);
}

void FoxgloveServer::Impl::UpdateSubscribed() {
    std::set<std::uint32_t> subscribed;
    for (const auto& [hdl, client] : clients_)
        for (const auto& [channel, subscription] : client.subscriptions.ByChannel())
            subscribed.insert(channel);
    std::lock_guard<std::mutex> lock(subscribed_mutex_);
    subscribed_.swap(subscribed);
}

bool FoxgloveServer::Impl::HasSubscribers(int channel_id) const {
    std::lock_guard<std::mutex> lock(subscribed_mutex_);
    return channel_id > 0 && subscribed_.count(static_cast<std::uint32_t>(channel_id)) > 0;
}

void FoxgloveServer::Impl::SetSendQueueLimit(std::size_t bytes) {
    if (bytes == 0) throw std::invalid_argument("FoxgloveServer::SetSendQueueLimit: 0 bytes");
    send_queue_limit_bytes_ = bytes;
}

void FoxgloveServer::Impl::CountFrame(const Client& client, bool dropped) {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    FoxgloveClientStats& stats = stats_[client.key];
    ++(dropped ? stats.frames_dropped : stats.frames_sent);
}

void FoxgloveServer::Impl::SendText(Hdl hdl, const std::string& text) {
    asio::error_code ec;
    server_.send(hdl, text, websocketpp::frame::opcode::text, ec);  // closing: nothing to do
}

void FoxgloveServer::Impl::SendStatus(Hdl hdl, StatusLevel level, const std::string& message) {
    SendText(hdl, EncodeStatus(level, message));
}

FoxgloveServer::FoxgloveServer(FoxgloveServerOptions options, FoxgloveLog log)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(log))) {}
FoxgloveServer::~FoxgloveServer() { impl_->Stop(); }
void FoxgloveServer::Start() { impl_->Start(); }
int FoxgloveServer::Port() const { return impl_->Port(); }
int FoxgloveServer::AddChannel(const Channel& channel) { return impl_->AddChannel(channel); }
void FoxgloveServer::Publish(int channel_id, std::uint64_t timestamp_ns, const void* data,
                             std::size_t size) {
    impl_->Publish(channel_id, timestamp_ns, size,
                   [&] { return std::string(static_cast<const char*>(data), size); });
}
void FoxgloveServer::Publish(int channel_id, std::uint64_t timestamp_ns, std::string&& bytes) {
    const std::size_t size = bytes.size();
    impl_->Publish(channel_id, timestamp_ns, size, [&] { return std::move(bytes); });
}
std::string FoxgloveServer::Url() const { return impl_->Url(); }
bool FoxgloveServer::HasSubscribers(int channel_id) const {
    return impl_->HasSubscribers(channel_id);
}
void FoxgloveServer::SetSendQueueLimit(std::size_t bytes) { impl_->SetSendQueueLimit(bytes); }
std::vector<FoxgloveClientStats> FoxgloveServer::Clients() const { return impl_->Clients(); }
void FoxgloveServer::Stop() { impl_->Stop(); }

}  // namespace dynobs::foxglove
