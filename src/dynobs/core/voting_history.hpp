#pragma once
/// The frames kept for the vote of Section III-D, and the one rule that picks the frame of
/// about delta earlier that the current frame is compared with.
#include <deque>

#include "dynobs/core/motion_classifier.hpp"

namespace dynobs {

/// The earliest and latest separation accepted for the voting frame, as fractions of delta: a
/// shorter separation makes l_NN * dt drown in the stereo noise, a longer one is no longer the
/// paper's delta.
inline constexpr double kMinVotingDeltaFraction = 0.5;
inline constexpr double kMaxVotingDeltaFraction = 2.0;

/// The frame of `frames` (oldest first) whose age at time_s is closest to delta_s within
/// [0.5 delta_s, 2 delta_s] (the oldest of equally close ones), or nullptr when none is.
const ClassifierFrame* SelectVotingFrame(const std::deque<ClassifierFrame>& frames, double time_s,
                                         double delta_s);

/// The last 2 delta of frames, oldest first, with the voting frame's choice.
class VotingHistory {
public:
    explicit VotingHistory(double delta_s) : delta_s_(delta_s) {}
    /// The frame to vote against at time_s (SelectVotingFrame), or nullptr.
    const ClassifierFrame* Select(double time_s) const {
        return SelectVotingFrame(frames_, time_s, delta_s_);
    }
    /// Appends a frame (times non-decreasing) and forgets frames older than 2 delta before it.
    void Remember(ClassifierFrame frame);
    /// Forgets every frame (nothing before now may be compared with what comes).
    void Clear() { frames_.clear(); }
    const std::deque<ClassifierFrame>& frames() const { return frames_; }

private:
    double delta_s_;
    std::deque<ClassifierFrame> frames_;
};

}  // namespace dynobs
