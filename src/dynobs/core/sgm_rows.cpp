#include "dynobs/core/sgm_rows.hpp"

#include <algorithm>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

namespace dynobs::sgm {
namespace {

/// Truncation of the Sobel prefilter of the Birchfield-Tomasi cost, as in stereo.cpp.
constexpr int kPreFilterCap = 63;

std::uint8_t Half(int a, int b) { return static_cast<std::uint8_t>((a + b) >> 1); }

/// True where a cost beyond the neighbours of d is within `uniqueness` % of the best.
bool Ambiguous(const std::int16_t* t, int stride, int nd, int u, int skew, int d, int uniqueness) {
    const int best = t[d * stride + u + skew * d];
    for (int k = 0; k < nd; ++k)
        if (std::abs(k - d) > 1 && t[k * stride + u + skew * k] * (100 - uniqueness) < best * 100)
            return true;
    return false;
}

/// 16 d plus the parabola's vertex through the costs at d - 1, d, d + 1 [1/16 px].
int Subpixel(int d, int nd, int before, int best, int after) {
    if (d == 0 || d == nd - 1) return 16 * d;
    const int den = before + after - 2 * best;
    if (den <= 0) return 16 * d;
    // 16 (a - c) / (2 den), rounded half away from zero; in float: an integer division per
    // pixel and view was a tenth of the matcher's time.
    const float delta = 8.f * static_cast<float>(before - after) / static_cast<float>(den);
    return 16 * d + static_cast<int>(delta + (delta >= 0.f ? 0.5f : -0.5f));
}

/// The disparities [1/16 px] of pixels [begin, end) of one view (skew as in winner_take_all),
/// the others `invalid`; negated for the right view.
void ViewDisparities(const Kernels& k, const std::int16_t* t, int stride, int nd, int w, int begin,
                     int end, int skew, int uniqueness, std::int16_t* winners, std::int16_t* out) {
    const Winners best{winners, winners + w, winners + 2 * w, winners + 3 * w};
    k.winner_take_all(t, stride, nd, end, skew, best);
    // OpenCV's invalid values: (min disparity - 1) * 16 of its left and its right matcher.
    const auto invalid = static_cast<std::int16_t>(skew == 0 ? -16 : -16 * nd);
    for (int u = 0; u < w; ++u) {
        const int d = best.d[u];
        if (u < begin || u >= end ||
            (uniqueness > 0 && Ambiguous(t, stride, nd, u, skew, d, uniqueness))) {
            out[u] = invalid;
            continue;
        }
        const int d16 = Subpixel(d, nd, best.before[u], best.cost[u], best.after[u]);
        out[u] = static_cast<std::int16_t>(skew == 0 ? d16 : -d16);
    }
}

}  // namespace

void CensusPlanes(const cv::Mat& image, const Kernels& k, cv::Mat* planes) {
    constexpr int r = kCensusRadius;
    cv::Mat padded;
    cv::copyMakeBorder(image, padded, r, r, r, r, cv::BORDER_REPLICATE);
    for (int p = 0; p < 3; ++p) planes[p].create(image.size(), CV_8UC1);
    for (int y = 0; y < image.rows; ++y) {
        const std::uint8_t* rows[2 * r + 1];
        for (int i = 0; i <= 2 * r; ++i) rows[i] = padded.ptr<std::uint8_t>(y + i);
        std::uint8_t* out[3] = {planes[0].ptr<std::uint8_t>(y), planes[1].ptr<std::uint8_t>(y),
                                planes[2].ptr<std::uint8_t>(y)};
        k.census(rows, image.cols, out);
    }
}

void Prefilter(const cv::Mat& image, cv::Mat* out) {
    cv::Mat sobel;
    cv::Sobel(image, sobel, CV_16S, 1, 0, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
    sobel = cv::max(cv::min(sobel, kPreFilterCap), -kPreFilterCap);
    sobel.convertTo(*out, CV_8U, 1.0, kPreFilterCap);
}

void FillInterval(const std::uint8_t* src, int w, int nd, bool reversed, std::uint8_t* value,
                  std::uint8_t* low, std::uint8_t* high) {
    const int n = reversed ? w + nd : w;
    for (int k = 0; k < n; ++k) {
        const int x = reversed ? std::max(w - 1 - k, 0) : k;
        const int v = src[x];
        const std::uint8_t a = Half(v, src[std::max(x - 1, 0)]);
        const std::uint8_t b = Half(v, src[std::min(x + 1, w - 1)]);
        value[k] = static_cast<std::uint8_t>(v);
        low[k] = std::min({a, b, value[k]});
        high[k] = std::max({a, b, value[k]});
    }
}

void RowDisparities(const Kernels& k, const std::int16_t* sum, int w, int nd, int stride,
                    int uniqueness, WtaBuffers& b, std::int16_t* left, std::int16_t* right) {
    k.transpose(sum, w, nd, stride, b.transposed.data());
    // Left: u < nd has no whole search range, as OpenCV leaves it. Right: x = 0 is invalid in
    // OpenCV's right matcher too, and x > w - nd has its range leave the left image.
    ViewDisparities(k, b.transposed.data(), stride, nd, w, nd, w, 0, uniqueness, b.winners.data(),
                    left);
    ViewDisparities(k, b.transposed.data(), stride, nd, w, 1, w - nd + 1, 1, uniqueness,
                    b.winners.data(), right);
}

}  // namespace dynobs::sgm
