#include "dynobs/core/stereo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "dynobs/core/point_cloud.hpp"

namespace dynobs {
namespace {

constexpr int kWidth = 752, kHeight = 480;  // full-resolution input, as the paper's cameras

/// Seeded random texture: uniform noise blurred so SGBM blocks see structure, stretched to 0..255.
cv::Mat MakeTexture(int width, int height, unsigned seed) {
    cv::Mat noise(height, width, CV_32F);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> uniform(0.f, 255.f);
    for (int v = 0; v < height; ++v)
        for (int u = 0; u < width; ++u) noise.at<float>(v, u) = uniform(rng);
    cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
    cv::normalize(noise, noise, 0.0, 255.0, cv::NORM_MINMAX);
    cv::Mat texture;
    noise.convertTo(texture, CV_8U);
    return texture;
}

/// A rectified pair of two fronto-parallel textured planes: a background at disparity bg_px and a
/// foreground rectangle `fg` (left-image pixels) at disparity fg_px (full-resolution pixels).
/// A left pixel (u, v) on a plane of disparity d is seen at (u - d, v) in the right image.
struct StereoPair {
    cv::Mat left, right;
};

StereoPair MakeStereoPair(int bg_px, int fg_px, cv::Rect fg) {
    const int pad = std::max(bg_px, fg_px);
    const cv::Mat bg_tex = MakeTexture(kWidth + pad, kHeight, 1u);
    const cv::Mat fg_tex = MakeTexture(kWidth + pad, kHeight, 2u);
    StereoPair pair{cv::Mat(kHeight, kWidth, CV_8U), cv::Mat(kHeight, kWidth, CV_8U)};
    for (int v = 0; v < kHeight; ++v) {
        for (int u = 0; u < kWidth; ++u) {
            pair.left.at<uchar>(v, u) =
                fg.contains(cv::Point(u, v)) ? fg_tex.at<uchar>(v, u) : bg_tex.at<uchar>(v, u);
            // Right pixel u shows the foreground point of left column u + fg_px if there is one
            // (it occludes the background), else the background point of left column u + bg_px.
            const bool on_fg = fg.contains(cv::Point(u + fg_px, v));
            pair.right.at<uchar>(v, u) =
                on_fg ? fg_tex.at<uchar>(v, u + fg_px) : bg_tex.at<uchar>(v, u + bg_px);
        }
    }
    return pair;
}

StereoPair MakePlanePair(int disparity_px) { return MakeStereoPair(disparity_px, 0, cv::Rect()); }

struct ErrorStats {
    double median_px{0.0};
    double within_1px{0.0};  ///< fraction of interior pixels with |error| <= 1 (invalid = miss)
};

/// Error statistics over the pixels where `truth(u, v)` is > 0 (truth <= 0 = excluded).
template <typename Truth>
ErrorStats Evaluate(const DisparityImage& disparity, Truth truth) {
    std::vector<double> errors;
    for (int v = 0; v < disparity.height; ++v) {
        for (int u = 0; u < disparity.width; ++u) {
            const double t = truth(u, v);
            if (t <= 0.0) continue;
            const float d = disparity.at(u, v);
            errors.push_back(d > 0.f ? std::abs(d - t) : std::numeric_limits<double>::infinity());
        }
    }
    ErrorStats stats;
    if (errors.empty()) return stats;
    const size_t within = static_cast<size_t>(
        std::count_if(errors.begin(), errors.end(), [](double e) { return e <= 1.0; }));
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    stats.median_px = errors[errors.size() / 2];
    stats.within_1px = static_cast<double>(within) / static_cast<double>(errors.size());
    return stats;
}

/// Truth of a single plane at the downsampled size, excluding the left band without a full search
/// range and a margin of `m` pixels at the other borders.
auto PlaneTruth(const StereoConfig& c, double disparity_px, int w, int h, int m = 8) {
    return [=](int u, int v) {
        const bool interior = u >= c.num_disparities + m && u < w - m && v >= m && v < h - m;
        return interior ? disparity_px : 0.0;
    };
}

void ExpectAccurate(const ErrorStats& s) {
    EXPECT_LT(s.median_px, 0.5);
    EXPECT_GE(s.within_1px, 0.90);
}

TEST(Stereo, DefaultsMatchThePaperAndOpenCvRecommendations) {
    const StereoConfig c;
    EXPECT_EQ(c.downsample_factor, 2);  // paper Sec. V: block matching on downsampled images
    EXPECT_EQ(c.num_disparities, 64);
    EXPECT_EQ(c.block_size, 5);
    EXPECT_EQ(c.uniqueness_ratio, 10);
    EXPECT_EQ(c.speckle_window, 100);
    EXPECT_EQ(c.speckle_range, 2);
    EXPECT_TRUE(c.three_way);
    EXPECT_TRUE(c.wls_filter);  // paper Sec. III-A: SGBM + WLS filter
    EXPECT_DOUBLE_EQ(c.wls_lambda, 8000.0);
    EXPECT_DOUBLE_EQ(c.wls_sigma, 1.5);
    EXPECT_DOUBLE_EQ(c.min_wls_confidence, 200.0);
    EXPECT_TRUE(c.pad_left_border);
    EXPECT_EQ(Validate(c), "");
}

TEST(Stereo, ValidateRejectsEachBadField) {
    const auto expect_bad = [](auto mutate, const std::string& field) {
        StereoConfig c;
        mutate(c);
        const std::string message = Validate(c);
        EXPECT_NE(message.find(field), std::string::npos) << field << ": " << message;
    };
    expect_bad([](StereoConfig& c) { c.downsample_factor = 0; }, "downsample_factor");
    expect_bad([](StereoConfig& c) { c.downsample_factor = 9; }, "downsample_factor");
    expect_bad([](StereoConfig& c) { c.num_disparities = 0; }, "num_disparities");
    expect_bad([](StereoConfig& c) { c.num_disparities = 40; }, "num_disparities");
    expect_bad([](StereoConfig& c) { c.num_disparities = -16; }, "num_disparities");
    expect_bad([](StereoConfig& c) { c.block_size = 4; }, "block_size");
    expect_bad([](StereoConfig& c) { c.block_size = 33; }, "block_size");
    expect_bad([](StereoConfig& c) { c.block_size = -1; }, "block_size");
    expect_bad([](StereoConfig& c) { c.uniqueness_ratio = -1; }, "uniqueness_ratio");
    expect_bad([](StereoConfig& c) { c.uniqueness_ratio = 101; }, "uniqueness_ratio");
    expect_bad([](StereoConfig& c) { c.speckle_window = -1; }, "speckle_window");
    expect_bad([](StereoConfig& c) { c.speckle_range = -1; }, "speckle_range");
    expect_bad([](StereoConfig& c) { c.wls_lambda = 0.0; }, "wls_lambda");
    expect_bad([](StereoConfig& c) { c.wls_sigma = -1.0; }, "wls_sigma");
    expect_bad([](StereoConfig& c) { c.wls_sigma = std::nan(""); }, "wls_sigma");
    expect_bad([](StereoConfig& c) { c.min_wls_confidence = -0.5; }, "min_wls_confidence");
    expect_bad([](StereoConfig& c) { c.min_wls_confidence = 256.0; }, "min_wls_confidence");
}

TEST(Stereo, ValidateBoundsSizeLikeValuesAbsolutely) {
    StereoConfig c;
    c.num_disparities = 1600000;  // passed Validate once, then SGBM aborted after 12 GB
    EXPECT_NE(Validate(c).find("num_disparities must be a multiple of 16 in [16, 1024]"),
              std::string::npos)
        << Validate(c);
    c = StereoConfig{};
    c.speckle_window = 1 << 30;
    EXPECT_NE(Validate(c).find("speckle_window"), std::string::npos);
    c = StereoConfig{};
    c.wls_lambda = 1e300;
    EXPECT_NE(Validate(c).find("wls_lambda"), std::string::npos);
    c = StereoConfig{};
    c.num_disparities = kMaxNumDisparities;
    EXPECT_EQ(Validate(c), "");
}

TEST(Stereo, ValidateForImageNamesTheFieldAndTheRangeForThatImage) {
    StereoConfig c;
    EXPECT_EQ(ValidateForImage(c, kWidth, kHeight), "");
    c.num_disparities = 384;  // the 752 px image is 376 px wide at downsample_factor 2
    EXPECT_EQ(ValidateForImage(c, kWidth, kHeight),
              "num_disparities must be a multiple of 16 in [16, 368] for 752x480 images "
              "(376x240 at downsample_factor 2)");
    c.num_disparities = 368;
    EXPECT_EQ(ValidateForImage(c, kWidth, kHeight), "");
    c = StereoConfig{};
    c.block_size = 31;
    c.num_disparities = 16;
    EXPECT_NE(ValidateForImage(c, 64, 40).find("block_size must be odd and in [1, 19] for 64x40"),
              std::string::npos)
        << ValidateForImage(c, 64, 40);
    c = StereoConfig{};
    c.downsample_factor = 8;
    c.num_disparities = 16;
    EXPECT_NE(ValidateForImage(c, 100, 100).find("downsample_factor must be in [1, 6] for 100x100"),
              std::string::npos)
        << ValidateForImage(c, 100, 100);
    EXPECT_NE(ValidateForImage(StereoConfig{}, 10, 480).find("too small"), std::string::npos);
}

TEST(Stereo, ValidateAcceptsTheRangeLimits) {
    StereoConfig c;
    c.downsample_factor = 8;
    c.num_disparities = 16;
    c.block_size = 31;
    c.uniqueness_ratio = 100;
    c.speckle_window = 0;
    c.speckle_range = 0;
    c.min_wls_confidence = 255.0;
    EXPECT_EQ(Validate(c), "");
    c.downsample_factor = 1;
    c.block_size = 1;
    c.uniqueness_ratio = 0;
    EXPECT_EQ(Validate(c), "");
}

TEST(Stereo, CameraAtIsTheDownsampledCameraAndMatchesTheOutputSize) {
    StereoConfig config;
    config.downsample_factor = 4;
    config.num_disparities = 16;
    SgbmDisparity sgbm(config);
    const PinholeCamera full{450.0, 452.0, 370.0, 242.0, kWidth, kHeight, 0.11};
    const PinholeCamera expected = full.Downsampled(4);
    const PinholeCamera got = sgbm.CameraAt(full);
    EXPECT_DOUBLE_EQ(got.fx, expected.fx);
    EXPECT_DOUBLE_EQ(got.fy, expected.fy);
    EXPECT_DOUBLE_EQ(got.cx, expected.cx);
    EXPECT_DOUBLE_EQ(got.cy, expected.cy);
    EXPECT_EQ(got.width, expected.width);
    EXPECT_EQ(got.height, expected.height);
    EXPECT_DOUBLE_EQ(got.baseline_m, full.baseline_m);
    const StereoPair pair = MakePlanePair(16);
    const DisparityImage d = sgbm.Compute(pair.left, pair.right);
    EXPECT_EQ(d.width, got.width);
    EXPECT_EQ(d.height, got.height);
    EXPECT_EQ(d.values.size(), static_cast<size_t>(got.width * got.height));
}

TEST(Stereo, PlaneAtTwentyPixelsGivesTenPixelsAfterDownsamplingByTwo) {
    const StereoConfig config;
    SgbmDisparity sgbm(config);
    const StereoPair pair = MakePlanePair(20);
    const DisparityImage d = sgbm.Compute(pair.left, pair.right);
    ASSERT_EQ(d.width, kWidth / 2);
    ASSERT_EQ(d.height, kHeight / 2);
    ExpectAccurate(Evaluate(d, PlaneTruth(config, 10.0, d.width, d.height)));
}

TEST(Stereo, EveryModeCombinationRecoversThePlane) {
    for (const bool three_way : {true, false}) {
        for (const bool wls : {true, false}) {
            StereoConfig config;
            config.three_way = three_way;
            config.wls_filter = wls;
            SgbmDisparity sgbm(config);
            const StereoPair pair = MakePlanePair(24);
            const DisparityImage d = sgbm.Compute(pair.left, pair.right);
            SCOPED_TRACE(testing::Message() << "three_way " << three_way << " wls " << wls);
            ExpectAccurate(Evaluate(d, PlaneTruth(config, 12.0, d.width, d.height)));
        }
    }
}

TEST(Stereo, StepBetweenTwoPlanesKeepsBothDisparities) {
    // Foreground box at 60 px (30 after downsampling) in front of a background at 20 px (10).
    const cv::Rect fg(360, 120, 240, 240);
    const StereoPair pair = MakeStereoPair(20, 60, fg);
    for (const bool wls : {true, false}) {
        StereoConfig config;
        config.wls_filter = wls;
        SgbmDisparity sgbm(config);
        const DisparityImage d = sgbm.Compute(pair.left, pair.right);
        SCOPED_TRACE(testing::Message() << "wls " << wls);
        const cv::Rect box(fg.x / 2, fg.y / 2, fg.width / 2, fg.height / 2);
        const int m = 6;  // pixels next to the step are not scored
        const auto plane = PlaneTruth(config, 1.0, d.width, d.height);
        const auto foreground = [&](int u, int v) {
            const cv::Rect inner(box.x + m, box.y + m, box.width - 2 * m, box.height - 2 * m);
            return plane(u, v) > 0.0 && inner.contains(cv::Point(u, v)) ? 30.0 : 0.0;
        };
        // Background seen by both cameras: outside the box, and outside the band left of it
        // (width = disparity difference) that the box hides from the right camera.
        const auto background = [&](int u, int v) {
            const cv::Rect hidden(box.x - 20 - m, box.y - m, box.width + 20 + 2 * m,
                                  box.height + 2 * m);
            return plane(u, v) > 0.0 && !hidden.contains(cv::Point(u, v)) ? 10.0 : 0.0;
        };
        ExpectAccurate(Evaluate(d, foreground));
        ExpectAccurate(Evaluate(d, background));
    }
}

TEST(Stereo, ColourInputGivesTheSameDisparityAsGrey) {
    const StereoPair grey = MakePlanePair(20);
    StereoPair colour, colour4;
    cv::cvtColor(grey.left, colour.left, cv::COLOR_GRAY2BGR);
    cv::cvtColor(grey.right, colour.right, cv::COLOR_GRAY2BGR);
    cv::cvtColor(grey.left, colour4.left, cv::COLOR_GRAY2BGRA);
    cv::cvtColor(grey.right, colour4.right, cv::COLOR_GRAY2BGRA);
    SgbmDisparity sgbm{StereoConfig{}};
    const DisparityImage from_grey = sgbm.Compute(grey.left, grey.right);
    EXPECT_EQ(sgbm.Compute(colour.left, colour.right).values, from_grey.values);
    EXPECT_EQ(sgbm.Compute(colour4.left, colour4.right).values, from_grey.values);
}

TEST(Stereo, RepeatedFramesGiveIdenticalResults) {
    // The matchers and buffers are reused across frames; no state may leak between calls.
    SgbmDisparity sgbm{StereoConfig{}};
    const StereoPair a = MakePlanePair(20);
    const StereoPair b = MakePlanePair(40);
    const DisparityImage first = sgbm.Compute(a.left, a.right);
    sgbm.Compute(b.left, b.right);
    EXPECT_EQ(sgbm.Compute(a.left, a.right).values, first.values);
}

TEST(Stereo, ComputeIntoGivesComputesResultInTheCallersBuffer) {
    for (const std::string matcher : {"sgbm", "sgm"}) {
        SCOPED_TRACE(matcher);
        StereoConfig config;
        config.matcher = matcher;
        SgbmDisparity sgbm{config};
        SgbmDisparity reference{config};
        const StereoPair a = MakePlanePair(20);
        const StereoPair b = MakePlanePair(40);
        DisparityImage out;
        sgbm.ComputeInto(a.left, a.right, out);
        EXPECT_EQ(out.values, reference.Compute(a.left, a.right).values);
        const float* buffer = out.values.data();
        sgbm.ComputeInto(b.left, b.right, out);
        const DisparityImage expected = reference.Compute(b.left, b.right);
        EXPECT_EQ(out.width, expected.width);
        EXPECT_EQ(out.height, expected.height);
        EXPECT_EQ(out.values, expected.values);
        EXPECT_EQ(out.values.data(), buffer);  // the frame's buffer, not a new one
        // A smaller image after a larger one: its own size, every pixel written.
        const cv::Mat narrow = MakeTexture(128, 48, 8u);
        sgbm.ComputeInto(narrow, narrow, out);
        EXPECT_EQ(out.width, 64);
        EXPECT_EQ(out.values, std::vector<float>(64 * 24, 0.f));
    }
}

TEST(Stereo, ColumnsWithoutAFullSearchRangeAreInvalidWithoutPadding) {
    const StereoPair pair = MakePlanePair(20);
    for (const bool wls : {true, false}) {
        StereoConfig config;
        config.wls_filter = wls;
        config.pad_left_border = false;
        SgbmDisparity sgbm(config);
        const DisparityImage d = sgbm.Compute(pair.left, pair.right);
        for (int v = 0; v < d.height; ++v)
            for (int u = 0; u < config.num_disparities; ++u) ASSERT_LE(d.at(u, v), 0.f) << u;
    }
}

TEST(Stereo, PaddingGivesTheLeftBandItsTrueDisparity) {
    const StereoPair pair = MakePlanePair(20);  // 10 px after downsampling by 2
    StereoConfig config;
    config.min_wls_confidence = 0.0;
    const DisparityImage d = SgbmDisparity(config).Compute(pair.left, pair.right);
    int total = 0, good = 0;
    for (int v = 10; v < d.height - 10; ++v)
        for (int u = 16; u < config.num_disparities; ++u, ++total) good += std::abs(d.at(u, v) - 10.f) < 1.f;
    EXPECT_GT(good, total * 9 / 10) << good << " of " << total;
}

TEST(Stereo, ImagesNoWiderThanTheSearchRangeGiveAllInvalidPixels) {
    // 128 px -> 64 px after downsampling: no column has a full 64 px search range.
    for (const bool three_way : {true, false}) {
        for (const bool wls : {true, false}) {
            StereoConfig config;
            config.three_way = three_way;
            config.wls_filter = wls;
            SgbmDisparity sgbm(config);
            const cv::Mat narrow = MakeTexture(128, 48, 8u);
            const DisparityImage d = sgbm.Compute(narrow, narrow);
            EXPECT_EQ(d.width, 64);
            EXPECT_EQ(d.height, 24);
            EXPECT_EQ(d.values, std::vector<float>(64 * 24, 0.f));
            const DisparityImage none = sgbm.Compute(narrow.rowRange(0, 1), narrow.rowRange(0, 1));
            EXPECT_EQ(none.height, 0);
            EXPECT_TRUE(none.values.empty());
        }
    }
}

TEST(Stereo, UnmatchableRegionIsInvalidWithoutWls) {
    // A patch seen by the left camera only (the right one sees unrelated texture there) fails
    // the uniqueness / left-right checks: SGBM marks it invalid and the output keeps it <= 0.
    StereoPair pair = MakePlanePair(20);
    MakeTexture(120, 80, 7u).copyTo(pair.right(cv::Rect(380, 200, 120, 80)));
    StereoConfig config;
    config.wls_filter = false;
    const DisparityImage d = SgbmDisparity(config).Compute(pair.left, pair.right);
    int invalid = 0, total = 0;
    for (int v = 105; v < 135; ++v) {
        for (int u = 205; u < 245; ++u, ++total) invalid += d.at(u, v) <= 0.f;
    }
    EXPECT_GT(invalid, total * 8 / 10);
}

TEST(Stereo, ConfidenceThresholdOnlyRemovesPixels) {
    StereoPair pair = MakeStereoPair(20, 60, cv::Rect(360, 120, 240, 240));
    pair.left(cv::Rect(250, 40, 60, 40)).setTo(90);  // a textureless, low-confidence patch
    StereoConfig config;
    config.min_wls_confidence = 0.0;
    const DisparityImage all = SgbmDisparity(config).Compute(pair.left, pair.right);
    config.min_wls_confidence = 200.0;
    const DisparityImage kept = SgbmDisparity(config).Compute(pair.left, pair.right);
    ASSERT_EQ(all.values.size(), kept.values.size());
    size_t num_all = 0, num_kept = 0;
    for (size_t i = 0; i < all.values.size(); ++i) {
        num_all += all.values[i] > 0.f;
        if (kept.values[i] <= 0.f) continue;
        ++num_kept;
        ASSERT_EQ(kept.values[i], all.values[i]) << i;
    }
    EXPECT_LT(num_kept, num_all);
    EXPECT_GT(num_kept, num_all / 2);
}

TEST(Stereo, MismatchedOrUnsupportedInputIsAProgrammerError) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const StereoPair pair = MakePlanePair(20);
    const cv::Mat smaller = pair.right(cv::Rect(0, 0, kWidth - 16, kHeight)).clone();
    cv::Mat as_float;
    pair.right.convertTo(as_float, CV_32F);
    SgbmDisparity sgbm{StereoConfig{}};
#ifdef NDEBUG
    EXPECT_TRUE(sgbm.Compute(pair.left, smaller).values.empty());
    EXPECT_TRUE(sgbm.Compute(pair.left, as_float).values.empty());
    EXPECT_TRUE(sgbm.Compute(cv::Mat(), cv::Mat()).values.empty());
#else
    EXPECT_DEATH(sgbm.Compute(pair.left, smaller), "same size");
    EXPECT_DEATH(sgbm.Compute(pair.left, as_float), "same size");
    EXPECT_DEATH(sgbm.Compute(cv::Mat(), cv::Mat()), "same size");
#endif
}

/// Seeded depth image [m] in [0.5, 10] with a few invalid pixels (0, NaN, inf).
cv::Mat MakeDepth(int width, int height, unsigned seed) {
    cv::Mat depth(height, width, CV_32F);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> uniform(0.5f, 10.f);
    for (int v = 0; v < height; ++v)
        for (int u = 0; u < width; ++u) depth.at<float>(v, u) = uniform(rng);
    depth.at<float>(0, 0) = 0.f;
    depth.at<float>(1, 2) = std::numeric_limits<float>::quiet_NaN();
    depth.at<float>(3, 4) = std::numeric_limits<float>::infinity();
    depth.at<float>(5, 6) = -1.f;
    return depth;
}

TEST(Stereo, DisparityFromDepthIsFxTimesBaselineOverDepth) {
    const PinholeCamera cam{400.0, 400.0, 80.0, 60.0, 160, 120, 0.12};
    const cv::Mat depth = MakeDepth(160, 120, 3u);
    const DisparityImage d = DisparityFromDepth(depth, cam);
    ASSERT_EQ(d.width, 160);
    ASSERT_EQ(d.height, 120);
    EXPECT_EQ(d.at(0, 0), 0.f);
    EXPECT_EQ(d.at(2, 1), 0.f);
    EXPECT_EQ(d.at(4, 3), 0.f);
    EXPECT_EQ(d.at(6, 5), 0.f);
    EXPECT_NEAR(d.at(10, 20), 400.0 * 0.12 / depth.at<float>(20, 10), 1e-4);
}

TEST(Stereo, MillimetreDepthMatchesMetreDepth) {
    const PinholeCamera cam{400.0, 410.0, 80.0, 60.0, 160, 120, 0.12};
    cv::Mat mm(120, 160, CV_16U);
    std::mt19937 rng(4u);
    std::uniform_int_distribution<int> uniform(0, 12000);
    for (int v = 0; v < 120; ++v)
        for (int u = 0; u < 160; ++u) mm.at<uint16_t>(v, u) = static_cast<uint16_t>(uniform(rng));
    mm.at<uint16_t>(7, 7) = 0;
    cv::Mat metres;
    mm.convertTo(metres, CV_32F, 1e-3);
    const DisparityImage from_mm = DisparityFromDepth(mm, cam);
    const DisparityImage from_m = DisparityFromDepth(metres, cam);
    ASSERT_EQ(from_mm.values.size(), from_m.values.size());
    EXPECT_EQ(from_mm.at(7, 7), 0.f);
    for (size_t i = 0; i < from_m.values.size(); ++i)
        ASSERT_NEAR(from_mm.values[i], from_m.values[i], 1e-5f * (1.f + from_m.values[i])) << i;
}

TEST(Stereo, DepthToDisparityToCloudGivesBackTheDepth) {
    // Property over many pixels: z of DisparityToCloud(DisparityFromDepth(z)) == z.
    const PinholeCamera cam{380.0, 375.0, 101.3, 77.9, 200, 150, 0.09};
    const cv::Mat depth = MakeDepth(200, 150, 5u);
    const Cloud cloud = DisparityToCloud(DisparityFromDepth(depth, cam), cam);
    size_t i = 0;
    for (int v = 0; v < depth.rows; ++v) {
        for (int u = 0; u < depth.cols; ++u) {
            const float z = depth.at<float>(v, u);
            if (!(z > 0.f) || std::isinf(z)) continue;  // invalid pixels give no point
            ASSERT_LT(i, cloud.size());
            const Eigen::Vector3f& p = cloud[i++];
            ASSERT_NEAR(p.z(), z, 1e-4f * z);
            const auto uv = cam.Project(p);
            ASSERT_TRUE(uv.has_value());
            ASSERT_NEAR(uv->x(), static_cast<float>(u), 1e-3f);
            ASSERT_NEAR(uv->y(), static_cast<float>(v), 1e-3f);
        }
    }
    EXPECT_EQ(i, cloud.size());
    EXPECT_EQ(cloud.size(), static_cast<size_t>(200 * 150 - 4));
}

TEST(Stereo, DepthOfTheWrongSizeOrTypeIsAProgrammerError) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const PinholeCamera cam{400.0, 400.0, 80.0, 60.0, 160, 120, 0.12};
    const cv::Mat wrong_size(60, 80, CV_32F, cv::Scalar(1.0));
    const cv::Mat wrong_type(120, 160, CV_8U, cv::Scalar(1));
    PinholeCamera mono = cam;
    mono.baseline_m = 0.0;
    const cv::Mat good(120, 160, CV_32F, cv::Scalar(1.0));
#ifdef NDEBUG
    EXPECT_TRUE(DisparityFromDepth(wrong_size, cam).values.empty());
    EXPECT_TRUE(DisparityFromDepth(wrong_type, cam).values.empty());
    EXPECT_TRUE(DisparityFromDepth(good, mono).values.empty());
#else
    EXPECT_DEATH(DisparityFromDepth(wrong_size, cam), "DisparityFromDepth");
    EXPECT_DEATH(DisparityFromDepth(wrong_type, cam), "DisparityFromDepth");
    EXPECT_DEATH(DisparityFromDepth(good, mono), "DisparityFromDepth");
#endif
}

}  // namespace
}  // namespace dynobs
