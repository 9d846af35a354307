#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynobs/core/people_fusion.hpp"

namespace dynobs {
namespace {

constexpr double kFrame_s{0.05};  // 20 Hz

TEST(PeopleFusion, DefaultsEqualThePaper) {
    const FusionConfig c;
    EXPECT_DOUBLE_EQ(c.min_association_frequency_hz, 1.5);  // gamma, paper Section IV-A
    EXPECT_DOUBLE_EQ(c.window_s, 1.0);
    EXPECT_EQ(Validate(c), "");
}

TEST(PeopleFusion, ValidateRejectsBadGamma) {
    for (const double v : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
        FusionConfig c;
        c.min_association_frequency_hz = v;
        EXPECT_NE(Validate(c).find("min_association_frequency_hz"), std::string::npos) << v;
    }
    FusionConfig c;
    c.min_association_frequency_hz = 0.0;  // any association makes a person
    EXPECT_EQ(Validate(c), "");
}

TEST(PeopleFusion, ValidateRejectsBadWindow) {
    for (const double v :
         {0.0, -1.0, 1e-6, std::nan(""), std::numeric_limits<double>::infinity()}) {
        FusionConfig c;
        c.window_s = v;
        EXPECT_NE(Validate(c).find("window_s"), std::string::npos) << v;
    }
}

TEST(PeopleFusion, UnknownTrackHasZeroFrequency) {
    PeopleFusion fusion{FusionConfig{}};
    EXPECT_EQ(fusion.AssociationFrequency(3), 0.0);
    EXPECT_FALSE(fusion.IsPerson(3));
    fusion.Update(0.0, {{0, 1}});
    EXPECT_EQ(fusion.AssociationFrequency(3), 0.0);
}

TEST(PeopleFusion, EveryFrameAt20HzReaches20PerSecondAndMakesAPerson) {
    PeopleFusion fusion{FusionConfig{}};
    fusion.Update(0.0, {{0, 7}});
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(7), 1.0);
    EXPECT_FALSE(fusion.IsPerson(7));  // 1 association in the last second, not > 1.5
    fusion.Update(kFrame_s, {{0, 7}});
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(7), 2.0);
    EXPECT_TRUE(fusion.IsPerson(7));  // 2 > 1.5
    for (int k = 2; k < 200; ++k) {
        fusion.Update(kFrame_s * k, {{0, 7}});
        EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(7), std::min(k + 1, 20)) << "frame " << k;
        EXPECT_TRUE(fusion.IsPerson(7));
    }
}

TEST(PeopleFusion, AssociatedOncePerSecondIsNotAPerson) {
    PeopleFusion fusion{FusionConfig{}};
    for (int k = 0; k < 200; ++k) {
        fusion.Update(kFrame_s * k, k % 20 == 0 ? std::vector<std::pair<int, int>>{{0, 4}}
                                                : std::vector<std::pair<int, int>>{});
        EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(4), 1.0) << "frame " << k;
        EXPECT_FALSE(fusion.IsPerson(4));
    }
}

TEST(PeopleFusion, TwiceASecondIsAPerson) {
    PeopleFusion fusion{FusionConfig{}};
    for (int k = 0; k < 100; ++k) fusion.Update(kFrame_s * k, {{0, 4}});
    for (int k = 100; k < 200; ++k)
        fusion.Update(kFrame_s * k, k % 10 == 0 ? std::vector<std::pair<int, int>>{{0, 4}}
                                                : std::vector<std::pair<int, int>>{});
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(4), 2.0);
    EXPECT_TRUE(fusion.IsPerson(4));
}

TEST(PeopleFusion, FrequencyDecaysToZeroWithoutAssociations) {
    PeopleFusion fusion{FusionConfig{}};
    for (int k = 0; k < 20; ++k) fusion.Update(kFrame_s * k, {{0, 2}});
    fusion.Update(kFrame_s * 29, {});  // the associations of frames 10..19 are within 1 s
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(2), 10.0);
    fusion.Update(kFrame_s * 39, {});
    EXPECT_EQ(fusion.AssociationFrequency(2), 0.0);
    EXPECT_FALSE(fusion.IsPerson(2));
}

TEST(PeopleFusion, TwoBoxesOnOneClusterCountOncePerFrame) {
    PeopleFusion fusion{FusionConfig{}};
    for (int k = 0; k < 40; ++k) fusion.Update(kFrame_s * k, {{0, 5}, {1, 5}});
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(5), 20.0);
}

TEST(PeopleFusion, BoxTrackSwitchingClusterTracksResetsBoth) {
    PeopleFusion fusion{FusionConfig{}};
    for (int k = 0; k < 20; ++k) fusion.Update(kFrame_s * k, {{0, 1}, {3, 2}});
    ASSERT_TRUE(fusion.IsPerson(1));
    ASSERT_TRUE(fusion.IsPerson(2));
    // Box track 0 now lands on cluster track 2: both histories are cleared, and 2 restarts with
    // this one association.
    fusion.Update(kFrame_s * 20, {{0, 2}});
    EXPECT_EQ(fusion.AssociationFrequency(1), 0.0);
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(2), 1.0);
    EXPECT_FALSE(fusion.IsPerson(1));
    EXPECT_FALSE(fusion.IsPerson(2));
    // Consistent again: 2 becomes a person on the next frame.
    fusion.Update(kFrame_s * 21, {{0, 2}});
    EXPECT_TRUE(fusion.IsPerson(2));
}

TEST(PeopleFusion, BoxTrackAlternatingBetweenClusterTracksNeverMakesAPerson) {
    PeopleFusion fusion{FusionConfig{}};
    for (int k = 0; k < 100; ++k) {
        fusion.Update(kFrame_s * k, {{0, k % 2 == 0 ? 1 : 2}});
        EXPECT_FALSE(fusion.IsPerson(1)) << k;
        EXPECT_FALSE(fusion.IsPerson(2)) << k;
    }
}

TEST(PeopleFusion, DifferentBoxTracksOnDifferentClustersDoNotReset) {
    PeopleFusion fusion{FusionConfig{}};
    for (int k = 0; k < 20; ++k) fusion.Update(kFrame_s * k, {{0, 1}, {1, 2}});
    fusion.Update(kFrame_s * 20, {{5, 1}});  // a new box track on cluster 1
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(1), 20.0);
    EXPECT_TRUE(fusion.IsPerson(2));  // 19 of its associations are still in the window
}

TEST(PeopleFusion, UntrackedIdsAreIgnored) {
    PeopleFusion fusion{FusionConfig{}};
    for (int k = 0; k < 5; ++k) fusion.Update(kFrame_s * k, {{-1, 3}, {2, -1}});
    EXPECT_EQ(fusion.AssociationFrequency(3), 0.0);
    EXPECT_EQ(fusion.AssociationFrequency(-1), 0.0);
}

TEST(PeopleFusion, RelabelMovesTheHistory) {
    PeopleFusion fusion{FusionConfig{}};
    for (int k = 0; k < 10; ++k) fusion.Update(kFrame_s * k, {{0, 8}});
    fusion.Relabel(8, 3);
    EXPECT_EQ(fusion.AssociationFrequency(8), 0.0);
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(3), 10.0);
    EXPECT_TRUE(fusion.IsPerson(3));
    // Box track 0 continuing on the relabelled track 3 is consistent: no reset.
    fusion.Update(kFrame_s * 10, {{0, 3}});
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(3), 11.0);
}

TEST(PeopleFusion, RelabelMergesWithExistingHistory) {
    PeopleFusion fusion{FusionConfig{}};
    fusion.Update(0.0, {{0, 1}});
    fusion.Update(kFrame_s, {{1, 2}});
    fusion.Update(2 * kFrame_s, {{0, 1}, {1, 2}});
    fusion.Relabel(2, 1);
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(1), 3.0);  // frames 0, 1, 2; frame 2 once
    EXPECT_EQ(fusion.AssociationFrequency(2), 0.0);
    fusion.Relabel(1, 1);  // no-op
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(1), 3.0);
}

TEST(PeopleFusion, LongerWindowNeedsMoreAssociations) {
    FusionConfig c;
    c.window_s = 2.0;
    PeopleFusion fusion{c};
    for (int k = 0; k < 3; ++k) fusion.Update(kFrame_s * k, {{0, 1}});
    EXPECT_DOUBLE_EQ(fusion.AssociationFrequency(1), 1.5);
    EXPECT_FALSE(fusion.IsPerson(1));  // 1.5 is not above gamma
    fusion.Update(kFrame_s * 3, {{0, 1}});
    EXPECT_TRUE(fusion.IsPerson(1));
}

}  // namespace
}  // namespace dynobs
