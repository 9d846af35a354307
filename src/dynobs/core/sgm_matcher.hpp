#pragma once
/// Semi-global matching (Hirschmuller 2008, "Stereo Processing by Semiglobal Matching and Mutual
/// Information") giving the disparities of both views from one aggregated cost volume: the left
/// view's minimum of S(u, v, d) over d, the right view's along the diagonal S(u + d, v, d)
/// (paper Section 4.4). Written for the stereo module, whose WLS filter needs both views.
#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace dynobs {

/// The matcher's own parameters; the search range, the block and the uniqueness margin are the
/// stereo module's (StereoConfig).
struct SgmConfig {
    /// Matching cost: "census" (5x5 census transform, Hamming distance) or "bt" (Birchfield-Tomasi
    /// on the Sobel-prefiltered image plus a quarter of it on the intensity, as OpenCV's SGBM).
    std::string cost{"census"};
    /// Aggregation paths: 5 (left, right, up, up-left, up-right: one pass down the image, as
    /// OpenCV's 3-way mode), 4 (left, right, up, down) or 8 (all eight directions).
    int paths{5};
    /// Window the pixel costs are summed over before aggregation, odd; 0 = stereo.block_size [px].
    int block_size{3};
    /// Penalty of a 1 px disparity step per window pixel; 0 = the cost's default (bt 8, census 2).
    int p1{0};
    /// Penalty of a larger step per window pixel; 0 = the cost's default (bt 32, census 16).
    int p2{0};

    /// P1 and P2 of the aggregation for a window of `block` x `block` pixels.
    int P1(int block) const { return (p1 > 0 ? p1 : (cost == "bt" ? 8 : 2)) * block * block; }
    int P2(int block) const { return (p2 > 0 ? p2 : (cost == "bt" ? 32 : 16)) * block * block; }
};

/// Largest summing window Validate accepts: its cost sum must fit 16 bits [px].
inline constexpr int kMaxSgmBlockSize = 11;

/// Empty string if valid, else a message naming the bad field (sgm.cost, sgm.paths, ...).
std::string Validate(const SgmConfig& config);

/// The cost and aggregation kernels, bit-identical: OpenCV's universal intrinsics at the widest
/// ISA built and on this CPU (AVX2 or the baseline), at the baseline ISA, or plain C++.
enum class SgmKernel { kSimd, kBaselineSimd, kScalar };

/// Keeps its buffers across frames. Not thread-safe; one Compute runs on up to two threads
/// (two bands of rows, cv::parallel_for_).
class SgmMatcher {
public:
    /// num_disparities: search range [px], % 16 == 0; block_size: the summing window (odd);
    /// uniqueness_ratio: margin by which the best cost must beat every other but its
    /// neighbours' (0 = off) [%]. The config must be valid.
    SgmMatcher(const SgmConfig& config, int num_disparities, int block_size, int uniqueness_ratio,
               SgmKernel kernel = SgmKernel::kSimd);
    ~SgmMatcher();

    /// left, right: CV_8UC1 rectified images of one size. Writes CV_16S disparities in 1/16 px
    /// with the conventions of OpenCV's StereoSGBM (`left16`, range [0, D), -16 where invalid and
    /// in the columns u < D) and of its ximgproc::createRightMatcher (`right16`, range (-D, 0],
    /// -16 D where invalid, at u = 0 and where u + D - 1 leaves the image), D = num_disparities.
    void Compute(const cv::Mat& left, const cv::Mat& right, cv::Mat* left16, cv::Mat* right16);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs
