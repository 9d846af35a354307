#include "dynobs/core/wls_filter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace dynobs {
namespace {

// OpenCV's DisparityWLSFilter constants for SGBM (createDisparityWLSFilter): they define the
// filter, so they are not configuration.
/// Left-right check: |d_left + d_right| below 1.5 px (24 in 1/16 px) is consistent.
constexpr int kLeftRightThreshold16 = 24;
/// Confidence falls by this per (1/16 px)^2 of local disparity variance (a std of 2 px gives 0).
constexpr float kDiscontinuityRollOff = 0.001f;
/// Fast global smoother: iterations, and the factor on lambda after each (Min et al. 2014).
constexpr int kIterations = 3;
constexpr float kLambdaAttenuation = 0.25f;
/// A smoothed confidence below this is no support at all: the disparity there is invalid.
constexpr float kMinSmoothedConfidence = 1e-6f;
/// The output is rounded to SGBM's 1/16 px, as OpenCV's filter rounds it. Unrounded float output
/// was measured on the scenario suite: MOTA 79.6 % with the detector (79.3 % rounded), 42.0 %
/// without (43.9 %), static precision 97.6 % (97.8 %); rounded, the suite's results are exactly
/// those of OpenCV's filter.
constexpr float kSubpixelSteps = 16.f;
/// Columns swept together in a vertical pass (a multiple of the SIMD width): 240 rows of 4 images
/// of a strip take 240 KB, so the backward sweep reads from cache what the forward one wrote.
constexpr int kColumnStrip = 64;
/// Rows swept together in a horizontal pass: independent recurrences, so they fill SIMD lanes.
constexpr int kLanes = 8;

/// Writes to `weight` max(1 - roll_off * variance, 0) of the disparity in a (2 radius + 1)^2
/// window around each pixel of `disp16`, the window mirrored at the image's own edges
/// (reflect-101). `mean` and `mean_sq` are scratch; all three are reused buffers.
void DiscontinuityWeight(const cv::Mat& disp16, int radius, cv::Mat& weight, cv::Mat& mean,
                         cv::Mat& mean_sq) {
    disp16.convertTo(weight, CV_32F);  // a copy: its borders are its own, not the parent's
    const cv::Size window(2 * radius + 1, 2 * radius + 1);
    cv::boxFilter(weight, mean, CV_32F, window);
    cv::sqrBoxFilter(weight, mean_sq, CV_32F, window);
    for (int v = 0; v < weight.rows; ++v) {
        const float* m = mean.ptr<float>(v);
        const float* m2 = mean_sq.ptr<float>(v);
        float* out = weight.ptr<float>(v);
        for (int u = 0; u < weight.cols; ++u)
            out[u] = std::max(1.f - kDiscontinuityRollOff * (m2[u] - m[u] * m[u]), 0.f);
    }
}

/// Solves (1 + s_{j-1} + s_j) u_j - s_{j-1} u_{j-1} - s_j u_{j+1} = f_j (s_{-1} = s_{n-1} = 0)
/// for up to kLanes rows at once, for two right-hand sides x and y that share the matrix.
/// Thomas algorithm; every pivot is >= 1, so no pivoting is needed. Data are interleaved: element
/// j of lane k at [j * kLanes + k]. `e` receives the elimination factors.
void SolveRowsInterleaved(int n, const float* s, float* e, float* x, float* y) {
    for (int k = 0; k < kLanes; ++k) {
        const float inv = 1.f / (1.f + s[k]);
        e[k] = s[k] * inv;
        x[k] *= inv;
        y[k] *= inv;
    }
    for (int j = 1; j < n; ++j) {
        const float* sp = s + (j - 1) * kLanes;
        const float* sc = s + j * kLanes;
        const float* ep = e + (j - 1) * kLanes;
        float* ec = e + j * kLanes;
        const float* xp = x + (j - 1) * kLanes;
        const float* yp = y + (j - 1) * kLanes;
        float* xc = x + j * kLanes;
        float* yc = y + j * kLanes;
        for (int k = 0; k < kLanes; ++k) {
            const float inv = 1.f / (1.f + sp[k] + sc[k] - sp[k] * ep[k]);
            ec[k] = sc[k] * inv;
            xc[k] = (xc[k] + sp[k] * xp[k]) * inv;
            yc[k] = (yc[k] + sp[k] * yp[k]) * inv;
        }
    }
    for (int j = n - 2; j >= 0; --j) {
        const float* ec = e + j * kLanes;
        const float* xn = x + (j + 1) * kLanes;
        const float* yn = y + (j + 1) * kLanes;
        float* xc = x + j * kLanes;
        float* yc = y + j * kLanes;
        for (int k = 0; k < kLanes; ++k) {
            xc[k] += ec[k] * xn[k];
            yc[k] += ec[k] * yn[k];
        }
    }
}

/// One horizontal pass of the smoother over x and y, with coupling lambda * weights(v, u)
/// between pixels u and u + 1 of row v. `scratch` is a reused buffer.
void SmoothRows(const cv::Mat& weights, float lambda, std::vector<float>& scratch, cv::Mat& x,
                cv::Mat& y) {
    const int n = weights.cols;
    scratch.resize(static_cast<size_t>(4 * n * kLanes));
    float* s = scratch.data();
    float* e = s + n * kLanes;
    float* xs = e + n * kLanes;
    float* ys = xs + n * kLanes;
    for (int v0 = 0; v0 < weights.rows; v0 += kLanes) {
        const int lanes = std::min(kLanes, weights.rows - v0);
        for (int k = 0; k < kLanes; ++k) {
            // Missing rows of the last block are zero systems (identity), never written back.
            const bool real = k < lanes;
            const float* w = real ? weights.ptr<float>(v0 + k) : nullptr;
            const float* xr = real ? x.ptr<float>(v0 + k) : nullptr;
            const float* yr = real ? y.ptr<float>(v0 + k) : nullptr;
            for (int j = 0; j < n; ++j) {
                s[j * kLanes + k] = real ? lambda * w[j] : 0.f;
                xs[j * kLanes + k] = real ? xr[j] : 0.f;
                ys[j * kLanes + k] = real ? yr[j] : 0.f;
            }
        }
        SolveRowsInterleaved(n, s, e, xs, ys);
        for (int k = 0; k < lanes; ++k) {
            float* xr = x.ptr<float>(v0 + k);
            float* yr = y.ptr<float>(v0 + k);
            for (int j = 0; j < n; ++j) {
                xr[j] = xs[j * kLanes + k];
                yr[j] = ys[j * kLanes + k];
            }
        }
    }
}

/// One vertical pass over columns [cols.start, cols.end): the same system along each column,
/// swept row by row so that the columns are the SIMD lanes. `e` is scratch of the image size.
void SmoothColumns(const cv::Mat& weights, float lambda, cv::Range cols, cv::Mat& e, cv::Mat& x,
                   cv::Mat& y) {
    const int h = weights.rows;
    for (int v = 0; v < h; ++v) {
        const float* __restrict wc = weights.ptr<float>(v);
        float* __restrict ec = e.ptr<float>(v);
        float* __restrict xc = x.ptr<float>(v);
        float* __restrict yc = y.ptr<float>(v);
        if (v == 0) {
            for (int u = cols.start; u < cols.end; ++u) {
                const float sc = lambda * wc[u];
                const float inv = 1.f / (1.f + sc);
                ec[u] = sc * inv;
                xc[u] *= inv;
                yc[u] *= inv;
            }
            continue;
        }
        const float* __restrict wp = weights.ptr<float>(v - 1);
        const float* __restrict ep = e.ptr<float>(v - 1);
        const float* __restrict xp = x.ptr<float>(v - 1);
        const float* __restrict yp = y.ptr<float>(v - 1);
        for (int u = cols.start; u < cols.end; ++u) {
            const float sp = lambda * wp[u];
            const float sc = lambda * wc[u];
            const float inv = 1.f / (1.f + sp + sc - sp * ep[u]);
            ec[u] = sc * inv;
            xc[u] = (xc[u] + sp * xp[u]) * inv;
            yc[u] = (yc[u] + sp * yp[u]) * inv;
        }
    }
    for (int v = h - 2; v >= 0; --v) {
        const float* __restrict ec = e.ptr<float>(v);
        const float* __restrict xn = x.ptr<float>(v + 1);
        const float* __restrict yn = y.ptr<float>(v + 1);
        float* __restrict xc = x.ptr<float>(v);
        float* __restrict yc = y.ptr<float>(v);
        for (int u = cols.start; u < cols.end; ++u) {
            xc[u] += ec[u] * xn[u];
            yc[u] += ec[u] * yn[u];
        }
    }
}

}  // namespace

WlsDisparityFilter::WlsDisparityFilter(double lambda, double sigma_color, int block_size)
    : lambda_(static_cast<float>(lambda)),
      discontinuity_radius_(static_cast<int>(std::ceil(0.5 * block_size))) {
    assert(lambda > 0.0 && sigma_color > 0.0 && block_size >= 1);
    for (int d = 0; d < 256; ++d)
        weight_of_difference_[d] = static_cast<float>(std::exp(-d / sigma_color));
}

void WlsDisparityFilter::ComputeConfidence(const cv::Mat& left16, const cv::Mat& right16,
                                           int first_valid_u) {
    const int n = left16.cols - first_valid_u;
    // The right view's valid columns are [0, n): its search range leaves the left image there.
    DiscontinuityWeight(left16(cv::Rect(first_valid_u, 0, n, left16.rows)),
                        discontinuity_radius_, left_weight_, mean_, mean_sq_);
    DiscontinuityWeight(right16(cv::Rect(0, 0, n, right16.rows)), discontinuity_radius_,
                        right_weight_, mean_, mean_sq_);
    confidence_.create(left16.rows, n, CV_32F);
    for (int v = 0; v < left16.rows; ++v) {
        const auto* dl = left16.ptr<std::int16_t>(v) + first_valid_u;
        const auto* dr = right16.ptr<std::int16_t>(v);
        const float* wl = left_weight_.ptr<float>(v);
        const float* wr = right_weight_.ptr<float>(v);
        float* c = confidence_.ptr<float>(v);
        for (int j = 0; j < n; ++j) {
            // The right pixel this disparity points at, in right-view valid columns.
            const int r = j + first_valid_u - (dl[j] >> 4);
            if (r < 0 || r >= n) {
                c[j] = wl[j];  // no right pixel to check against: the left weight alone
            } else {
                c[j] = std::abs(dl[j] + dr[r]) < kLeftRightThreshold16 ? std::min(wl[j], wr[r])
                                                                       : 0.f;
            }
        }
    }
}

void WlsDisparityFilter::Filter(const cv::Mat& left16, const cv::Mat& right16,
                                const cv::Mat& guide, int first_valid_u, cv::Mat* disparity,
                                cv::Mat* confidence) {
    assert(left16.type() == CV_16SC1 && right16.type() == CV_16SC1 && guide.type() == CV_8UC1);
    assert(left16.size() == right16.size() && left16.size() == guide.size());
    assert(first_valid_u >= 0 && first_valid_u < left16.cols);
    const int h = left16.rows, n = left16.cols - first_valid_u;
    ComputeConfidence(left16, right16, first_valid_u);

    // Smoothing weights of the guide's valid columns to the right and lower neighbour (0 at the
    // last column / row: no neighbour there).
    const cv::Mat g = guide(cv::Rect(first_valid_u, 0, n, h));
    horizontal_.create(h, n, CV_32F);
    vertical_.create(h, n, CV_32F);
    for (int v = 0; v < h; ++v) {
        const std::uint8_t* gc = g.ptr<std::uint8_t>(v);
        const std::uint8_t* gn = g.ptr<std::uint8_t>(std::min(v + 1, h - 1));
        float* wh = horizontal_.ptr<float>(v);
        float* wv = vertical_.ptr<float>(v);
        for (int u = 0; u < n; ++u) {
            wh[u] = u + 1 < n ? weight_of_difference_[std::abs(gc[u] - gc[u + 1])] : 0.f;
            wv[u] = v + 1 < h ? weight_of_difference_[std::abs(gc[u] - gn[u])] : 0.f;
        }
    }
    weighted_.create(h, n, CV_32F);
    for (int v = 0; v < h; ++v) {
        const auto* d = left16.ptr<std::int16_t>(v) + first_valid_u;
        const float* c = confidence_.ptr<float>(v);
        float* out = weighted_.ptr<float>(v);
        for (int u = 0; u < n; ++u) out[u] = c[u] * (static_cast<float>(d[u]) * (1.f / 16.f));
    }
    confidence_.copyTo(weight_sum_);
    elimination_.create(h, n, CV_32F);

    // Fast global smoother: alternating 1-D solves along rows and columns, lambda shrinking.
    // On one thread: split over two (cv::parallel_for_) it was slower on the 2-core machine,
    // whose other core runs the rest of the pipeline meanwhile.
    float lambda = lambda_;
    for (int it = 0; it < kIterations; ++it, lambda *= kLambdaAttenuation) {
        SmoothRows(horizontal_, lambda, row_scratch_, weighted_, weight_sum_);
        // Strips of columns narrow enough that a strip's sweep back finds its data in cache.
        for (int u0 = 0; u0 < n; u0 += kColumnStrip)
            SmoothColumns(vertical_, lambda, cv::Range(u0, std::min(n, u0 + kColumnStrip)),
                          elimination_, weighted_, weight_sum_);
    }

    disparity->create(h, left16.cols, CV_32F);
    confidence->create(h, left16.cols, CV_32F);
    disparity->setTo(0.f);
    confidence->setTo(0.f);
    for (int v = 0; v < h; ++v) {
        const float* x = weighted_.ptr<float>(v);
        const float* s = weight_sum_.ptr<float>(v);
        const float* c = confidence_.ptr<float>(v);
        float* d = disparity->ptr<float>(v) + first_valid_u;
        float* cout = confidence->ptr<float>(v) + first_valid_u;
        for (int u = 0; u < n; ++u) {
            d[u] = s[u] > kMinSmoothedConfidence
                       ? std::nearbyint(kSubpixelSteps * x[u] / s[u]) / kSubpixelSteps
                       : 0.f;
            cout[u] = 255.f * c[u];
        }
    }
}

}  // namespace dynobs
