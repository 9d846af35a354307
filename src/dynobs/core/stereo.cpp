#include "dynobs/core/stereo.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/disparity_filter.hpp>

#include "dynobs/core/config_error.hpp"
#include "dynobs/core/wls_filter.hpp"

namespace dynobs {
namespace {

/// Left-right consistency tolerance of SGBM [px]; 1 is OpenCV's effective minimum.
constexpr int kDisp12MaxDiff = 1;
/// A left-right tolerance that disables OpenCV's check (the value its WLS filter sets).
constexpr int kNoLeftRightCheck = 1000000;
/// Truncation of the Sobel-like prefilter, as in OpenCV's stereo_match and WLS samples.
constexpr int kPreFilterCap = 63;
/// SGBM and WLS return fixed-point disparities with 4 fractional bits.
constexpr float kDispScale = 1.f / 16.f;
/// Speckle filter bounds: a window beyond a megapixel or a range beyond the largest search
/// range is no filter at all.
constexpr int kMaxSpeckleWindow = 1 << 20;
constexpr int kMaxSpeckleRange = kMaxNumDisparities;
/// The smallest downsampled image side ValidateForImage accepts [px] (one SGBM search step).
constexpr int kMinMatchSide = 16;

/// 8-bit grey view of an 8-bit grey, BGR or BGRA image (a no-copy header for grey input).
cv::Mat ToGrey(const cv::Mat& image) {
    if (image.channels() == 1) return image;
    cv::Mat grey;
    cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    return grey;
}

/// Shrinks by `factor` with pixel-area averaging. The image is first cropped to a multiple of
/// the factor, so that a downsampled pixel covers exactly factor x factor input pixels and the
/// geometry matches PinholeCamera::Downsampled.
cv::Mat Shrink(const cv::Mat& grey, int factor) {
    if (factor == 1) return grey;
    const int w = grey.cols / factor, h = grey.rows / factor;
    cv::Mat small;
    cv::resize(grey(cv::Rect(0, 0, w * factor, h * factor)), small, cv::Size(w, h), 0.0, 0.0,
               cv::INTER_AREA);
    return small;
}

/// True for an image SgbmDisparity accepts: non-empty, 8 bit, 1, 3 or 4 channels.
bool IsSupportedImage(const cv::Mat& image) {
    const int cn = image.channels();
    return !image.empty() && image.depth() == CV_8U && (cn == 1 || cn == 3 || cn == 4);
}

/// `out` as an all-invalid (0) disparity image of the given size, in its own buffer.
void SetInvalid(cv::Size size, DisparityImage& out) {
    out.width = size.width;
    out.height = size.height;
    out.values.assign(static_cast<size_t>(out.width) * static_cast<size_t>(out.height), 0.f);
}

/// CV_32F disparity [px] -> DisparityImage. Pixels left of `first_valid_u` (where the search
/// range leaves the right image), non-positive ones and, when `confidence` is given, those below
/// `min_confidence` are written as 0 (invalid).
void ToDisparityImage(const cv::Mat& disp, int first_valid_u, const cv::Mat& confidence,
                      double min_confidence, DisparityImage& out) {
    SetInvalid(disp.size(), out);
    const auto min_conf = static_cast<float>(min_confidence);
    for (int v = 0; v < disp.rows; ++v) {
        const float* d = disp.ptr<float>(v);
        const float* c = confidence.empty() ? nullptr : confidence.ptr<float>(v);
        float* o = out.values.data() + static_cast<size_t>(v) * static_cast<size_t>(out.width);
        for (int u = first_valid_u; u < disp.cols; ++u) {
            if (!(d[u] > 0.f) || (c != nullptr && c[u] < min_conf)) continue;
            o[u] = d[u];
        }
    }
}

/// `image` with `columns` copies of its first column prepended (replicated border).
cv::Mat PadLeft(const cv::Mat& image, int columns) {
    if (columns == 0) return image;
    cv::Mat padded;
    cv::copyMakeBorder(image, padded, 0, 0, columns, 0, cv::BORDER_REPLICATE);
    return padded;
}

}  // namespace

std::string Validate(const StereoConfig& c) {
    if (c.matcher != "sgbm" && c.matcher != "sgm")
        return "matcher must be sgbm or sgm, not '" + c.matcher + "'";
    if (const std::string sgm = Validate(c.sgm); !sgm.empty()) return "sgm." + sgm;
    if (c.downsample_factor < 1 || c.downsample_factor > 8)
        return "downsample_factor must be in [1, 8]";
    if (c.num_disparities <= 0 || c.num_disparities % 16 != 0 ||
        c.num_disparities > kMaxNumDisparities)
        return "num_disparities must be a multiple of 16 in [16, " +
               std::to_string(kMaxNumDisparities) + "]";
    if (c.block_size < 1 || c.block_size > 31 || c.block_size % 2 == 0)
        return "block_size must be odd and in [1, 31]";
    if (c.uniqueness_ratio < 0 || c.uniqueness_ratio > 100)
        return "uniqueness_ratio must be in [0, 100]";
    if (c.speckle_window < 0 || c.speckle_window > kMaxSpeckleWindow)
        return "speckle_window must be in [0, " + std::to_string(kMaxSpeckleWindow) + "]";
    if (c.speckle_range < 0 || c.speckle_range > kMaxSpeckleRange)
        return "speckle_range must be in [0, " + std::to_string(kMaxSpeckleRange) + "]";
    if (!(std::isfinite(c.wls_lambda) && c.wls_lambda > 0.0 && c.wls_lambda <= 1e7))
        return "wls_lambda must be in (0, 1e7]";
    if (!(std::isfinite(c.wls_sigma) && c.wls_sigma > 0.0 && c.wls_sigma <= 1e3))
        return "wls_sigma must be in (0, 1000]";
    if (!(c.min_wls_confidence >= 0.0 && c.min_wls_confidence <= 255.0))
        return "min_wls_confidence must be in [0, 255]";
    if (c.matcher == "sgm" && c.sgm.block_size == 0 && c.block_size > kMaxSgmBlockSize)
        return "sgm.block_size 0 takes block_size, which must then be at most " +
               std::to_string(kMaxSgmBlockSize);
    return {};
}

std::string ValidateForImage(const StereoConfig& c, int width, int height) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    const int max_factor = std::min({8, width / kMinMatchSide, height / kMinMatchSide});
    if (max_factor < 1)
        return "downsample_factor: " + size + " images are too small to match (at least " +
               std::to_string(kMinMatchSide) + " px each way)";
    if (c.downsample_factor > max_factor)
        return "downsample_factor must be in [1, " + std::to_string(max_factor) + "] for " + size +
               " images (at least " + std::to_string(kMinMatchSide) + " px left each way)";
    const int w = width / c.downsample_factor, h = height / c.downsample_factor;
    const std::string at = " for " + size + " images (" + std::to_string(w) + "x" +
                           std::to_string(h) + " at downsample_factor " +
                           std::to_string(c.downsample_factor) + ")";
    // A search range wider than the image matches nothing; SGBM's buffers grow with it.
    const int max_disparities = std::min(kMaxNumDisparities, w / 16 * 16);
    if (c.num_disparities > max_disparities)
        return "num_disparities must be a multiple of 16 in [16, " +
               std::to_string(max_disparities) + "]" + at;
    const int max_block = std::min(31, (std::min(w, h) - 1) / 2 * 2 + 1);  // largest odd fit
    if (c.block_size > max_block)
        return "block_size must be odd and in [1, " + std::to_string(max_block) + "]" + at;
    return {};
}

/// Matchers and filter are built once and reused for every frame (their buffers too).
struct SgbmDisparity::Impl {
    StereoConfig config;
    cv::Ptr<cv::StereoSGBM> left_matcher;      ///< matcher "sgbm"
    cv::Ptr<cv::StereoMatcher> right_matcher;  ///< matcher "sgbm", only with wls_filter
    std::unique_ptr<SgmMatcher> sgm;           ///< matcher "sgm": both views
    std::unique_ptr<WlsDisparityFilter> wls;   ///< only with wls_filter
    cv::Mat left_disp, right_disp;             ///< reused CV_16S buffers
    cv::Mat disparity, confidence;             ///< reused CV_32F buffers
};

namespace {

/// OpenCV's StereoSGBM with the parameters of `config` (raw, as the WLS filter wants it, with
/// wls_filter).
cv::Ptr<cv::StereoSGBM> MakeOpenCvMatcher(const StereoConfig& config) {
    const int block = config.block_size;
    const int cn = 1;  // matching runs on grey images
    // P1, P2: SGM smoothness penalties for disparity changes of 1 and > 1 px (Hirschmuller 2007),
    // scaled with the block area as recommended by the OpenCV documentation.
    auto matcher = cv::StereoSGBM::create(
        0, config.num_disparities, block, 8 * cn * block * block, 32 * cn * block * block,
        kDisp12MaxDiff, kPreFilterCap, config.uniqueness_ratio, config.speckle_window,
        config.speckle_range,
        config.three_way ? cv::StereoSGBM::MODE_SGBM_3WAY : cv::StereoSGBM::MODE_SGBM);
    if (config.wls_filter) {
        // The WLS filter wants every raw match, its confidence does the left-right check: as in
        // OpenCV's createDisparityWLSFilter, the left matcher's own check, uniqueness test and
        // speckle filter are off (so uniqueness_ratio and speckle_* act only without WLS).
        matcher->setDisp12MaxDiff(kNoLeftRightCheck);
        matcher->setUniquenessRatio(0);
        matcher->setSpeckleWindowSize(0);
    }
    return matcher;
}

/// Without WLS, what OpenCV's SGBM does after its winner-take-all, on the "sgm" matcher's two
/// views: left pixels whose right pixel (where valid) disagrees by more than kDisp12MaxDiff are
/// invalid, then speckles are (OpenCV's filterSpeckles with SGBM's own parameters).
void CheckLeftRight(const cv::Mat& right16, const StereoConfig& config, cv::Mat& left16) {
    constexpr std::int16_t kInvalid = -16;
    const int invalid_right = -16 * config.num_disparities;
    for (int v = 0; v < left16.rows; ++v) {
        auto* l = left16.ptr<std::int16_t>(v);
        const auto* r = right16.ptr<std::int16_t>(v);
        for (int u = 0; u < left16.cols; ++u) {
            if (l[u] < 0) continue;
            const int x = u - ((l[u] + 8) >> 4);
            if (x < 0 || r[x] == invalid_right) continue;
            if (std::abs(l[u] + r[x]) > 16 * kDisp12MaxDiff) l[u] = kInvalid;
        }
    }
    if (config.speckle_window > 0)
        cv::filterSpeckles(left16, kInvalid, config.speckle_window, 16 * config.speckle_range);
}

}  // namespace

SgbmDisparity::SgbmDisparity(const StereoConfig& config) : impl_(std::make_unique<Impl>()) {
    ThrowIfInvalid("stereo", Validate(config));
    impl_->config = config;
    if (config.wls_filter)
        impl_->wls = std::make_unique<WlsDisparityFilter>(config.wls_lambda, config.wls_sigma,
                                                          config.block_size);
    if (config.matcher == "sgm") {
        const int block = config.sgm.block_size > 0 ? config.sgm.block_size : config.block_size;
        impl_->sgm = std::make_unique<SgmMatcher>(config.sgm, config.num_disparities, block,
                                                  config.wls_filter ? 0 : config.uniqueness_ratio);
        return;
    }
    impl_->left_matcher = MakeOpenCvMatcher(config);
    if (config.wls_filter)
        impl_->right_matcher = cv::ximgproc::createRightMatcher(impl_->left_matcher);
}

SgbmDisparity::~SgbmDisparity() = default;

DisparityImage SgbmDisparity::Compute(const cv::Mat& left, const cv::Mat& right) {
    DisparityImage out;
    ComputeInto(left, right, out);
    return out;
}

void SgbmDisparity::ComputeInto(const cv::Mat& left, const cv::Mat& right, DisparityImage& out) {
    // Contract: both images 8-bit grey/BGR/BGRA of the same size. Violations are programmer
    // errors: they assert in debug builds and give an empty DisparityImage in release builds.
    const bool ok = IsSupportedImage(left) && IsSupportedImage(right) &&
                    left.size() == right.size() && left.type() == right.type();
    assert(ok && "SgbmDisparity::Compute: left/right must be 8-bit images of the same size");
    if (!ok) {
        out = {};
        return;
    }
    Impl& m = *impl_;
    const int factor = m.config.downsample_factor;
    const cv::Size small_size(left.cols / factor, left.rows / factor);
    // Columns u < num_disparities have no complete search range in the right image. An image no
    // wider than that (or with no rows) has no valid pixel at all, and OpenCV 4.6 SGBM/WLS abort
    // on it: an expected result, not an error.
    const int pad = m.config.pad_left_border ? m.config.num_disparities : 0;
    const int first_valid_u = m.config.num_disparities;
    if (small_size.width + pad <= first_valid_u || small_size.height == 0)
        return SetInvalid(small_size, out);
    const cv::Mat left_small = PadLeft(Shrink(ToGrey(left), factor), pad);
    const cv::Mat right_small = PadLeft(Shrink(ToGrey(right), factor), pad);
    const cv::Rect image(pad, 0, small_size.width, small_size.height);
    if (m.sgm) {
        m.sgm->Compute(left_small, right_small, &m.left_disp, &m.right_disp);
        if (!m.config.wls_filter) CheckLeftRight(m.right_disp, m.config, m.left_disp);
    } else {
        m.left_matcher->compute(left_small, right_small, m.left_disp);
    }
    if (!m.config.wls_filter) {
        m.left_disp.convertTo(m.disparity, CV_32F, kDispScale);
        return ToDisparityImage(m.disparity(image), first_valid_u - pad, cv::Mat(), 0.0, out);
    }
    // WLS (Min 2014) guided by the left image, with left-right confidence from the right matcher.
    if (!m.sgm) m.right_matcher->compute(right_small, left_small, m.right_disp);
    m.wls->Filter(m.left_disp, m.right_disp, left_small, first_valid_u, &m.disparity,
                  &m.confidence);
    const cv::Mat confidence =
        m.config.min_wls_confidence > 0.0 ? m.confidence(image) : cv::Mat();
    ToDisparityImage(m.disparity(image), first_valid_u - pad, confidence,
                     m.config.min_wls_confidence, out);
}

PinholeCamera SgbmDisparity::CameraAt(const PinholeCamera& camera) const {
    return camera.Downsampled(impl_->config.downsample_factor);
}

namespace {

/// Depth [m] of one pixel of a CV_32F (metres) or CV_16U (millimetres) image.
float DepthAt(const cv::Mat& depth, int u, int v) {
    if (depth.depth() == CV_16U) return 1e-3f * static_cast<float>(depth.at<std::uint16_t>(v, u));
    return depth.at<float>(v, u);
}

}  // namespace

DisparityImage DisparityFromDepth(const cv::Mat& depth, const PinholeCamera& camera) {
    // Contract: single-channel CV_32F/CV_16U depth of the camera's size, baseline_m > 0 (for a
    // depth camera any positive virtual baseline works, DisparityToCloud divides it out again).
    const bool ok = !depth.empty() && depth.channels() == 1 &&
                    (depth.depth() == CV_32F || depth.depth() == CV_16U) &&
                    depth.cols == camera.width && depth.rows == camera.height &&
                    camera.baseline_m > 0.0 && camera.fx > 0.0;
    assert(ok && "DisparityFromDepth: CV_32F/CV_16U depth of the camera size, baseline_m > 0");
    if (!ok) return {};
    DisparityImage out;
    out.width = depth.cols;
    out.height = depth.rows;
    out.values.assign(static_cast<size_t>(out.width) * static_cast<size_t>(out.height), 0.f);
    const auto fx_b = static_cast<float>(camera.fx * camera.baseline_m);
    for (int v = 0; v < depth.rows; ++v) {
        for (int u = 0; u < depth.cols; ++u) {
            const float z = DepthAt(depth, u, v);
            // 0, negative, NaN and inf depths stay 0 (invalid).
            if (z > 0.f && std::isfinite(z))
                out.values[static_cast<size_t>(v * out.width + u)] = fx_b / z;
        }
    }
    return out;
}

}  // namespace dynobs
