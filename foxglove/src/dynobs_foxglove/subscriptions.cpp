#include "dynobs_foxglove/subscriptions.hpp"

namespace dynobs::foxglove {

std::vector<std::string> ClientSubscriptions::Subscribe(
    const std::vector<Subscription>& subscriptions,
    const std::map<std::uint32_t, Channel>& channels) {
    std::vector<std::string> refusals;
    for (const Subscription& s : subscriptions) {
        if (!channels.count(s.channel_id))
            refusals.push_back("subscribe: no channel " + std::to_string(s.channel_id));
        else if (channel_by_subscription_.count(s.id))
            refusals.push_back("subscribe: subscription id " + std::to_string(s.id) + " is in use");
        else if (subscription_by_channel_.count(s.channel_id))
            refusals.push_back("subscribe: already subscribed to channel " +
                               std::to_string(s.channel_id));
        else {
            channel_by_subscription_[s.id] = s.channel_id;
            subscription_by_channel_[s.channel_id] = s.id;
        }
    }
    return refusals;
}

std::vector<std::string> ClientSubscriptions::Unsubscribe(
    const std::vector<std::uint32_t>& subscription_ids) {
    std::vector<std::string> refusals;
    for (const std::uint32_t id : subscription_ids) {
        const auto it = channel_by_subscription_.find(id);
        if (it == channel_by_subscription_.end()) {
            refusals.push_back("unsubscribe: no subscription " + std::to_string(id));
            continue;
        }
        subscription_by_channel_.erase(it->second);
        channel_by_subscription_.erase(it);
    }
    return refusals;
}

std::optional<std::uint32_t> ClientSubscriptions::SubscriptionFor(std::uint32_t channel_id) const {
    const auto it = subscription_by_channel_.find(channel_id);
    if (it == subscription_by_channel_.end()) return std::nullopt;
    return it->second;
}

}  // namespace dynobs::foxglove
