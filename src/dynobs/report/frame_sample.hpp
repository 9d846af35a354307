#pragma once
/// A uniform sample of at most `capacity` of the values a run adds, one per frame (reservoir
/// sampling, Vitter's algorithm R, seeded): every value while there are fewer, then each new one
/// replaces a random kept one with probability capacity / seen. The run's medians come from it,
/// so that memory stays flat however long a run is (docs/RELIABILITY.md, long runs). Header-only.
#include <cstdint>
#include <random>
#include <vector>

namespace dynobs {

template <typename T>
class FrameSample {
public:
    explicit FrameSample(size_t capacity, std::uint32_t seed = 1) : capacity_(capacity), rng_(seed) {
        values_.reserve(capacity);  // no reallocation while a run grows
    }
    void Add(const T& value) {
        ++seen_;
        if (values_.size() < capacity_) {
            values_.push_back(value);
            return;
        }
        std::uniform_int_distribution<std::uint64_t> slot(0, seen_ - 1);
        const std::uint64_t k = slot(rng_);
        if (k < capacity_) values_[static_cast<size_t>(k)] = value;
    }
    /// Every value added, in order, when at most `capacity` were; else the sample.
    const std::vector<T>& values() const { return values_; }
    std::uint64_t seen() const { return seen_; }

private:
    size_t capacity_;
    std::mt19937_64 rng_;
    std::vector<T> values_;
    std::uint64_t seen_{0};
};

}  // namespace dynobs
