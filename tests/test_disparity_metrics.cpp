#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <optional>

#include "dynobs/eval/disparity_metrics.hpp"
#include "dynobs/report/eval_io.hpp"

using namespace dynobs;

namespace {

DisparityImage Image(int width, int height, std::vector<float> values) {
    DisparityImage d;
    d.width = width;
    d.height = height;
    d.values = std::move(values);
    return d;
}

}  // namespace

TEST(DisparityMetrics, BadRatesErrorAndDensityByHand) {
    const float inf = std::numeric_limits<float>::infinity();
    // GT: 6 valid pixels (inf, 0 and -1 are invalid). Estimate: errors 0, 0.5, 1.5, 2.5, 3.5
    // and one missing (0) estimate.
    const DisparityImage gt = Image(3, 3, {10, 10, 10, 10, 10, 10, inf, 0, -1});
    const DisparityImage est = Image(3, 3, {10, 10.5f, 8.5f, 12.5f, 13.5f, 0, 5, 5, 5});
    const DisparityMetrics m = EvaluateDisparity(est, gt);
    EXPECT_EQ(m.num_gt_valid, 6);
    EXPECT_EQ(m.num_estimated, 5);
    EXPECT_DOUBLE_EQ(*m.bad1, 3.0 / 5.0);
    EXPECT_DOUBLE_EQ(*m.bad2, 2.0 / 5.0);
    EXPECT_DOUBLE_EQ(*m.bad3, 1.0 / 5.0);
    EXPECT_DOUBLE_EQ(*m.mae_px, 8.0 / 5.0);
    EXPECT_DOUBLE_EQ(*m.density, 5.0 / 6.0);
}

TEST(DisparityMetrics, ErrorExactlyAtThresholdIsNotBad) {
    const DisparityMetrics m = EvaluateDisparity(Image(1, 1, {12}), Image(1, 1, {10}));
    EXPECT_DOUBLE_EQ(*m.bad1, 1.0);
    EXPECT_DOUBLE_EQ(*m.bad2, 0.0);  // |error| = 2 is not above 2
}

TEST(DisparityMetrics, NoValidPixelsGiveUndefinedRates) {
    const DisparityMetrics none = EvaluateDisparity(Image(1, 1, {1}), Image(1, 1, {0}));
    EXPECT_EQ(none.num_gt_valid, 0);
    EXPECT_FALSE(none.bad2);
    EXPECT_FALSE(none.density);
    const DisparityMetrics missing = EvaluateDisparity(Image(1, 1, {0}), Image(1, 1, {4}));
    EXPECT_FALSE(missing.mae_px);
    EXPECT_DOUBLE_EQ(*missing.density, 0.0);
}

TEST(DisparityMetrics, UpsampleScalesValuesAndLeavesCroppedBorderInvalid) {
    // A 2x1 disparity of a 5x3 image shrunk by 2 (SgbmDisparity crops to 4x2).
    const DisparityImage up = UpsampleDisparity(Image(2, 1, {1.5f, 0}), 2, 5, 3);
    ASSERT_EQ(up.width, 5);
    ASSERT_EQ(up.height, 3);
    EXPECT_FLOAT_EQ(up.at(0, 0), 3.f);
    EXPECT_FLOAT_EQ(up.at(1, 1), 3.f);
    EXPECT_FLOAT_EQ(up.at(2, 0), 0.f);  // invalid stays invalid
    EXPECT_FLOAT_EQ(up.at(4, 0), 0.f);  // the cropped column
    EXPECT_FLOAT_EQ(up.at(0, 2), 0.f);  // the cropped row
}

namespace {

/// The metrics of SgbmDisparity(config) on an ETH3D scene at the ground truth's (full) resolution,
/// or nothing without the data.
std::optional<DisparityMetrics> Eth3dMetrics(const std::string& scene, const StereoConfig& config) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(DYNOBS_SHARED_DIR) / "data" / "eth3d-twoview" / scene;
    if (!fs::is_directory(dir)) return std::nullopt;
    const cv::Mat left = cv::imread((dir / "im0.png").string(), cv::IMREAD_COLOR);
    const cv::Mat right = cv::imread((dir / "im1.png").string(), cv::IMREAD_COLOR);
    const DisparityImage gt = LoadPfmDisparity((dir / "disp0.pfm").string());
    SgbmDisparity stereo(config);
    return EvaluateDisparity(UpsampleDisparity(stereo.Compute(left, right),
                                               config.downsample_factor, gt.width, gt.height),
                             gt);
}

}  // namespace

/// Real data: the default SGBM + WLS (downsample 2) on ETH3D, compared at full resolution. The
/// measured bad2 (docs/evaluation.md) was 6.77 % (playground) and 2.02 % (terrace).
TEST(DisparityMetrics, SgbmOnEth3dMatchesMeasuredBad2) {
    for (const auto& [scene, bad2] : {std::pair{"playground", 0.0677}, {"terrace", 0.0202}}) {
        const std::optional<DisparityMetrics> m = Eth3dMetrics(scene, StereoConfig{});
        if (!m) GTEST_SKIP() << "ETH3D data missing, test skipped";
        ASSERT_TRUE(m->bad2) << scene;
        EXPECT_LT(*m->bad2, bad2 + 0.01) << scene;
        EXPECT_GT(*m->density, 0.85) << scene;
    }
}

/// Issue 17's accuracy target for stereo.matcher sgm (census, its default): bad2 within 0.5
/// points of SGBM's above, at a density no more than a point below SGBM's (90.95 %, 96.38 %).
/// Measured: 7.11 % at 90.63 % (playground), 1.40 % at 95.83 % (terrace).
TEST(DisparityMetrics, SgmOnEth3dIsWithinHalfAPointOfSgbm) {
    const struct {
        const char* scene;
        double bad2, density;
    } sgbm[] = {{"playground", 0.0677, 0.9095}, {"terrace", 0.0202, 0.9638}};
    StereoConfig config;
    config.matcher = "sgm";
    for (const auto& [scene, bad2, density] : sgbm) {
        const std::optional<DisparityMetrics> m = Eth3dMetrics(scene, config);
        if (!m) GTEST_SKIP() << "ETH3D data missing, test skipped";
        ASSERT_TRUE(m->bad2) << scene;
        EXPECT_LE(*m->bad2, bad2 + 0.005) << scene;
        EXPECT_GE(*m->density, density - 0.01) << scene;
    }
}
