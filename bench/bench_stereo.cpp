/// The stages of point-cloud generation on the demo frame (see bench_fixture.hpp), as
/// SgbmDisparity::Compute runs them with the pipeline's defaults: each matcher alone, both views
/// of OpenCV's SGBM side by side with both views of sgm_matcher.hpp (stereo.matcher sgm, each
/// cost), and the WLS filter (wls_filter.hpp) side by side with OpenCV's
/// ximgproc::DisparityWLSFilter, whose definition it follows, on the same matcher outputs.
#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/disparity_filter.hpp>

#include "bench_fixture.hpp"
#include "dynobs/core/sgm_matcher.hpp"
#include "dynobs/core/wls_filter.hpp"

namespace dynobs::bench {
namespace {

/// The matcher inputs and outputs of the demo frame: half size, padded on the left.
struct StereoStages {
    StereoConfig config = PipelineConfig{}.stereo;
    cv::Mat left, right;      ///< grey, 376x240 + num_disparities columns of padding
    cv::Ptr<cv::StereoSGBM> left_matcher;
    cv::Ptr<cv::StereoMatcher> right_matcher;
    cv::Mat left16, right16;  ///< their disparities (1/16 px)
};

const StereoStages& Stages() {
    static const StereoStages stages = [] {
        StereoStages s;
        const ModuleInputs& in = DemoInputs();
        const int f = s.config.downsample_factor, pad = s.config.num_disparities;
        cv::resize(in.left, s.left, in.left.size() / f, 0, 0, cv::INTER_AREA);
        cv::resize(in.right, s.right, in.right.size() / f, 0, 0, cv::INTER_AREA);
        cv::copyMakeBorder(s.left, s.left, 0, 0, pad, 0, cv::BORDER_REPLICATE);
        cv::copyMakeBorder(s.right, s.right, 0, 0, pad, 0, cv::BORDER_REPLICATE);
        const int b = s.config.block_size;
        // The raw mode SgbmDisparity uses with WLS: no check, uniqueness or speckle filter.
        s.left_matcher = cv::StereoSGBM::create(0, s.config.num_disparities, b, 8 * b * b,
                                                32 * b * b, 1000000, 63, 0, 0, 0,
                                                cv::StereoSGBM::MODE_SGBM_3WAY);
        s.right_matcher = cv::ximgproc::createRightMatcher(s.left_matcher);
        s.left_matcher->compute(s.left, s.right, s.left16);
        s.right_matcher->compute(s.right, s.left, s.right16);
        return s;
    }();
    return stages;
}

void BM_SgbmLeftMatcher(benchmark::State& state) {
    const StereoStages& s = Stages();
    cv::Mat out;
    for (auto _ : state) s.left_matcher->compute(s.left, s.right, out);
}

void BM_SgbmRightMatcher(benchmark::State& state) {
    const StereoStages& s = Stages();
    cv::Mat out;
    for (auto _ : state) s.right_matcher->compute(s.right, s.left, out);
}

/// What the WLS filter needs from OpenCV: the left and the right matcher, one after the other.
void BM_SgbmBothViews(benchmark::State& state) {
    const StereoStages& s = Stages();
    cv::Mat left16, right16;
    for (auto _ : state) {
        s.left_matcher->compute(s.left, s.right, left16);
        s.right_matcher->compute(s.right, s.left, right16);
    }
}

/// Both views from one aggregation (sgm_matcher.hpp), the "sgm" matcher as the pipeline builds
/// it (WLS on: no uniqueness test); arg 0: cost (0 census, 1 bt), arg 1: the kernel (0 the
/// widest vectors on this CPU, 1 the baseline ISA's, 2 scalar).
void BM_SgmBothViews(benchmark::State& state) {
    const StereoStages& s = Stages();
    SgmConfig config = s.config.sgm;
    config.cost = state.range(0) == 0 ? "census" : "bt";
    const int block = config.block_size > 0 ? config.block_size : s.config.block_size;
    const SgmKernel kernels[] = {SgmKernel::kSimd, SgmKernel::kBaselineSimd, SgmKernel::kScalar};
    const char* names[] = {" simd", " baseline simd", " scalar"};
    SgmMatcher matcher(config, s.config.num_disparities, block, 0, kernels[state.range(1)]);
    cv::Mat left16, right16;
    for (auto _ : state) matcher.Compute(s.left, s.right, &left16, &right16);
    state.SetLabel(config.cost + names[state.range(1)]);
}

/// dynobs's filter: confidence, smoothing weights and the fast global smoother.
void BM_WlsFilter(benchmark::State& state) {
    const StereoStages& s = Stages();
    WlsDisparityFilter wls(s.config.wls_lambda, s.config.wls_sigma, s.config.block_size);
    cv::Mat disparity, confidence;
    for (auto _ : state)
        wls.Filter(s.left16, s.right16, s.left, s.config.num_disparities, &disparity, &confidence);
}

/// OpenCV 4.6's DisparityWLSFilter on the same input (what SgbmDisparity used before).
void BM_WlsFilterOpenCv(benchmark::State& state) {
    const StereoStages& s = Stages();
    auto wls = cv::ximgproc::createDisparityWLSFilter(s.left_matcher);
    wls->setLambda(s.config.wls_lambda);
    wls->setSigmaColor(s.config.wls_sigma);
    cv::Mat filtered;
    for (auto _ : state) wls->filter(s.left16, s.left, filtered, s.right16);
}

}  // namespace

DYNOBS_BENCH(BM_SgbmLeftMatcher);
DYNOBS_BENCH(BM_SgbmRightMatcher);
// CPU time of the process (both threads), beside the real time: what the 2-core robot pays.
DYNOBS_BENCH(BM_SgbmBothViews)->MeasureProcessCPUTime();
DYNOBS_BENCH(BM_SgmBothViews)
    ->MeasureProcessCPUTime()
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 2});
DYNOBS_BENCH(BM_WlsFilter);
DYNOBS_BENCH(BM_WlsFilterOpenCv);

}  // namespace dynobs::bench
