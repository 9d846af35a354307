#include "dynobs_foxglove/protocol.hpp"

#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

namespace dynobs::foxglove {
namespace {

using nlohmann::json;

/// Text that is not UTF-8 (a topic from a config file) is replaced, not an exception.
std::string Dump(const json& message) {
    return message.dump(-1, ' ', false, json::error_handler_t::replace);
}

/// A JSON number that fits a uint32, else nullopt.
std::optional<std::uint32_t> Uint32(const json& value) {
    if (!value.is_number_integer()) return std::nullopt;  // unsigned or signed, not 1.5
    if (!value.is_number_unsigned() && value.get<std::int64_t>() < 0) return std::nullopt;
    const auto number = value.get<std::uint64_t>();
    if (number > std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
    return static_cast<std::uint32_t>(number);
}

ClientRequest Invalid(std::string error) {
    ClientRequest request;
    request.kind = ClientRequest::Kind::kInvalid;
    request.error = std::move(error);
    return request;
}

ClientRequest DecodeSubscribe(const json& message) {
    const auto it = message.find("subscriptions");
    if (it == message.end() || !it->is_array())
        return Invalid("subscribe: 'subscriptions' must be an array");
    ClientRequest request;
    request.kind = ClientRequest::Kind::kSubscribe;
    for (const json& entry : *it) {
        if (!entry.is_object() || !entry.contains("id") || !entry.contains("channelId"))
            return Invalid("subscribe: each subscription needs 'id' and 'channelId'");
        const auto id = Uint32(entry["id"]);
        const auto channel_id = Uint32(entry["channelId"]);
        if (!id || !channel_id)
            return Invalid("subscribe: 'id' and 'channelId' must be integers in 0..2^32-1");
        request.subscriptions.push_back({*id, *channel_id});
    }
    return request;
}

ClientRequest DecodeUnsubscribe(const json& message) {
    const auto it = message.find("subscriptionIds");
    if (it == message.end() || !it->is_array())
        return Invalid("unsubscribe: 'subscriptionIds' must be an array");
    ClientRequest request;
    request.kind = ClientRequest::Kind::kUnsubscribe;
    for (const json& entry : *it) {
        const auto id = Uint32(entry);
        if (!id)
            return Invalid("unsubscribe: each subscription id must be an integer in 0..2^32-1");
        request.subscription_ids.push_back(*id);
    }
    return request;
}

void PutLittleEndian(std::uint64_t value, int bytes, std::uint8_t* out) {
    for (int i = 0; i < bytes; ++i) out[i] = static_cast<std::uint8_t>(value >> (8 * i));
}

}  // namespace

std::string Validate(const Channel& channel) {
    if (channel.topic.empty()) return "channel: 'topic' must not be empty";
    if (channel.encoding.empty())
        return "channel '" + channel.topic + "': 'encoding' must not be empty (e.g. cdr, json)";
    return "";
}

std::string EncodeServerInfo(const std::string& name) {
    return Dump({{"op", "serverInfo"}, {"name", name}, {"capabilities", json::array()}});
}

std::string EncodeAdvertise(const std::vector<AdvertisedChannel>& channels) {
    json list = json::array();
    for (const AdvertisedChannel& advertised : channels) {
        const Channel& c = advertised.channel;
        json entry = {{"id", advertised.id},
                      {"topic", c.topic},
                      {"encoding", c.encoding},
                      {"schemaName", c.schema_name},
                      {"schema", c.schema}};
        if (!c.schema_encoding.empty()) entry["schemaEncoding"] = c.schema_encoding;
        list.push_back(std::move(entry));
    }
    return Dump({{"op", "advertise"}, {"channels", std::move(list)}});
}

std::string EncodeStatus(StatusLevel level, const std::string& message) {
    return Dump({{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}});
}

std::array<std::uint8_t, kMessageDataHeaderBytes> EncodeMessageDataHeader(
    std::uint32_t subscription_id, std::uint64_t timestamp_ns) {
    std::array<std::uint8_t, kMessageDataHeaderBytes> header{};
    header[0] = 0x01;  // opcode Message Data
    PutLittleEndian(subscription_id, 4, &header[1]);
    PutLittleEndian(timestamp_ns, 8, &header[5]);
    return header;
}

ClientRequest DecodeClientRequest(std::string_view text) {
    const json message = json::parse(text.begin(), text.end(), nullptr, false);
    if (message.is_discarded()) return Invalid("the message is not JSON");
    if (!message.is_object()) return Invalid("the message is not a JSON object");
    const auto op = message.find("op");
    if (op == message.end() || !op->is_string()) return Invalid("the message has no string 'op'");
    const std::string name = op->get<std::string>();
    if (name == "subscribe") return DecodeSubscribe(message);
    if (name == "unsubscribe") return DecodeUnsubscribe(message);
    ClientRequest request;
    request.kind = ClientRequest::Kind::kUnsupported;
    request.op = name;
    return request;
}

}  // namespace dynobs::foxglove
