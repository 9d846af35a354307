#include "dynobs/core/wls_filter.hpp"

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/disparity_filter.hpp>

#include "dynobs/sim/scene.hpp"
#include "dynobs/sim/renderer.hpp"

namespace dynobs {
namespace {

constexpr int kRange = 64;  // disparity search range = first valid column
constexpr int kBlock = 5;
constexpr double kLambda = 8000.0, kSigma = 1.5;

/// A flat 16-bit disparity image [1/16 px].
cv::Mat Disparity16(cv::Size size, float px) {
    return cv::Mat(size, CV_16S, cv::Scalar(std::round(16.f * px)));
}

/// A grey guide with a horizontal ramp (so neighbours differ a little everywhere).
cv::Mat RampGuide(cv::Size size) {
    cv::Mat g(size, CV_8U);
    for (int v = 0; v < g.rows; ++v)
        for (int u = 0; u < g.cols; ++u) g.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(u % 4);
    return g;
}

TEST(WlsDisparityFilter, MatchesOpenCvDisparityWlsFilterOnRenderedFrames) {
    // The pipeline's matchers on frames of the demo scene, filtered by OpenCV's DisparityWLSFilter
    // (whose definition this filter follows) and by ours: the same confidence, and wherever the
    // pipeline keeps a disparity (confidence >= 200) the same one, but for rare ties of the
    // 1/16 px rounding that float sums in another order break the other way.
    const sim::Simulator sim(sim::DemoScene(), 7);
    auto left_matcher = cv::StereoSGBM::create(0, kRange, kBlock, 8 * kBlock * kBlock,
                                               32 * kBlock * kBlock, 1, 63, 10, 100, 2,
                                               cv::StereoSGBM::MODE_SGBM_3WAY);
    auto right_matcher = cv::ximgproc::createRightMatcher(left_matcher);
    auto opencv = cv::ximgproc::createDisparityWLSFilter(left_matcher);  // sets the raw mode
    opencv->setLambda(kLambda);
    opencv->setSigmaColor(kSigma);
    WlsDisparityFilter ours(kLambda, kSigma, kBlock);
    for (const int index : {12, 48}) {
        SCOPED_TRACE(testing::Message() << "frame " << index);
        const sim::RenderedFrame f = sim.Render(index);
        cv::Mat left, right, left16, right16, opencv16, disparity, confidence;
        cv::resize(f.left, left, f.left.size() / 2, 0, 0, cv::INTER_AREA);
        cv::resize(f.right, right, f.right.size() / 2, 0, 0, cv::INTER_AREA);
        left_matcher->compute(left, right, left16);
        right_matcher->compute(right, left, right16);
        opencv->filter(left16, left, opencv16, right16);
        ours.Filter(left16, right16, left, kRange, &disparity, &confidence);
        const cv::Mat opencv_confidence = opencv->getConfidenceMap();
        int kept = 0, equal = 0;
        for (int v = 0; v < left.rows; ++v) {
            for (int u = kRange; u < left.cols; ++u) {
                const float c = confidence.at<float>(v, u);
                ASSERT_NEAR(c, opencv_confidence.at<float>(v, u), 1e-3f) << u << "," << v;
                if (c < 200.f) continue;
                ++kept;
                const float expected = opencv16.at<std::int16_t>(v, u) / 16.f;
                ASSERT_NEAR(disparity.at<float>(v, u), expected, 1.f / 16.f + 1e-5f)
                    << u << "," << v;
                equal += disparity.at<float>(v, u) == expected ? 1 : 0;
            }
        }
        EXPECT_GT(kept, (left.cols - kRange) * left.rows / 2);  // the comparison saw most pixels
        EXPECT_GE(equal, kept - kept / 1000);
    }
}

TEST(WlsDisparityFilter, ColumnsWithoutAFullSearchRangeAreInvalid) {
    const cv::Size size(120, 30);
    WlsDisparityFilter wls(kLambda, kSigma, kBlock);
    cv::Mat disparity, confidence;
    wls.Filter(Disparity16(size, 5.f), Disparity16(size, -5.f), RampGuide(size), 40, &disparity,
               &confidence);
    ASSERT_EQ(disparity.size(), size);
    ASSERT_EQ(confidence.size(), size);
    for (int v = 0; v < size.height; ++v)
        for (int u = 0; u < 40; ++u) {
            EXPECT_EQ(disparity.at<float>(v, u), 0.f);
            EXPECT_EQ(confidence.at<float>(v, u), 0.f);
        }
}

TEST(WlsDisparityFilter, KeepsAConsistentConstantDisparity) {
    const cv::Size size(160, 40);
    WlsDisparityFilter wls(kLambda, kSigma, kBlock);
    cv::Mat disparity, confidence;
    wls.Filter(Disparity16(size, 7.25f), Disparity16(size, -7.25f), RampGuide(size), 32,
               &disparity, &confidence);
    for (int v = 0; v < size.height; ++v)
        for (int u = 32; u < size.width; ++u) {
            EXPECT_FLOAT_EQ(confidence.at<float>(v, u), 255.f);
            EXPECT_NEAR(disparity.at<float>(v, u), 7.25f, 1e-4f);
        }
}

TEST(WlsDisparityFilter, LeftRightMismatchOfTwoPixelsHasZeroConfidence) {
    // The right view says 9 px where the left says 7 px: beyond the 1.5 px check.
    const cv::Size size(160, 40);
    WlsDisparityFilter wls(kLambda, kSigma, kBlock);
    cv::Mat disparity, confidence;
    wls.Filter(Disparity16(size, 7.f), Disparity16(size, -9.f), RampGuide(size), 32, &disparity,
               &confidence);
    // Left pixel u looks at right column u - 7, inside the right view's valid [0, 128) for
    // u < 135; beyond that no right pixel exists and only the left's own weight counts.
    for (int v = 0; v < size.height; ++v) {
        EXPECT_EQ(confidence.at<float>(v, 100), 0.f);
        EXPECT_EQ(confidence.at<float>(v, 150), 255.f);
    }
}

TEST(WlsDisparityFilter, FillsAHoleFromItsOwnSideOfAGuideEdge) {
    // Guide: dark left half, bright right half. Disparity 10 px on the left, 20 px on the right;
    // a patch of the left half fails the left-right check. The smoother fills the patch from the
    // left half: the strong guide edge (weight exp(-150 / 1.5)) keeps the right half out.
    const cv::Size size(200, 60);
    cv::Mat guide(size, CV_8U, cv::Scalar(50));
    guide(cv::Rect(100, 0, 100, 60)).setTo(200);
    cv::Mat left16 = Disparity16(size, 10.f), right16 = Disparity16(size, -10.f);
    left16(cv::Rect(100, 0, 100, 60)).setTo(16 * 20);
    right16(cv::Rect(80, 0, 120, 60)).setTo(-16 * 20);  // right column r sees left r + d
    right16(cv::Rect(50, 20, 20, 20)).setTo(-16 * 30);  // left (60..79, 20..39): mismatch
    WlsDisparityFilter wls(kLambda, kSigma, kBlock);
    cv::Mat disparity, confidence;
    wls.Filter(left16, right16, guide, 20, &disparity, &confidence);
    EXPECT_EQ(confidence.at<float>(30, 70), 0.f);
    EXPECT_NEAR(disparity.at<float>(30, 70), 10.f, 1.f / 16.f);
    EXPECT_NEAR(disparity.at<float>(30, 95), 10.f, 1.f / 16.f);
    EXPECT_NEAR(disparity.at<float>(30, 105), 20.f, 1.f / 16.f);
}

}  // namespace
}  // namespace dynobs
