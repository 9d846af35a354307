#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "dynobs/core/sgm_matcher.hpp"
#include "dynobs/core/stereo.hpp"
#include "dynobs/sim/renderer.hpp"
#include "dynobs/sim/scene.hpp"

namespace dynobs {
namespace {

constexpr int kD = 64;  // the pipeline's search range

/// Seeded texture: uniform noise blurred by `sigma`, stretched to 0..255, CV_32F.
cv::Mat Texture(int width, int height, unsigned seed, double sigma = 1.5) {
    cv::Mat noise(height, width, CV_32F);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::UNIFORM, 0.f, 255.f);
    cv::GaussianBlur(noise, noise, cv::Size(0, 0), sigma);
    cv::normalize(noise, noise, 0.0, 255.0, cv::NORM_MINMAX);
    return noise;
}

struct Pair {
    cv::Mat left, right;
};

/// A plane of disparity d(u) = d0 + slope * u (left pixels): the right pixel x sees the texture
/// point of left column (x + d0) / (1 - slope).
Pair PlanePair(int width, int height, double d0, double slope, unsigned seed = 1u) {
    const cv::Mat tex = Texture(width + 64, height, seed);
    cv::Mat map_x(height, width, CV_32F), map_y(height, width, CV_32F);
    for (int v = 0; v < height; ++v)
        for (int x = 0; x < width; ++x) {
            map_x.at<float>(v, x) = static_cast<float>((x + d0) / (1.0 - slope));
            map_y.at<float>(v, x) = static_cast<float>(v);
        }
    Pair p;
    tex(cv::Rect(0, 0, width, height)).convertTo(p.left, CV_8U);
    cv::Mat right;
    cv::remap(tex, right, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    right.convertTo(p.right, CV_8U);
    return p;
}

struct Result {
    cv::Mat left16, right16;
};

Result Match(const Pair& p, const SgmConfig& config, int uniqueness = 0,
             SgmKernel kernel = SgmKernel::kSimd, int block = 3) {
    SgmMatcher matcher(config, kD, block, uniqueness, kernel);
    Result r;
    matcher.Compute(p.left, p.right, &r.left16, &r.right16);
    return r;
}

SgmConfig WithCost(const std::string& cost, int paths = 5) {
    SgmConfig c;
    c.cost = cost;
    c.paths = paths;
    return c;
}

/// Share of interior left pixels (u >= D + margin) within `tol` px of d0 + slope * u.
double ShareWithin(const cv::Mat& left16, double d0, double slope, double tol, int margin = 8) {
    int good = 0, total = 0;
    for (int v = margin; v < left16.rows - margin; ++v)
        for (int u = kD + margin; u < left16.cols - margin; ++u, ++total) {
            const double d = left16.at<std::int16_t>(v, u) / 16.0;
            good += std::abs(d - (d0 + slope * u)) <= tol;
        }
    return static_cast<double>(good) / total;
}

TEST(SgmMatcher, ConstantDisparityIsRecoveredWithinAQuarterPixel) {
    const Pair p = PlanePair(240, 80, 17.0, 0.0);
    for (const char* cost : {"census", "bt"})
        for (int paths : {4, 5, 8})
            EXPECT_GE(ShareWithin(Match(p, WithCost(cost, paths)).left16, 17.0, 0.0, 0.25), 0.99)
                << cost << " " << paths;
}

TEST(SgmMatcher, SlantedPlaneIsRecoveredWithinAQuarterPixel) {
    // 14 px at the left edge to 26 px at the right: every subpixel phase.
    const Pair p = PlanePair(240, 80, 14.0, 0.05);
    for (const char* cost : {"census", "bt"}) {
        const Result r = Match(p, WithCost(cost));
        EXPECT_GE(ShareWithin(r.left16, 14.0, 0.05, 0.25), 0.95) << cost;
        EXPECT_LT(ShareWithin(r.left16, 14.0, 0.05, 0.25), 1.01);
        EXPECT_LT(ShareWithin(r.left16, 15.0, 0.05, 0.25), 0.05) << cost;  // it can fail
    }
}

TEST(SgmMatcher, RightViewAgreesWithTheLeftAlongTheDiagonal) {
    const Pair p = PlanePair(240, 80, 14.0, 0.05);
    const Result r = Match(p, WithCost("census"));
    int consistent = 0, total = 0;
    for (int v = 0; v < r.left16.rows; ++v)
        for (int u = kD; u < r.left16.cols; ++u) {
            const int dl = r.left16.at<std::int16_t>(v, u);
            const int x = u - (dl + 8) / 16;
            if (x + kD > r.left16.cols) continue;  // the right view's search range leaves it
            ++total;
            consistent += x > 0 && std::abs(dl + r.right16.at<std::int16_t>(v, x)) <= 8;
        }
    EXPECT_GE(static_cast<double>(consistent) / total, 0.97);
}

TEST(SgmMatcher, InvalidColumnsFollowOpenCvsLeftAndRightMatchers) {
    const Pair p = PlanePair(200, 40, 10.0, 0.0);
    const Result r = Match(p, WithCost("census"));
    auto sgbm = cv::StereoSGBM::create(0, kD, 5, 200, 800, 1000000, 63, 0, 0, 0,
                                       cv::StereoSGBM::MODE_SGBM_3WAY);
    cv::Mat left16;
    sgbm->compute(p.left, p.right, left16);
    for (int u = 0; u < 200; ++u) {
        const bool ours = r.left16.at<std::int16_t>(20, u) == -16;
        EXPECT_EQ(ours, left16.at<std::int16_t>(20, u) == -16) << "left u " << u;
        // OpenCV's right matcher (ximgproc::createRightMatcher) leaves x = 0 and x > W - D.
        EXPECT_EQ(r.right16.at<std::int16_t>(20, u) == -16 * kD, u == 0 || u > 200 - kD)
            << "right x " << u;
    }
}

TEST(SgmMatcher, SimdAndScalarGiveTheSameBits) {
    // Odd sizes for the tails of every loop; independent images, so that costs and sums are
    // large and varied; the 11 px window with a large P2 makes sums saturate.
    Pair p;
    Texture(203, 37, 7u, 0.8).convertTo(p.left, CV_8U);
    Texture(203, 37, 8u, 0.8).convertTo(p.right, CV_8U);
    for (const char* cost : {"census", "bt"})
        for (int paths : {4, 5, 8})
            for (int uniqueness : {0, 10})
                for (int block : {1, 3, 11}) {
                    SgmConfig c = WithCost(cost, paths);
                    if (block == 11) c.p2 = 255;
                    const Result scalar = Match(p, c, uniqueness, SgmKernel::kScalar, block);
                    for (SgmKernel k : {SgmKernel::kSimd, SgmKernel::kBaselineSimd}) {
                        const Result simd = Match(p, c, uniqueness, k, block);
                        const std::string what = std::string(cost) + " " + std::to_string(paths) +
                                                 " " + std::to_string(uniqueness) + " " +
                                                 std::to_string(block);
                        EXPECT_EQ(cv::norm(simd.left16, scalar.left16, cv::NORM_INF), 0.0) << what;
                        EXPECT_EQ(cv::norm(simd.right16, scalar.right16, cv::NORM_INF), 0.0)
                            << what;
                    }
                }
}

TEST(SgmMatcher, UniquenessRejectsATexturelessRegion) {
    // The top half is flat grey with independent sensor noise (+-2) in each image: no disparity
    // is better than the others there. Every path of the 5 comes from above or along the row,
    // so none brings the texture of the bottom half into it.
    Pair p = PlanePair(240, 80, 17.0, 0.0);
    cv::Mat noise(40, 240, CV_8U);
    for (cv::Mat* image : {&p.left, &p.right}) {
        cv::randu(noise, 126, 131);
        noise.copyTo((*image)(cv::Rect(0, 0, 240, 40)));
    }
    const auto share_invalid = [](const cv::Mat& left16, int v0, int v1) {
        int invalid = 0, total = 0;
        for (int v = v0; v < v1; ++v)
            for (int u = kD; u < left16.cols; ++u, ++total)
                invalid += left16.at<std::int16_t>(v, u) == -16;
        return static_cast<double>(invalid) / total;
    };
    for (const char* cost : {"census", "bt"}) {
        const Result unique = Match(p, WithCost(cost), 15);
        EXPECT_GE(share_invalid(unique.left16, 4, 36), 0.6) << cost;
        EXPECT_LE(share_invalid(unique.left16, 48, 76), 0.02) << cost;  // texture: kept
        EXPECT_EQ(share_invalid(Match(p, WithCost(cost), 0).left16, 4, 36), 0.0) << cost;
    }
}

TEST(SgmMatcher, ImagesNoWiderThanTheSearchRangeAreAllInvalid) {
    for (int width : {1, 40, kD}) {
        Pair p;
        Texture(width, 30, 3u).convertTo(p.left, CV_8U);
        p.right = p.left.clone();
        const Result r = Match(p, WithCost("census"));
        ASSERT_EQ(r.left16.size(), p.left.size());
        EXPECT_EQ(cv::countNonZero(r.left16 != -16), 0) << width;
        EXPECT_EQ(cv::countNonZero(r.right16 != -16 * kD), 0) << width;
    }
    Pair p;  // one column more: the last column of the left view is matched
    Texture(kD + 1, 30, 3u).convertTo(p.left, CV_8U);
    p.right = p.left.clone();
    EXPECT_EQ(Match(p, WithCost("census")).left16.at<std::int16_t>(15, kD), 0);
}

TEST(SgmMatcher, DefaultsAreValidAndEachBadFieldIsNamed) {
    const SgmConfig defaults;
    EXPECT_EQ(defaults.cost, "census");
    EXPECT_EQ(defaults.paths, 5);
    EXPECT_EQ(defaults.block_size, 3);
    EXPECT_EQ(defaults.P1(3), 2 * 9);
    EXPECT_EQ(defaults.P2(3), 16 * 9);
    EXPECT_EQ(WithCost("bt").P1(5), 8 * 25);  // OpenCV's recommendation for SGBM
    EXPECT_EQ(WithCost("bt").P2(5), 32 * 25);
    EXPECT_EQ(Validate(defaults), "");
    const auto expect_bad = [](auto mutate, const std::string& message) {
        SgmConfig c;
        mutate(c);
        EXPECT_EQ(Validate(c), message);
    };
    expect_bad([](SgmConfig& c) { c.cost = "sad"; }, "cost must be census or bt, not 'sad'");
    expect_bad([](SgmConfig& c) { c.paths = 6; }, "paths must be 4, 5 or 8");
    expect_bad([](SgmConfig& c) { c.block_size = 4; }, "block_size must be 0 or odd in [1, 11]");
    expect_bad([](SgmConfig& c) { c.block_size = 13; }, "block_size must be 0 or odd in [1, 11]");
    expect_bad([](SgmConfig& c) { c.p1 = -1; }, "p1 must be in [0, 255]");
    expect_bad([](SgmConfig& c) { c.p2 = 256; }, "p2 must be in [0, 255]");
    expect_bad([](SgmConfig& c) { c.p1 = 20; }, "p2 must be at least p1");
    EXPECT_THROW(SgmMatcher(WithCost("sad"), kD, 3, 0), std::invalid_argument);
}

TEST(SgmMatcher, StereoConfigNamesTheMatcherAndTheSgmFields) {
    StereoConfig c;
    EXPECT_EQ(c.matcher, "sgbm");  // OpenCV's until the suite's MOTA has been compared
    c.matcher = "bm";
    EXPECT_EQ(Validate(c), "matcher must be sgbm or sgm, not 'bm'");
    c.matcher = "sgm";
    EXPECT_EQ(Validate(c), "");
    c.sgm.paths = 3;
    EXPECT_EQ(Validate(c), "sgm.paths must be 4, 5 or 8");
    c.sgm.paths = 5;
    c.sgm.block_size = 0;  // takes block_size
    c.block_size = 13;
    EXPECT_EQ(Validate(c), "sgm.block_size 0 takes block_size, which must then be at most 11");
}

TEST(SgmMatcher, WlsPipelineWithTheSgmMatcherRecoversTwoPlanes) {
    // Full-resolution input as the pipeline gets it: a background at 40 px and a box at 80 px
    // (20 and 40 px after the downsampling by 2), through shrink, pad, both views, WLS.
    const Pair bg = PlanePair(752 + 100, 480, 40.0, 0.0, 1u);
    const Pair fg = PlanePair(752 + 100, 480, 80.0, 0.0, 2u);
    const cv::Rect box(400, 150, 200, 180);
    Pair p{bg.left(cv::Rect(0, 0, 752, 480)).clone(), bg.right(cv::Rect(0, 0, 752, 480)).clone()};
    fg.left(box).copyTo(p.left(box));
    fg.right(box - cv::Point(80, 0)).copyTo(p.right(box - cv::Point(80, 0)));
    for (const char* cost : {"census", "bt"}) {
        StereoConfig config;
        config.matcher = "sgm";
        config.sgm.cost = cost;
        SgbmDisparity stereo(config);
        const DisparityImage d = stereo.Compute(p.left, p.right);
        ASSERT_EQ(d.width, 376);
        int good = 0, total = 0;
        for (int v = 10; v < 230; ++v)
            for (int u = 10; u < 366; ++u) {
                const bool on_box = u >= 205 && u < 295 && v >= 80 && v < 160;
                const bool near_edge = u >= 150 && u < 310 && v >= 65 && v < 175 && !on_box;
                if (near_edge) continue;  // occlusions and the WLS edge band
                ++total;
                good += std::abs(d.at(u, v) - (on_box ? 40.f : 20.f)) <= 1.f;
            }
        EXPECT_GE(static_cast<double>(good) / total, 0.9) << cost;
    }
}

/// Shares of valid disparities over the pixels with depth (not sky) at u >= 64, and of those
/// within 1 px of the rendered depth, as Sim.StereoPairAgreesWithDepthUnderSgbm counts them.
std::pair<double, double> AgreementWithDepth(const std::string& matcher, const std::string& cost,
                                             int frame) {
    const sim::Simulator sim(sim::EndToEndScene(), 11);
    const PinholeCamera cam = sim.camera();
    const sim::RenderedFrame f = sim.Render(frame);
    StereoConfig config;  // raw SGM: uniqueness, left-right check and speckle filter, no WLS
    config.matcher = matcher;
    config.downsample_factor = 1;
    config.wls_filter = false;
    config.pad_left_border = false;
    config.sgm.cost = cost;
    SgbmDisparity stereo(config);
    const DisparityImage d = stereo.Compute(f.left, f.right);
    int textured = 0, valid = 0, good = 0;
    for (int v = 0; v < cam.height; ++v)
        for (int u = kD; u < cam.width; ++u) {
            const float z = f.depth.at<float>(v, u);
            if (z <= 0.f) continue;
            ++textured;
            if (d.at(u, v) <= 0.f) continue;
            ++valid;
            good += std::abs(d.at(u, v) - cam.fx * cam.baseline_m / z) <= 1.0;
        }
    return {static_cast<double>(valid) / textured, static_cast<double>(good) / valid};
}

/// Issue 17's target is OpenCV's rate, >= 99.4 % within 1 px
/// (Sim.StereoPairAgreesWithDepthUnderSgbm; 99.79 % and 99.74 % through SgbmDisparity here). The bt
/// cost meets it (99.58 %, 99.56 %); the census cost, the better one on ETH3D, does not (98.66
/// %, 98.93 %): its floor is guarded here.
TEST(SgmMatcher, SimulatorDisparitiesAreWithinOnePixelOfTheRenderedDepth) {
    for (const int frame : {0, 40}) {
        const auto [valid_sgbm, good_sgbm] = AgreementWithDepth("sgbm", "census", frame);
        const auto [valid_bt, good_bt] = AgreementWithDepth("sgm", "bt", frame);
        const auto [valid_census, good_census] = AgreementWithDepth("sgm", "census", frame);
        std::printf(
            "frame %d, valid and within 1 px: sgbm %.4f %.4f, sgm bt %.4f %.4f, "
            "sgm census %.4f %.4f\n",
            frame, valid_sgbm, good_sgbm, valid_bt, good_bt, valid_census, good_census);
        for (const double valid : {valid_sgbm, valid_bt, valid_census})
            EXPECT_GT(valid, 0.98) << "frame " << frame;
        EXPECT_GE(good_sgbm, 0.994) << "frame " << frame;
        EXPECT_GE(good_bt, 0.994) << "frame " << frame;
        EXPECT_GE(good_census, 0.985) << "frame " << frame;
    }
}

}  // namespace
}  // namespace dynobs
