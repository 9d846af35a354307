#pragma once
/// A mailbox of one for live input (the ROS node): the producer (a camera callback) never waits
/// and never queues; a frame that arrives while the last one is still waiting replaces it, and
/// is counted as dropped. The consumer (the pipelined runner's frame source) waits for the next
/// frame or for Close. A pipeline that falls behind thus drops frames instead of falling further
/// and further behind the camera.
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <utility>

namespace dynobs {

template <typename T>
class FrameMailbox {
public:
    /// Puts `value` in the box, replacing (and counting as dropped) one that is still waiting.
    /// Ignored after Close. Never blocks for longer than the consumer holds the lock.
    void Put(T value) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (closed_) return;
            if (value_) ++dropped_;
            value_ = std::move(value);
            ++put_;
        }
        ready_.notify_one();
    }
    /// The waiting value, waiting for one if none is there; nullopt once closed and empty.
    std::optional<T> Take() {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait(lock, [&] { return value_.has_value() || closed_; });
        std::optional<T> out = std::move(value_);
        value_.reset();
        return out;
    }
    /// Wakes a waiting Take; later Puts are ignored. A value still waiting is discarded (not
    /// counted as dropped: the input ended).
    void Close() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            closed_ = true;
            value_.reset();
        }
        ready_.notify_all();
    }
    /// Values put so far, and of those the ones replaced before they were taken.
    std::uint64_t put() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return put_;
    }
    std::uint64_t dropped() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return dropped_;
    }

private:
    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::optional<T> value_;
    bool closed_{false};
    std::uint64_t put_{0}, dropped_{0};
};

}  // namespace dynobs
