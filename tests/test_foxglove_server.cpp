// The Foxglove WebSocket server (foxglove/): the protocol's messages as the spec
// (foxglove/ws-protocol docs/spec.md) lays them out, then the server over loopback with a real
// websocketpp client per test, on a free port.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include "dynobs/core/config_error.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs_foxglove/protocol.hpp"
#include "dynobs_foxglove/subscriptions.hpp"
#include "dynobs_foxglove/ws_server.hpp"

namespace dynobs::foxglove {
namespace {

using nlohmann::json;
using std::chrono::seconds;

Channel TracksChannel() {
    return {"/dynobs/tracks", "json", "dynobs.Tracks", R"({"type":"object"})", "jsonschema"};
}

std::uint64_t LittleEndian(const std::string& bytes, std::size_t offset, int count) {
    std::uint64_t value = 0;
    for (int i = 0; i < count; ++i)
        value |= std::uint64_t{static_cast<std::uint8_t>(bytes[offset + i])} << (8 * i);
    return value;
}

/// A Foxglove client for the tests: websocketpp on its own thread, every text message parsed
/// and every binary frame kept, in order, for the test to wait on.
class TestClient {
public:
    using WsClient = websocketpp::client<websocketpp::config::asio_client>;

    /// receive_buffer_bytes > 0: a small socket receive buffer (a slow reader fills sooner).
    explicit TestClient(int receive_buffer_bytes = 0) {
        ws_.clear_access_channels(websocketpp::log::alevel::all);
        ws_.clear_error_channels(websocketpp::log::elevel::all);
        ws_.init_asio();
        ws_.set_open_handler([this, receive_buffer_bytes](websocketpp::connection_hdl hdl) {
            if (receive_buffer_bytes > 0)  // the socket exists only once connected
                ws_.get_con_from_hdl(hdl)->get_socket().set_option(
                    asio::socket_base::receive_buffer_size(receive_buffer_bytes));
            SetState(State::kOpen);
        });
        ws_.set_fail_handler([this](auto) { SetState(State::kFailed); });
        ws_.set_close_handler([this](websocketpp::connection_hdl hdl) {
            close_code_ = ws_.get_con_from_hdl(hdl)->get_remote_close_code();
            SetState(State::kClosed);
        });
        ws_.set_message_handler([this](auto, WsClient::message_ptr message) {
            std::unique_lock<std::mutex> lock(mutex_);
            if (message->get_opcode() == websocketpp::frame::opcode::text)
                texts_.push_back(json::parse(message->get_payload()));
            else
                frames_.push_back(message->get_payload());
            changed_.notify_all();
            // A stalled client holds its thread here: its socket is not read until Resume().
            changed_.wait(lock, [this] { return !stalled_; });
        });
    }
    ~TestClient() {
        Resume();
        if (connection_)  // on the client's own thread, which may be closing it already
            asio::post(ws_.get_io_service(), [this] {
                std::error_code ec;
                connection_->close(websocketpp::close::status::normal, "", ec);
            });
        if (thread_.joinable()) thread_.join();
    }

    /// Connects offering `subprotocol` (none if empty); true once open, false if refused.
    bool Connect(int port, const std::string& subprotocol = kSubprotocol) {
        std::error_code ec;
        connection_ = ws_.get_connection("ws://127.0.0.1:" + std::to_string(port), ec);
        if (ec) return false;
        if (!subprotocol.empty()) connection_->add_subprotocol(subprotocol);
        ws_.connect(connection_);
        thread_ = std::thread([this] { ws_.run(); });
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait_for(lock, seconds(10), [this] { return state_ != State::kConnecting; });
        return state_ == State::kOpen;
    }
    /// The subprotocol the server chose, from its handshake response.
    std::string Subprotocol() const {
        return connection_->get_response_header("Sec-WebSocket-Protocol");
    }
    void Send(const json& message) { connection_->send(message.dump()); }
    /// From the next message on, the client stops reading its socket until Resume().
    void Stall() { SetStalled(true); }
    void Resume() { SetStalled(false); }

    /// The next text message not yet taken (waits up to 10 s; null on timeout).
    json NextText() {
        std::unique_lock<std::mutex> lock(mutex_);
        if (!changed_.wait_for(lock, seconds(10), [this] { return !texts_.empty(); })) return {};
        json message = texts_.front();
        texts_.pop_front();
        return message;
    }
    /// The next text message with op `op`, skipping others.
    json NextText(const std::string& op) {
        for (json message = NextText(); !message.is_null(); message = NextText())
            if (message["op"] == op) return message;
        return {};
    }
    /// Sends an op the server does not know and waits for its status reply: the server handles
    /// one client's messages in order, so everything sent before has been acted on.
    void Barrier() {
        Send({{"op", "barrier"}});
        const json status = NextText("status");
        ASSERT_NE(status["message"].get<std::string>().find("barrier"), std::string::npos);
    }
    /// The first `count` binary frames (waits up to 10 s for them; fewer on timeout).
    std::vector<std::string> Frames(std::size_t count) {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait_for(lock, seconds(10), [&] { return frames_.size() >= count; });
        return {frames_.begin(), frames_.begin() + std::min(count, frames_.size())};
    }
    /// How many binary frames have come, once there are `count` (or after 10 s).
    std::size_t WaitFrameCount(std::size_t count) {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait_for(lock, seconds(10), [&] { return frames_.size() >= count; });
        return frames_.size();
    }
    /// Waits for the server to close the connection; its close code (0 on timeout).
    int WaitClosed() {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait_for(lock, seconds(10), [this] { return state_ == State::kClosed; });
        return state_ == State::kClosed ? close_code_ : 0;
    }

private:
    enum class State { kConnecting, kOpen, kFailed, kClosed };
    void SetStalled(bool stalled) {
        std::lock_guard<std::mutex> lock(mutex_);
        stalled_ = stalled;
        changed_.notify_all();
    }
    void SetState(State state) {
        std::lock_guard<std::mutex> lock(mutex_);
        state_ = state;
        changed_.notify_all();
    }

    WsClient ws_;
    WsClient::connection_ptr connection_;
    std::thread thread_;
    std::mutex mutex_;
    std::condition_variable changed_;
    State state_{State::kConnecting};
    int close_code_{0};
    bool stalled_{false};
    std::deque<json> texts_;
    std::deque<std::string> frames_;
};

/// A started server on a free loopback port, its log lines kept.
struct Fixture {
    explicit Fixture(std::size_t send_queue_limit_bytes = 8u << 20) {
        FoxgloveServerOptions options;
        options.port = 0;
        options.name = "test-server";
        options.send_queue_limit_bytes = send_queue_limit_bytes;
        server = std::make_unique<FoxgloveServer>(options, [this](const std::string& line) {
            std::lock_guard<std::mutex> lock(log_mutex);
            log.push_back(line);
        });
    }
    std::string Log() {
        std::lock_guard<std::mutex> lock(log_mutex);
        std::string all;
        for (const std::string& line : log) all += line + "\n";
        return all;
    }
    std::mutex log_mutex;
    std::vector<std::string> log;
    std::unique_ptr<FoxgloveServer> server;  // last: stopped before the log it writes to goes
};

json SubscribeMessage(std::uint32_t id, int channel_id) {
    return {{"op", "subscribe"}, {"subscriptions", {{{"id", id}, {"channelId", channel_id}}}}};
}

/// Subscription id, timestamp and payload of a messageData frame.
struct Frame {
    std::uint32_t subscription_id{0};
    std::uint64_t timestamp_ns{0};
    std::string payload;
};
Frame Decode(const std::string& frame) {
    EXPECT_GE(frame.size(), kMessageDataHeaderBytes);
    EXPECT_EQ(frame[0], 0x01);
    return {static_cast<std::uint32_t>(LittleEndian(frame, 1, 4)), LittleEndian(frame, 5, 8),
            frame.substr(kMessageDataHeaderBytes)};
}

// ---------------------------------------------------------------------------------------------
// The protocol's messages, without sockets.

TEST(FoxgloveProtocol, ServerInfoNamesTheServerAndDeclaresNoCapabilities) {
    const json info = json::parse(EncodeServerInfo("dynobs"));
    EXPECT_EQ(info["op"], "serverInfo");
    EXPECT_EQ(info["name"], "dynobs");
    ASSERT_TRUE(info["capabilities"].is_array());
    EXPECT_TRUE(info["capabilities"].empty());
}

TEST(FoxgloveProtocol, AdvertiseListsEachChannelUnderTheSpecsFieldNames) {
    Channel cdr{"/dynobs/cloud", "cdr", "sensor_msgs/msg/PointCloud2", "uint32 height", ""};
    const json advertise = json::parse(EncodeAdvertise({{3, TracksChannel()}, {4, cdr}}));
    EXPECT_EQ(advertise["op"], "advertise");
    ASSERT_EQ(advertise["channels"].size(), 2u);
    const json& tracks = advertise["channels"][0];
    EXPECT_EQ(tracks["id"], 3);
    EXPECT_EQ(tracks["topic"], "/dynobs/tracks");
    EXPECT_EQ(tracks["encoding"], "json");
    EXPECT_EQ(tracks["schemaName"], "dynobs.Tracks");
    EXPECT_EQ(tracks["schema"], R"({"type":"object"})");
    EXPECT_EQ(tracks["schemaEncoding"], "jsonschema");
    EXPECT_FALSE(advertise["channels"][1].contains("schemaEncoding"));  // empty: left out
    EXPECT_TRUE(json::parse(EncodeAdvertise({}))["channels"].is_array());
}

TEST(FoxgloveProtocol, StatusCarriesTheLevelNumberAndTheMessage) {
    const json status = json::parse(EncodeStatus(StatusLevel::kWarning, "careful"));
    EXPECT_EQ(status["op"], "status");
    EXPECT_EQ(status["level"], 1);
    EXPECT_EQ(status["message"], "careful");
    EXPECT_EQ(json::parse(EncodeStatus(StatusLevel::kError, ""))["level"], 2);
}

TEST(FoxgloveProtocol, MessageDataHeaderIsOpcodeOneThenLittleEndianIdAndTimestamp) {
    const auto header = EncodeMessageDataHeader(0x04030201u, 0x0807060504030201ull);
    const std::array<std::uint8_t, 13> expected{1, 1, 2, 3, 4, 1, 2, 3, 4, 5, 6, 7, 8};
    EXPECT_EQ(header, expected);
}

TEST(FoxgloveProtocol, DecodesSubscribeAndUnsubscribeWithTheClientsIds) {
    const ClientRequest subscribe = DecodeClientRequest(
        R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":9,"channelId":5}]})");
    ASSERT_EQ(subscribe.kind, ClientRequest::Kind::kSubscribe) << subscribe.error;
    ASSERT_EQ(subscribe.subscriptions.size(), 2u);
    EXPECT_EQ(subscribe.subscriptions[1].id, 9u);
    EXPECT_EQ(subscribe.subscriptions[1].channel_id, 5u);
    const ClientRequest unsubscribe =
        DecodeClientRequest(R"({"op":"unsubscribe","subscriptionIds":[0,4294967295]})");
    ASSERT_EQ(unsubscribe.kind, ClientRequest::Kind::kUnsubscribe) << unsubscribe.error;
    EXPECT_EQ(unsubscribe.subscription_ids, (std::vector<std::uint32_t>{0, 4294967295u}));
}

TEST(FoxgloveProtocol, AnOpWithoutACapabilityIsUnsupportedNotInvalid) {
    const ClientRequest request = DecodeClientRequest(R"({"op":"getParameters"})");
    EXPECT_EQ(request.kind, ClientRequest::Kind::kUnsupported);
    EXPECT_EQ(request.op, "getParameters");
}

TEST(FoxgloveProtocol, MalformedMessagesAreInvalidWithAReason) {
    for (const char* text :
         {"", "not json", "[1,2]", R"({"op":3})", R"({"op":"subscribe"})",
          R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})",
          R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1}]})",
          R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})",
          R"({"op":"subscribe","subscriptions":[{"channelId":1}]})",
          R"({"op":"unsubscribe","subscriptionIds":["a"]})"}) {
        const ClientRequest request = DecodeClientRequest(text);
        EXPECT_EQ(request.kind, ClientRequest::Kind::kInvalid) << text;
        EXPECT_FALSE(request.error.empty()) << text;
    }
}

TEST(FoxgloveProtocol, ChannelNeedsATopicAndAnEncoding) {
    EXPECT_EQ(Validate(TracksChannel()), "");
    Channel no_topic = TracksChannel();
    no_topic.topic.clear();
    EXPECT_NE(Validate(no_topic).find("topic"), std::string::npos);
    Channel no_encoding = TracksChannel();
    no_encoding.encoding.clear();
    EXPECT_NE(Validate(no_encoding).find("encoding"), std::string::npos);
}

TEST(ClientSubscriptions, KeepsTheClientsIdPerChannelAndRefusesWhatTheSpecForbids) {
    const std::map<std::uint32_t, Channel> channels{{1, TracksChannel()}, {2, TracksChannel()}};
    ClientSubscriptions subscriptions;
    EXPECT_TRUE(subscriptions.Subscribe({{7, 1}}, channels).empty());
    EXPECT_EQ(subscriptions.SubscriptionFor(1), 7u);
    EXPECT_EQ(subscriptions.SubscriptionFor(2), std::nullopt);
    const std::vector<std::string> refused =
        subscriptions.Subscribe({{8, 3}, {7, 2}, {9, 1}, {10, 2}}, channels);
    ASSERT_EQ(refused.size(), 3u);  // no channel 3, id 7 in use, channel 1 already subscribed
    EXPECT_NE(refused[0].find("no channel 3"), std::string::npos);
    EXPECT_NE(refused[1].find("in use"), std::string::npos);
    EXPECT_NE(refused[2].find("already subscribed"), std::string::npos);
    EXPECT_EQ(subscriptions.SubscriptionFor(2), 10u);
}

TEST(ClientSubscriptions, UnsubscribeFreesTheIdAndTheChannel) {
    const std::map<std::uint32_t, Channel> channels{{1, TracksChannel()}};
    ClientSubscriptions subscriptions;
    subscriptions.Subscribe({{7, 1}}, channels);
    EXPECT_TRUE(subscriptions.Unsubscribe({7}).empty());
    EXPECT_EQ(subscriptions.SubscriptionFor(1), std::nullopt);
    EXPECT_EQ(subscriptions.Unsubscribe({7}).size(), 1u);              // no longer a subscription
    EXPECT_TRUE(subscriptions.Subscribe({{7, 1}}, channels).empty());  // the id may be reused
}

TEST(FoxgloveServerOptions, DefaultsAreLoopbackThePortFoxgloveUsesAnd8MiB) {
    const FoxgloveServerOptions options;
    EXPECT_EQ(options.address, "127.0.0.1");
    EXPECT_EQ(options.port, 8765);
    EXPECT_EQ(options.name, "dynobs");
    EXPECT_EQ(options.send_queue_limit_bytes, 8u * 1024 * 1024);
    EXPECT_FALSE(options.allow_remote_clients);
    EXPECT_EQ(Validate(options), "");
}

TEST(FoxgloveServerOptions, BadValuesAreRefusedNamingTheField) {
    const auto message = [](auto change) {
        FoxgloveServerOptions options;
        change(options);
        return Validate(options);
    };
    EXPECT_NE(message([](auto& o) { o.port = 65536; }).find("port"), std::string::npos);
    EXPECT_NE(message([](auto& o) { o.port = -1; }).find("port"), std::string::npos);
    EXPECT_NE(message([](auto& o) { o.address = "localhost"; }).find("address"), std::string::npos);
    EXPECT_NE(message([](auto& o) { o.name = ""; }).find("name"), std::string::npos);
    EXPECT_NE(message([](auto& o) { o.send_queue_limit_bytes = 0; }).find("send_queue"),
              std::string::npos);
    EXPECT_EQ(message([](auto& o) { o.address = "::1"; }), "");
    EXPECT_EQ(message([](auto& o) { o.port = 0; }), "");
    EXPECT_THROW(FoxgloveServer(FoxgloveServerOptions{"127.0.0.1", 70000}), ConfigError);
}

TEST(FoxgloveServerOptions, ANonLoopbackAddressNeedsAllowRemoteClients) {
    FoxgloveServerOptions options;
    options.address = "0.0.0.0";
    EXPECT_NE(Validate(options).find("allow_remote_clients"), std::string::npos);
    options.allow_remote_clients = true;
    EXPECT_EQ(Validate(options), "");
}

// ---------------------------------------------------------------------------------------------
// The server, over loopback.

TEST(FoxgloveServer, PortZeroBindsAFreePortAndReportsIt) {
    Fixture f;
    EXPECT_EQ(f.server->Port(), 0);
    f.server->Start();
    EXPECT_GT(f.server->Port(), 0);
}

TEST(FoxgloveServer, AClientGetsServerInfoThenTheAdvertisedChannels) {
    Fixture f;
    const int tracks = f.server->AddChannel(TracksChannel());
    f.server->Start();
    TestClient client;
    ASSERT_TRUE(client.Connect(f.server->Port()));
    EXPECT_EQ(client.Subprotocol(), "foxglove.websocket.v1");
    const json info = client.NextText();
    EXPECT_EQ(info["op"], "serverInfo");
    EXPECT_EQ(info["name"], "test-server");
    EXPECT_EQ(info["capabilities"], json::array());
    const json advertise = client.NextText();
    EXPECT_EQ(advertise["op"], "advertise");
    ASSERT_EQ(advertise["channels"].size(), 1u);
    EXPECT_EQ(advertise["channels"][0]["id"], tracks);
    EXPECT_EQ(advertise["channels"][0]["topic"], "/dynobs/tracks");
    EXPECT_EQ(advertise["channels"][0]["schemaEncoding"], "jsonschema");
    ASSERT_EQ(f.server->Clients().size(), 1u);
    EXPECT_NE(f.server->Clients()[0].remote.find("127.0.0.1"), std::string::npos);
}

TEST(FoxgloveServer, AClientWithoutTheSubprotocolIsRefused) {
    Fixture f;
    f.server->Start();
    TestClient client;
    EXPECT_FALSE(client.Connect(f.server->Port(), ""));
    EXPECT_NE(f.Log().find("subprotocol"), std::string::npos);
}

TEST(FoxgloveServer, ASubscriberReceivesEachPublishedMessageUnderItsSubscriptionId) {
    Fixture f;
    const int tracks = f.server->AddChannel(TracksChannel());
    f.server->Start();
    TestClient client;
    ASSERT_TRUE(client.Connect(f.server->Port()));
    client.Send(SubscribeMessage(42, tracks));
    client.Barrier();
    for (int i = 0; i < 3; ++i)
        f.server->Publish(tracks, 1'700'000'000'000'000'000ull + i, "message " + std::to_string(i));
    const std::vector<std::string> frames = client.Frames(3);
    ASSERT_EQ(frames.size(), 3u);
    for (int i = 0; i < 3; ++i) {
        const Frame frame = Decode(frames[i]);
        EXPECT_EQ(frame.subscription_id, 42u);
        EXPECT_EQ(frame.timestamp_ns, 1'700'000'000'000'000'000ull + i);
        EXPECT_EQ(frame.payload, "message " + std::to_string(i));
    }
    EXPECT_EQ(f.server->Clients()[0].frames_sent, 3u);
    EXPECT_EQ(f.server->Clients()[0].frames_dropped, 0u);
}

TEST(FoxgloveServer, UnsubscribeStopsTheChannelsMessages) {
    Fixture f;
    const int tracks = f.server->AddChannel(TracksChannel());
    const int grid = f.server->AddChannel({"/dynobs/grid", "json", "dynobs.Grid", "{}", ""});
    f.server->Start();
    TestClient client;
    ASSERT_TRUE(client.Connect(f.server->Port()));
    client.Send(SubscribeMessage(1, tracks));
    client.Send(SubscribeMessage(2, grid));
    client.Barrier();
    f.server->Publish(tracks, 1, "tracks 1");
    client.Send({{"op", "unsubscribe"}, {"subscriptionIds", {1}}});
    client.Barrier();
    f.server->Publish(tracks, 2, "tracks 2");
    f.server->Publish(grid, 3, "grid 3");  // frames arrive in order: tracks 2 would be before
    const std::vector<std::string> frames = client.Frames(2);
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(Decode(frames[0]).payload, "tracks 1");
    EXPECT_EQ(Decode(frames[1]).payload, "grid 3");
    EXPECT_EQ(Decode(frames[1]).subscription_id, 2u);
}

TEST(FoxgloveServer, HasSubscribersFollowsSubscribeUnsubscribeAndDisconnect) {
    Fixture f;
    const int tracks = f.server->AddChannel(TracksChannel());
    const int grid = f.server->AddChannel({"/dynobs/grid", "json", "dynobs.Grid", "{}", ""});
    f.server->Start();
    EXPECT_FALSE(f.server->HasSubscribers(tracks));
    {
        TestClient client;
        ASSERT_TRUE(client.Connect(f.server->Port()));
        client.Send(SubscribeMessage(1, tracks));
        client.Barrier();
        EXPECT_TRUE(f.server->HasSubscribers(tracks));
        EXPECT_FALSE(f.server->HasSubscribers(grid));  // nobody watches it: not worth building
        client.Send({{"op", "unsubscribe"}, {"subscriptionIds", {1}}});
        client.Barrier();
        EXPECT_FALSE(f.server->HasSubscribers(tracks));
        client.Send(SubscribeMessage(2, grid));
        client.Barrier();
        EXPECT_TRUE(f.server->HasSubscribers(grid));
    }  // the client goes
    bool left = false;
    for (int i = 0; i < 200 && !left; ++i) {
        left = !f.server->HasSubscribers(grid);
        if (!left) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(left) << "a client that left is no subscriber";
    EXPECT_FALSE(f.server->HasSubscribers(99));
    EXPECT_THROW(f.server->SetSendQueueLimit(0), std::invalid_argument);
}

TEST(FoxgloveServer, AChannelAddedAfterConnectIsAdvertisedToConnectedAndLaterClients) {
    Fixture f;
    f.server->Start();
    TestClient early;
    ASSERT_TRUE(early.Connect(f.server->Port()));
    EXPECT_EQ(early.NextText("advertise")["channels"], json::array());  // none yet
    const int tracks = f.server->AddChannel(TracksChannel());
    const json advertise = early.NextText("advertise");
    ASSERT_EQ(advertise["channels"].size(), 1u);
    EXPECT_EQ(advertise["channels"][0]["id"], tracks);
    TestClient late;
    ASSERT_TRUE(late.Connect(f.server->Port()));
    EXPECT_EQ(late.NextText("advertise")["channels"][0]["id"], tracks);
}

TEST(FoxgloveServer, UnknownOpsAndBadSubscriptionsGetAStatusMessage) {
    Fixture f;
    const int tracks = f.server->AddChannel(TracksChannel());
    f.server->Start();
    TestClient client;
    ASSERT_TRUE(client.Connect(f.server->Port()));
    client.Send({{"op", "getParameters"}, {"parameterNames", json::array()}});
    json status = client.NextText("status");
    EXPECT_EQ(status["level"], 1);  // warning
    EXPECT_NE(status["message"].get<std::string>().find("getParameters"), std::string::npos);
    client.Send(SubscribeMessage(1, tracks + 100));
    status = client.NextText("status");
    EXPECT_EQ(status["level"], 2);
    EXPECT_NE(status["message"].get<std::string>().find("no channel"), std::string::npos);
    client.Send(SubscribeMessage(1, tracks));
    client.Send(SubscribeMessage(1, tracks));
    EXPECT_NE(client.NextText("status")["message"].get<std::string>().find("in use"),
              std::string::npos);
}

TEST(FoxgloveServer, AClientThatStopsReadingLosesFramesWhileOthersGetEveryOne) {
    constexpr std::size_t kLimit = 256 * 1024;
    constexpr int kFrames = 400;
    Fixture f(kLimit);
    const int cloud = f.server->AddChannel(
        {"/dynobs/cloud", "cdr", "sensor_msgs/msg/PointCloud2", "", "ros2msg"});
    f.server->Start();
    TestClient stalled(64 * 1024);
    TestClient reader;
    ASSERT_TRUE(stalled.Connect(f.server->Port()));
    ASSERT_TRUE(reader.Connect(f.server->Port()));
    for (TestClient* client : {&stalled, &reader}) {
        client->Send(SubscribeMessage(5, cloud));
        client->Barrier();
    }
    stalled.Stall();
    const std::string payload(64 * 1024, 'x');  // 400 x 64 KiB: 25 MiB, over any socket buffer
    for (int i = 0; i < kFrames; ++i) {
        f.server->Publish(cloud, static_cast<std::uint64_t>(i), payload);
        ASSERT_EQ(reader.WaitFrameCount(i + 1), static_cast<std::size_t>(i + 1));
    }
    const std::vector<FoxgloveClientStats> stats = f.server->Clients();
    ASSERT_EQ(stats.size(), 2u);
    EXPECT_EQ(stats[1].frames_sent, static_cast<std::uint64_t>(kFrames));
    EXPECT_EQ(stats[1].frames_dropped, 0u);
    EXPECT_EQ(stats[0].frames_sent + stats[0].frames_dropped, static_cast<std::uint64_t>(kFrames));
    EXPECT_GE(stats[0].frames_dropped, static_cast<std::uint64_t>(kFrames / 2));
    EXPECT_NE(f.Log().find("reads too slowly"), std::string::npos);
    // Read again: exactly the frames the server kept arrive, in order.
    stalled.Resume();
    const std::vector<std::string> kept = stalled.Frames(stats[0].frames_sent);
    ASSERT_EQ(kept.size(), stats[0].frames_sent);
    EXPECT_EQ(Decode(kept.front()).timestamp_ns, 0u);
    std::printf("stalled client: %llu frames sent, %llu dropped of %d\n",
                static_cast<unsigned long long>(stats[0].frames_sent),
                static_cast<unsigned long long>(stats[0].frames_dropped), kFrames);
}

TEST(FoxgloveServer, StopClosesConnectedClientsAndLaterPublishesAreIgnored) {
    Fixture f;
    const int tracks = f.server->AddChannel(TracksChannel());
    f.server->Start();
    TestClient first;
    TestClient second;
    ASSERT_TRUE(first.Connect(f.server->Port()));
    ASSERT_TRUE(second.Connect(f.server->Port()));
    first.Send(SubscribeMessage(1, tracks));
    first.Barrier();
    f.server->Stop();
    EXPECT_EQ(first.WaitClosed(), websocketpp::close::status::going_away);
    EXPECT_EQ(second.WaitClosed(), websocketpp::close::status::going_away);
    f.server->Publish(tracks, 1, "after stop");
    f.server->Stop();                                   // idempotent
    EXPECT_EQ(f.Log().find("cut"), std::string::npos);  // closed by handshake, not cut
    EXPECT_THROW(f.server->Publish(tracks + 1, 1, "no such channel"), std::out_of_range);
}

TEST(FoxgloveServer, StopEndsEvenWhenAClientNeverReadsAgain) {
    Fixture f(256 * 1024);
    const int cloud = f.server->AddChannel({"/dynobs/cloud", "cdr", "PointCloud2", "", ""});
    f.server->Start();
    TestClient stalled(64 * 1024);
    ASSERT_TRUE(stalled.Connect(f.server->Port()));
    stalled.Send(SubscribeMessage(1, cloud));
    stalled.Barrier();
    stalled.Stall();
    const std::string payload(64 * 1024, 'x');
    for (int i = 0; i < 200; ++i) f.server->Publish(cloud, 0, payload);
    // The close frame waits behind full buffers: the close handshake times out (1 s), the
    // connection is dropped, and the client's losses are reported.
    f.server->Stop();
    EXPECT_TRUE(f.server->Clients().empty());
    EXPECT_NE(f.Log().find("dropped (it read too slowly)"), std::string::npos) << f.Log();
}

TEST(FoxgloveServer, APortInUseIsAnErrorNamingTheAddressAndPort) {
    Fixture first;
    first.server->Start();
    FoxgloveServerOptions options;
    options.port = first.server->Port();
    FoxgloveServer second(options);
    try {
        second.Start();
        FAIL() << "Start() on a port in use did not throw";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("127.0.0.1:" + std::to_string(options.port)),
                  std::string::npos)
            << error.what();
    }
}

}  // namespace
}  // namespace dynobs::foxglove
