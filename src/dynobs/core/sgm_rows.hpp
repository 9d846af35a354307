#pragma once
/// The per-image and per-row steps of sgm_matcher.cpp around its kernels (sgm_kernels.hpp):
/// the costs' inputs and the disparities of both views from a row of S.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "dynobs/core/sgm_kernels.hpp"

namespace dynobs::sgm {

/// The three census byte planes of `image` (CV_8UC1 each, see Kernels::census), borders
/// replicated.
void CensusPlanes(const cv::Mat& image, const Kernels& k, cv::Mat* planes);

/// Birchfield-Tomasi's channel 0: the horizontal Sobel derivative clipped to +-63 and offset by
/// 63 (0..126), the prefilter of OpenCV's SGBM at the cap stereo.cpp gives it.
void Prefilter(const cv::Mat& image, cv::Mat* out);

/// value, low and high (the interval to the half-way points of the neighbours, Birchfield and
/// Tomasi 1998) of one row of `w` samples; `reversed` stores entry W - 1 - x, `nd` more entries
/// repeating pixel 0 (CostRow).
void FillInterval(const std::uint8_t* src, int w, int nd, bool reversed, std::uint8_t* value,
                  std::uint8_t* low, std::uint8_t* high);

/// Reused buffers of RowDisparities: `transposed` [nd * stride] with kMaxCost beyond column W,
/// `winners` 4 x [W] (Winners).
struct WtaBuffers {
    std::vector<std::int16_t> transposed, winners;
};

/// Winner-take-all with a parabola's subpixel vertex and the uniqueness test (0 = off) [%] for
/// both views from a row of S [W * D]: the left view at S(u, d), the right at S(x + d, d), in
/// the conventions of SgmMatcher::Compute.
void RowDisparities(const Kernels& k, const std::int16_t* sum, int w, int nd, int stride,
                    int uniqueness, WtaBuffers& buffers, std::int16_t* left, std::int16_t* right);

}  // namespace dynobs::sgm
