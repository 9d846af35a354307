#pragma once
/// Pairs the left and right images of a stereo camera by their header stamps as they stream in
/// (a ROS 1 bag's or an MCAP file's record order): equal stamps only, as message_filters'
/// ExactTime, or each left image with the nearest right one within max_dt. The queues are
/// bounded, so that images that never get a partner (a camera that drops frames, a clock offset)
/// cannot grow memory.
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <limits>
#include <optional>
#include <utility>

namespace dynobs {

struct StereoPairingConfig {
    /// 0: only equal stamps pair; > 0: each left image takes the nearest right image whose stamp
    /// is at most this far from its own [ns].
    std::int64_t max_dt_ns{0};
    /// Images of each side held while they wait for a partner; the oldest beyond are dropped.
    size_t queue_size{30};
};

/// Stamps are ROS times in ns (ROS 1 or ROS 2); each side's stamps are assumed to increase (a later one that
/// does not is paired as well as it can be, never a crash). T: what travels with a stamp.
template <typename T>
class StereoPairer {
public:
    struct Item {
        std::int64_t stamp_ns;
        T value;
    };
    struct Pair {
        Item left, right;
    };

    explicit StereoPairer(const StereoPairingConfig& config) : config_(config) {}

    void AddLeft(std::int64_t stamp_ns, T value) { Add(true, stamp_ns, std::move(value)); }
    void AddRight(std::int64_t stamp_ns, T value) { Add(false, stamp_ns, std::move(value)); }
    /// AddLeft (is_left) or AddRight.
    void Add(bool is_left, std::int64_t stamp, T value) {
        std::deque<Item>& queue = is_left ? left_ : right_;
        std::optional<std::int64_t>& newest = is_left ? newest_left_ : newest_right_;
        if (!newest || stamp > *newest) newest = stamp;
        queue.push_back({stamp, std::move(value)});
        if (queue.size() <= config_.queue_size) return;
        Dropped(queue.front(), is_left);
        queue.pop_front();
    }

    /// The next pair that is decided by what came so far; `final`: nothing more will come, so
    /// everything is decided (what does not pair is dropped). nullopt: wait for more images.
    std::optional<Pair> Next(bool final) {
        DropStaleRights();
        while (!left_.empty()) {
            const std::int64_t left = left_.front().stamp_ns;
            auto best = right_.end();
            for (auto r = right_.begin(); r != right_.end(); ++r)
                if (best == right_.end() || Gap(r->stamp_ns, left) < Gap(best->stamp_ns, left))
                    best = r;
            // No nearer right image can come once one later than left + max_dt has come.
            const bool decided =
                final || (newest_right_ && *newest_right_ > left + config_.max_dt_ns);
            if (best != right_.end() && Gap(best->stamp_ns, left) <= config_.max_dt_ns) {
                if (best->stamp_ns != left && !decided) return std::nullopt;
                Pair pair{std::move(left_.front()), std::move(*best)};
                left_.pop_front();
                for (auto r = right_.begin(); r != best; ++r) Dropped(*r, false);
                right_.erase(right_.begin(), best + 1);
                return pair;
            }
            if (!decided) return std::nullopt;
            Dropped(left_.front(), true);
            left_.pop_front();
        }
        if (final) {
            for (const Item& r : right_) Dropped(r, false);
            right_.clear();
        }
        return std::nullopt;
    }

    void Clear() { *this = StereoPairer(config_); }
    size_t left_dropped() const { return left_dropped_; }
    size_t right_dropped() const { return right_dropped_; }
    /// The smallest |left - right| stamp difference seen for an image that got no partner [ns];
    /// nullopt when none was dropped, or none had an image of the other side to compare with.
    std::optional<std::int64_t> nearest_unpaired_gap_ns() const { return nearest_gap_; }

private:
    static std::int64_t Gap(std::int64_t a, std::int64_t b) { return a > b ? a - b : b - a; }

    /// Right images older than any left image still to come (left stamps increase) by more
    /// than max_dt can never pair.
    void DropStaleRights() {
        if (!newest_left_) return;
        const std::int64_t oldest_left = left_.empty() ? *newest_left_ : left_.front().stamp_ns;
        while (!right_.empty() && right_.front().stamp_ns < oldest_left - config_.max_dt_ns) {
            Dropped(right_.front(), false);
            right_.pop_front();
        }
    }

    /// Counts an image without a partner and its gap to the nearest image of the other side.
    void Dropped(const Item& item, bool is_left) {
        ++(is_left ? left_dropped_ : right_dropped_);
        const std::deque<Item>& others = is_left ? right_ : left_;
        const std::optional<std::int64_t>& other_newest = is_left ? newest_right_ : newest_left_;
        std::optional<std::int64_t> gap;
        if (other_newest) gap = Gap(item.stamp_ns, *other_newest);
        for (const Item& o : others)
            if (!gap || Gap(item.stamp_ns, o.stamp_ns) < *gap) gap = Gap(item.stamp_ns, o.stamp_ns);
        if (gap && (!nearest_gap_ || *gap < *nearest_gap_)) nearest_gap_ = gap;
    }

    StereoPairingConfig config_;
    std::deque<Item> left_, right_;
    std::optional<std::int64_t> newest_left_, newest_right_;
    size_t left_dropped_{0}, right_dropped_{0};
    std::optional<std::int64_t> nearest_gap_;
};

}  // namespace dynobs
