#pragma once
/// The messages of the Foxglove WebSocket protocol v1 (subprotocol foxglove.websocket.v1,
/// github.com/foxglove/ws-protocol docs/spec.md) that a server without optional capabilities
/// sends and reads, as pure functions over strings: no sockets, so each is unit-tested alone.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dynobs::foxglove {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";

/// A stream of messages the server offers (spec "Advertise").
struct Channel {
    std::string topic;            ///< e.g. "/dynobs/tracks"
    std::string encoding;         ///< message encoding: "cdr", "json", "protobuf", "ros1"
    std::string schema_name;      ///< e.g. "visualization_msgs/msg/MarkerArray"
    std::string schema;           ///< the schema text, in schema_encoding
    std::string schema_encoding;  ///< "ros2msg", "jsonschema", ...; empty: left out
};

/// Empty string if valid, else a message naming the bad field (topic and encoding are needed).
std::string Validate(const Channel& channel);

/// A channel with the id the server gave it.
struct AdvertisedChannel {
    std::uint32_t id{0};
    Channel channel;
};

/// Status levels (spec "Status").
enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

/// {"op":"serverInfo","name":...,"capabilities":[]}: no optional capability is offered.
std::string EncodeServerInfo(const std::string& name);
/// {"op":"advertise","channels":[{id,topic,encoding,schemaName,schema[,schemaEncoding]}...]}.
std::string EncodeAdvertise(const std::vector<AdvertisedChannel>& channels);
/// {"op":"status","level":0|1|2,"message":...}.
std::string EncodeStatus(StatusLevel level, const std::string& message);

/// Bytes of a messageData frame before its payload: opcode 0x01, subscription id (uint32 LE),
/// receive timestamp [ns] (uint64 LE).
inline constexpr std::size_t kMessageDataHeaderBytes = 13;
std::array<std::uint8_t, kMessageDataHeaderBytes> EncodeMessageDataHeader(
    std::uint32_t subscription_id, std::uint64_t timestamp_ns);

/// One subscription a client asks for: its own id for it, and the advertised channel.
struct Subscription {
    std::uint32_t id{0};
    std::uint32_t channel_id{0};
};

/// A text message from a client, decoded. Only subscribe and unsubscribe are acted on: the
/// server declares no capability that would allow the other client ops.
struct ClientRequest {
    enum class Kind { kSubscribe, kUnsubscribe, kUnsupported, kInvalid };
    Kind kind{Kind::kInvalid};
    std::vector<Subscription> subscriptions;      ///< kSubscribe
    std::vector<std::uint32_t> subscription_ids;  ///< kUnsubscribe
    std::string op;                               ///< the op as sent (kUnsupported)
    std::string error;                            ///< what is wrong (kInvalid)
};

/// Decodes one client text message; malformed JSON or fields give kInvalid with the reason.
ClientRequest DecodeClientRequest(std::string_view text);

}  // namespace dynobs::foxglove
