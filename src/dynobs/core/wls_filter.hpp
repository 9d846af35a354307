#pragma once
/// The weighted-least-squares disparity filter of the stereo module (paper Section III-A):
/// a left-right-consistency confidence, then the fast global smoother of Min et al. 2014 applied
/// to confidence * disparity and to the confidence, whose ratio is the filtered disparity. This is
/// the definition of OpenCV's ximgproc::DisparityWLSFilter for SGBM (its constants below), written
/// for speed: the smoothing weights come from a 256-entry table built once, both images share one
/// elimination per pass. It gives OpenCV's output (rounded to 1/16 px) about 4x faster.
#include <vector>

#include <opencv2/core.hpp>

namespace dynobs {

class WlsDisparityFilter {
public:
    /// lambda: smoothness weight; sigma_color: grey-level sensitivity of the weights
    /// exp(-|I_p - I_q| / sigma_color); block_size: the matcher's block, which sets the radius of
    /// the depth-discontinuity window (ceil(block_size / 2)).
    WlsDisparityFilter(double lambda, double sigma_color, int block_size);

    /// left16, right16: CV_16S disparities (1/16 px) of the left and right views from matchers
    /// with disparity range [0, first_valid_u) and [-(first_valid_u - 1), 1); guide: the CV_8UC1
    /// left image they were computed from, all of one size. Writes `disparity` (CV_32F [px] in
    /// steps of 1/16 px, 0 = invalid) and `confidence` (CV_32F, 0..255), both of that size; columns left of
    /// first_valid_u have no full search range and are 0 in both. The outputs are reused buffers.
    void Filter(const cv::Mat& left16, const cv::Mat& right16, const cv::Mat& guide,
                int first_valid_u, cv::Mat* disparity, cv::Mat* confidence);

private:
    /// Confidence in [0, 1] over the valid columns: depth-discontinuity weight of both views,
    /// 0 where the left-right check fails.
    void ComputeConfidence(const cv::Mat& left16, const cv::Mat& right16, int first_valid_u);

    float lambda_;
    int discontinuity_radius_;
    float weight_of_difference_[256];  ///< exp(-|dI| / sigma_color)
    // Reused CV_32F buffers over the valid columns (allocating them per frame costs page faults).
    cv::Mat left_weight_, right_weight_, mean_, mean_sq_;  ///< discontinuity weights, scratch
    cv::Mat confidence_;               ///< in [0, 1]
    cv::Mat weighted_, weight_sum_;    ///< confidence * disparity, confidence (smoothed)
    cv::Mat horizontal_, vertical_;    ///< smoothing weights to the right / lower neighbour
    cv::Mat elimination_;              ///< scratch of the vertical sweeps
    std::vector<float> row_scratch_;   ///< interleaved rows of the horizontal sweeps
};

}  // namespace dynobs
