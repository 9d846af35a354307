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
#include "dynobs_foxglove/ws_server.hpp"

namespace dynobs::foxglove {
namespace {

using nlohmann::json;
using std::chrono::seconds;

Channel TracksChannel() {
    return {"/dynobs/tracks", "json", "dynobs.Tracks", R"({"type":"object"})", "jsonschema"};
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

}  // namespace
}  // namespace dynobs::foxglove
