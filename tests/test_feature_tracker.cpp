/// The image side of the stereo odometry: corners found over the whole view, followed with
/// subpixel accuracy under the same ids, their disparity read where it is reliable only.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include <opencv2/imgproc.hpp>

#include "dynobs/core/config_error.hpp"
#include "dynobs/core/feature_tracker.hpp"

namespace dynobs {
namespace {

/// A seeded random texture: noise blurred to blobs of a few pixels, full contrast.
cv::Mat Texture(int width, int height, unsigned seed) {
    cv::Mat noise(height, width, CV_32F);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::UNIFORM, 0.0, 255.0);
    cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
    cv::Mat out;
    cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
    noise.convertTo(out, CV_8U);
    return out;
}

cv::Mat Shifted(const cv::Mat& image, double dx, double dy) {
    const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
    cv::Mat out;
    cv::warpAffine(image, out, M, image.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
    return out;
}

DisparityImage ConstantDisparity(int width, int height, float d) {
    DisparityImage disparity;
    disparity.width = width;
    disparity.height = height;
    disparity.values.assign(static_cast<size_t>(width * height), d);
    return disparity;
}

TEST(FeatureTrackerConfig, DefaultsAreValidAndBadFieldsAreNamed) {
    EXPECT_EQ(Validate(FeatureTrackerConfig{}), "");
    FeatureTrackerConfig c;
    c.window_px = 8;
    EXPECT_NE(Validate(c).find("window_px"), std::string::npos);
    c = {};
    c.max_features = 2;
    EXPECT_NE(Validate(c).find("max_features"), std::string::npos);
    c = {};
    c.downsample_factor = 0;
    EXPECT_THROW(FeatureTracker{c}, ConfigError);
}

TEST(FeatureTracker, FollowsASubpixelShiftUnderTheSameIds) {
    const cv::Mat first = Texture(752, 480, 1);
    const DisparityImage disparity = ConstantDisparity(376, 240, 10.f);
    FeatureTracker tracker(FeatureTrackerConfig{});
    const FeatureFrame a = tracker.Track(first, disparity, 2);
    ASSERT_GE(a.features.size(), 200u);
    EXPECT_EQ(a.tracked, 0);
    // Spread over the view: every cell of a 4 x 3 grid has corners.
    std::map<int, int> cells;
    for (const Feature& f : a.features) ++cells[static_cast<int>(f.u / 188) * 3 + static_cast<int>(f.v / 160)];
    EXPECT_EQ(cells.size(), 12u);
    const double dx = 3.4, dy = -1.7;
    const FeatureFrame b = tracker.Track(Shifted(first, dx, dy), disparity, 2);
    std::map<int, Feature> before;
    for (const Feature& f : a.features) before[f.id] = f;
    int followed = 0;
    double sum_error = 0.0;
    for (const Feature& f : b.features) {
        const auto it = before.find(f.id);
        if (it == before.end()) continue;
        ++followed;
        sum_error += std::hypot(f.u - it->second.u - dx, f.v - it->second.v - dy);
    }
    EXPECT_EQ(followed, b.tracked);
    EXPECT_GE(followed, static_cast<int>(0.9 * a.features.size()));
    EXPECT_LT(sum_error / followed, 0.15) << "mean error of the tracked corners [px]";
    // Each corner's disparity is the map's, in full-resolution pixels.
    for (const Feature& f : b.features) EXPECT_FLOAT_EQ(f.disparity, 20.f);
}

TEST(FeatureTracker, ABlankFrameLosesEveryTrackWithoutFailing) {
    FeatureTracker tracker(FeatureTrackerConfig{});
    const DisparityImage disparity = ConstantDisparity(376, 240, 10.f);
    ASSERT_FALSE(tracker.Track(Texture(752, 480, 2), disparity, 2).features.empty());
    const FeatureFrame blank = tracker.Track(cv::Mat(480, 752, CV_8UC1, cv::Scalar(128)), disparity, 2);
    EXPECT_TRUE(blank.features.empty());
    // A smooth ramp has gradients but no corners: nothing to follow either.
    cv::Mat ramp(480, 752, CV_8UC1);
    for (int u = 0; u < ramp.cols; ++u) ramp.col(u).setTo(u * 255 / ramp.cols);
    EXPECT_TRUE(tracker.Track(ramp, disparity, 2).features.empty());
    // Another image size restarts the tracks.
    const FeatureFrame small = tracker.Track(Texture(320, 240, 3), ConstantDisparity(160, 120, 4.f), 2);
    EXPECT_EQ(small.tracked, 0);
    EXPECT_FALSE(small.features.empty());
}

TEST(DisparityAt, ScalesToFullResolutionAndRefusesDepthEdgesAndHoles) {
    DisparityImage d = ConstantDisparity(20, 10, 8.f);
    EXPECT_FLOAT_EQ(DisparityAt(d, 2, 10.f, 10.f), 16.f);
    d.values[static_cast<size_t>(5 * 20 + 6)] = 12.f;  // a depth edge next to (5, 5)
    EXPECT_FLOAT_EQ(DisparityAt(d, 2, 10.f, 10.f), 0.f);
    d.values[static_cast<size_t>(5 * 20 + 6)] = 0.f;  // a hole next to it
    EXPECT_FLOAT_EQ(DisparityAt(d, 2, 10.f, 10.f), 0.f);
    EXPECT_FLOAT_EQ(DisparityAt(d, 2, 0.f, 0.f), 0.f);      // the border
    EXPECT_FLOAT_EQ(DisparityAt(d, 2, 500.f, 10.f), 0.f);   // outside
}

}  // namespace
}  // namespace dynobs
