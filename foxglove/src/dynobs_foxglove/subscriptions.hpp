#pragma once
/// One client's subscriptions (spec "Subscribe", "Unsubscribe"): the ids the client chose, at
/// most one per channel. Pure bookkeeping, so the server's rules are tested without sockets.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dynobs_foxglove/protocol.hpp"

namespace dynobs::foxglove {

class ClientSubscriptions {
public:
    /// Adds each subscription to an advertised channel (a key of `channels`) under an id not in
    /// use, on a channel not yet subscribed; returns a message for each one refused.
    std::vector<std::string> Subscribe(const std::vector<Subscription>& subscriptions,
                                       const std::map<std::uint32_t, Channel>& channels);
    /// Removes the subscriptions; returns a message for each id that was not one.
    std::vector<std::string> Unsubscribe(const std::vector<std::uint32_t>& subscription_ids);
    /// The client's subscription id for the channel, if it has one.
    std::optional<std::uint32_t> SubscriptionFor(std::uint32_t channel_id) const;
    /// The channels the client is subscribed to, each with the client's subscription id.
    const std::map<std::uint32_t, std::uint32_t>& ByChannel() const {
        return subscription_by_channel_;
    }

private:
    std::map<std::uint32_t, std::uint32_t> channel_by_subscription_;
    std::map<std::uint32_t, std::uint32_t> subscription_by_channel_;
};

}  // namespace dynobs::foxglove
