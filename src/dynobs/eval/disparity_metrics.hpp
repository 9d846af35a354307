#pragma once
/// Disparity quality against ground truth, as in the Middlebury and ETH3D stereo benchmarks:
/// bad-pixel rates, mean absolute error and density. Pure functions over DisparityImage.
#include <optional>

#include "dynobs/core/stereo.hpp"

namespace dynobs {

/// Ground-truth pixels count when finite and > 0; estimated pixels likewise (DisparityImage:
/// <= 0 is invalid). Rates and the error are over the pixels valid in both ("estimated" pixels);
/// density says how many of the ground-truth pixels those are. nullopt where nothing to divide by.
struct DisparityMetrics {
    int num_gt_valid{0};   ///< valid ground-truth pixels
    int num_estimated{0};  ///< of those, pixels with a valid estimate
    std::optional<double> bad1, bad2,
        bad3;                       ///< fraction of estimated pixels with |error| > 1/2/3 px
    std::optional<double> mae_px;   ///< mean |estimate - ground truth| [px]
    std::optional<double> density;  ///< num_estimated / num_gt_valid
};

/// Compares two disparity images of the same size (in pixels of that size); a size mismatch is
/// a programmer error (assert) and gives an all-empty result in release builds.
DisparityMetrics EvaluateDisparity(const DisparityImage& estimate, const DisparityImage& gt);

/// `disparity` of an image shrunk by `factor` (SgbmDisparity with downsample_factor = factor)
/// brought back to a width x height image: pixel (u, v) takes the value of (u / factor,
/// v / factor) times factor (nearest neighbour), and pixels beyond the shrunk image (the
/// columns and rows SgbmDisparity crops to a multiple of the factor) are invalid (0).
DisparityImage UpsampleDisparity(const DisparityImage& disparity, int factor, int width,
                                 int height);

}  // namespace dynobs
