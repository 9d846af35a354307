#pragma once
/// Disparity from a rectified stereo pair (paper Section III-A). The only core module that sees
/// cv::Mat; its output is our own DisparityImage.
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dynobs/core/sgm_matcher.hpp"
#include "dynobs/core/types.hpp"

namespace dynobs {

/// Disparity of the left image in pixels of the image it was computed on; <= 0 is invalid.
struct DisparityImage {
    int width{0}, height{0};
    std::vector<float> values;  ///< row-major, width * height
    float at(int u, int v) const { return values[static_cast<size_t>(v * width + u)]; }
};

/// Semi-global block matching (Hirschmuller 2007) + weighted-least-squares filter (Min 2014).
struct StereoConfig {
    int downsample_factor{2};   ///< images are shrunk by this factor before matching (paper: 2)
    int num_disparities{64};    ///< disparity search range at the downsampled size [px], % 16 == 0
    int block_size{5};          ///< SGBM block size [px], odd
    /// SGBM uniqueness margin, only with `wls_filter: false`: the WLS filter takes every raw
    /// match and does its own left-right check (as OpenCV's createDisparityWLSFilter sets the
    /// matcher) [%].
    int uniqueness_ratio{10};
    int speckle_window{100};  ///< SGBM speckle window, only with `wls_filter: false`; 0 = off [px]
    int speckle_range{2};     ///< SGBM speckle disparity range, only with `wls_filter: false` [px]
    bool three_way{true};       ///< cv::StereoSGBM::MODE_SGBM_3WAY (about 2x faster on two threads)
    bool wls_filter{true};      ///< apply the WLS filter, wls_filter.hpp (needs the right matcher too)
    double wls_lambda{8000.0};  ///< WLS smoothness weight
    double wls_sigma{1.5};      ///< WLS colour sensitivity
    /// Pixels whose WLS confidence (0..255, low at depth edges and in occlusions) is below
    /// this are invalidated: the WLS fill-in there smears foreground into background, making
    /// flying points that join people to walls (0 keeps all) [0..255].
    double min_wls_confidence{200.0};
    /// Pad both images on the left by num_disparities columns before matching, so that the left
    /// band u < num_disparities (17 % of a 376 px image) gets disparities too; without it an
    /// object entering from the left loses its leading edge and its centroid lags.
    bool pad_left_border{true};
    /// The matcher of both views: "sgbm" (OpenCV's StereoSGBM, and its createRightMatcher for the
    /// WLS filter's right view) or "sgm" (sgm_matcher.hpp: both views from one aggregation).
    std::string matcher{"sgbm"};
    SgmConfig sgm;  ///< the "sgm" matcher's own parameters
};

/// Largest num_disparities Validate accepts [px]: wider than any image side we match.
inline constexpr int kMaxNumDisparities = 1024;

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const StereoConfig& config);

/// For a valid config: empty if it can match images of width x height [px], else a message
/// naming the field (downsample_factor, num_disparities, block_size) and the range accepted for
/// that size. Checked where the image size is first known, before SGBM allocates for it.
std::string ValidateForImage(const StereoConfig& config, int width, int height);

/// Anything that turns a rectified pair into a disparity image: block matching, a learned network,
/// or a depth camera converted to disparity. `camera` is the full-resolution left camera.
class DisparitySource {
public:
    virtual ~DisparitySource() = default;
    /// Disparity at the source's own resolution (see CameraAt()).
    virtual DisparityImage Compute(const cv::Mat& left, const cv::Mat& right) = 0;
    /// The same into `out`, which the caller hands back every frame, so that a source can
    /// reuse its buffer instead of faulting in a fresh one; by default Compute's result.
    virtual void ComputeInto(const cv::Mat& left, const cv::Mat& right, DisparityImage& out) {
        out = Compute(left, right);
    }
    /// The camera matching the disparity resolution, for a full-resolution `camera`.
    virtual PinholeCamera CameraAt(const PinholeCamera& camera) const = 0;
};

/// SGBM (OpenCV's or sgm_matcher.hpp's, StereoConfig::matcher) + WLS on grey images downsampled
/// by StereoConfig::downsample_factor.
class SgbmDisparity final : public DisparitySource {
public:
    explicit SgbmDisparity(const StereoConfig& config);
    ~SgbmDisparity() override;
    DisparityImage Compute(const cv::Mat& left, const cv::Mat& right) override;
    void ComputeInto(const cv::Mat& left, const cv::Mat& right, DisparityImage& out) override;
    PinholeCamera CameraAt(const PinholeCamera& camera) const override;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Converts a metric depth image (CV_32F metres or CV_16U millimetres, 0 = invalid) of the
/// left camera to disparity d = fx * baseline / z, so a depth camera plugs into the pipeline.
DisparityImage DisparityFromDepth(const cv::Mat& depth, const PinholeCamera& camera);

}  // namespace dynobs
