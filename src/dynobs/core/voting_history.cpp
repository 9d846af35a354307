#include "dynobs/core/voting_history.hpp"

#include <cmath>
#include <utility>

namespace dynobs {

const ClassifierFrame* SelectVotingFrame(const std::deque<ClassifierFrame>& frames, double time_s,
                                         double delta_s) {
    const ClassifierFrame* best = nullptr;
    double best_error = 0.0;
    for (const ClassifierFrame& f : frames) {
        const double dt = time_s - f.time_s;
        if (dt < kMinVotingDeltaFraction * delta_s || dt > kMaxVotingDeltaFraction * delta_s)
            continue;
        const double error = std::abs(dt - delta_s);
        if (best == nullptr || error < best_error) {
            best = &f;
            best_error = error;
        }
    }
    return best;
}

void VotingHistory::Remember(ClassifierFrame frame) {
    const double horizon_s = kMaxVotingDeltaFraction * delta_s_;
    frames_.push_back(std::move(frame));
    while (frames_.back().time_s - frames_.front().time_s > horizon_s) frames_.pop_front();
}

}  // namespace dynobs
