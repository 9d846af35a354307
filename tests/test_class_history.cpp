#include <gtest/gtest.h>

#include "dynobs/core/class_history.hpp"

namespace dynobs {
namespace {

/// The production config with the given tau and number of agreeing decisions.
ClassifierConfig Config(double tau_s, int min_decisions) {
    ClassifierConfig c;
    c.tau_s = tau_s;
    c.min_consistent_decisions = min_decisions;
    return c;
}

TEST(ClassHistory, DefaultConfigNeedsThreeAgreeingDecisionsWithinTau) {
    const ClassifierConfig defaults;  // tau = 0.4 s (paper), three decisions
    ClassHistory h(defaults);
    EXPECT_EQ(h.Update(1, 0.0, ObjectClass::kDynamic), ObjectClass::kUncertain);
    EXPECT_EQ(h.Update(1, 0.1, ObjectClass::kDynamic), ObjectClass::kUncertain);
    EXPECT_EQ(h.Update(1, 0.2, ObjectClass::kDynamic), ObjectClass::kDynamic);
    EXPECT_EQ(h.Update(1, 0.25, ObjectClass::kUncertain), ObjectClass::kDynamic);  // adds none
    EXPECT_EQ(h.Update(1, 0.3, ObjectClass::kStatic), ObjectClass::kUncertain);    // disagrees
    // 0.55 s: 0.0 and 0.1 have expired; 0.2 (dynamic) and 0.3 (static) still disagree.
    EXPECT_EQ(h.Update(1, 0.55, ObjectClass::kStatic), ObjectClass::kUncertain);
    // 0.65 s: three static decisions remain (0.3, 0.55, 0.65).
    EXPECT_EQ(h.Update(1, 0.65, ObjectClass::kStatic), ObjectClass::kStatic);
}

TEST(ClassHistory, ConsistentDecisionsGiveThatClassAndUncertainAddsNone) {
    ClassHistory h(Config(0.4, 1));
    EXPECT_EQ(h.Update(1, 0.0, ObjectClass::kUncertain), ObjectClass::kUncertain);
    EXPECT_EQ(h.Update(1, 0.1, ObjectClass::kDynamic), ObjectClass::kDynamic);
    EXPECT_EQ(h.Update(1, 0.2, ObjectClass::kDynamic), ObjectClass::kDynamic);
    EXPECT_EQ(h.Update(1, 0.3, ObjectClass::kUncertain), ObjectClass::kDynamic);
    EXPECT_EQ(h.Update(2, 0.3, ObjectClass::kStatic), ObjectClass::kStatic);  // per track
}

TEST(ClassHistory, InconsistentDecisionsWithinTauAreUncertainUntilTheyExpire) {
    ClassHistory h(Config(0.5, 1));
    EXPECT_EQ(h.Update(1, 0.0, ObjectClass::kStatic), ObjectClass::kStatic);
    EXPECT_EQ(h.Update(1, 0.25, ObjectClass::kDynamic), ObjectClass::kUncertain);
    EXPECT_EQ(h.Update(1, 0.5, ObjectClass::kDynamic), ObjectClass::kUncertain);  // 0.0 kept
    EXPECT_EQ(h.Update(1, 0.75, ObjectClass::kDynamic), ObjectClass::kDynamic);
}

TEST(ClassHistory, TooFewAgreeingDecisionsAreUncertain) {
    ClassHistory h(Config(0.4, 3));
    EXPECT_EQ(h.Update(1, 0.00, ObjectClass::kDynamic), ObjectClass::kUncertain);
    EXPECT_EQ(h.Update(1, 0.05, ObjectClass::kDynamic), ObjectClass::kUncertain);
    EXPECT_EQ(h.Update(1, 0.10, ObjectClass::kDynamic), ObjectClass::kDynamic);
    EXPECT_EQ(h.Update(1, 0.60, ObjectClass::kUncertain), ObjectClass::kUncertain);  // expired
}

TEST(ClassHistory, DecisionsExpireAfterTau) {
    ClassHistory h(Config(0.5, 1));
    h.Update(1, 0.0, ObjectClass::kStatic);
    EXPECT_EQ(h.Update(1, 0.5, ObjectClass::kUncertain), ObjectClass::kStatic);
    EXPECT_EQ(h.Update(1, 0.75, ObjectClass::kUncertain), ObjectClass::kUncertain);
    EXPECT_EQ(h.Update(1, 0.75, ObjectClass::kUncertain), ObjectClass::kUncertain);
}

TEST(ClassHistory, RelabelMovesAndMergesTheHistory) {
    ClassHistory h(Config(0.5, 1));
    h.Update(5, 0.0, ObjectClass::kDynamic);
    h.Relabel(5, 2);
    EXPECT_EQ(h.Update(5, 0.25, ObjectClass::kUncertain), ObjectClass::kUncertain);
    EXPECT_EQ(h.Update(2, 0.25, ObjectClass::kUncertain), ObjectClass::kDynamic);
    h.Update(8, 0.25, ObjectClass::kStatic);
    h.Relabel(8, 2);  // the merged history disagrees
    EXPECT_EQ(h.Update(2, 0.5, ObjectClass::kUncertain), ObjectClass::kUncertain);
    EXPECT_EQ(h.Update(2, 0.75, ObjectClass::kUncertain), ObjectClass::kStatic);  // 0.0 expired
}

TEST(ClassHistory, PruneForgetsStaleTracksOnly) {
    ClassHistory h(Config(0.5, 1));
    h.Update(1, 0.0, ObjectClass::kStatic);
    h.Update(2, 1.0, ObjectClass::kDynamic);
    h.Prune(1.0);
    // Track 1 is gone: a decision at its old time no longer counts.
    EXPECT_EQ(h.Update(1, 0.0, ObjectClass::kUncertain), ObjectClass::kUncertain);
    EXPECT_EQ(h.Update(2, 1.0, ObjectClass::kUncertain), ObjectClass::kDynamic);
}

}  // namespace
}  // namespace dynobs
