// The vector kernels of sgm_kernels.hpp in OpenCV's universal intrinsics, width-agnostic: built
// once at the baseline ISA (BaselineSimdKernels) and, with DYNOBS_SGM_SIMD_TABLE=Avx2SimdKernels
// and the AVX2 flags (CMakeLists.txt), once more with 256-bit vectors. Each gives the bits of
// sgm_scalar.cpp: the same saturating int16 arithmetic (the vector + and - on 16-bit lanes
// saturate), and ScalarKernels() for what does not fill a vector.
#include <cstdint>

#ifdef __AVX2__
#include <immintrin.h>  // what OpenCV's dispatcher includes for its AVX2 builds
#endif
#include <opencv2/core/hal/intrin.hpp>

#include "dynobs/core/sgm_kernels.hpp"

#ifndef DYNOBS_SGM_SIMD_TABLE
#define DYNOBS_SGM_SIMD_TABLE BaselineSimdKernels
#endif

namespace dynobs::sgm {
namespace {

#if CV_SIMD
void Census(const std::uint8_t* const* rows, int width, std::uint8_t** out) {
    const int n = cv::v_uint8::nlanes;
    int u = 0;
    for (; u + n <= width; u += n) {
        const cv::v_uint8 centre = cv::vx_load(rows[kCensusRadius] + u + kCensusRadius);
        cv::v_uint8 bytes[3] = {cv::vx_setzero_u8(), cv::vx_setzero_u8(), cv::vx_setzero_u8()};
        int bit = 0;
        for (int dy = 0; dy <= 2 * kCensusRadius; ++dy)
            for (int dx = 0; dx <= 2 * kCensusRadius; ++dx) {
                if (dy == kCensusRadius && dx == kCensusRadius) continue;
                const cv::v_uint8 darker = cv::vx_load(rows[dy] + u + dx) < centre;
                const auto mask = static_cast<std::uint8_t>(1 << (bit & 7));
                bytes[bit >> 3] = bytes[bit >> 3] | (darker & cv::vx_setall_u8(mask));
                ++bit;
            }
        for (int p = 0; p < 3; ++p) cv::v_store(out[p] + u, bytes[p]);
    }
    if (u == width) return;
    const std::uint8_t* tail_rows[2 * kCensusRadius + 1];
    for (int i = 0; i <= 2 * kCensusRadius; ++i) tail_rows[i] = rows[i] + u;
    std::uint8_t* tail_out[3] = {out[0] + u, out[1] + u, out[2] + u};
    ScalarKernels().census(tail_rows, width - u, tail_out);
}

void CensusCost(const CostRow& row, std::int16_t* cost) {
    const int w = row.width, nd = row.num_disparities;
    const int n8 = cv::v_uint8::nlanes, n16 = cv::v_uint16::nlanes;
    if (nd % n8 != 0) return ScalarKernels().census_cost(row, cost);
    for (int u = 0; u < w; ++u) {
        const int base = w - 1 - u;
        cv::v_uint8 left[3];
        for (int p = 0; p < 3; ++p) left[p] = cv::vx_setall_u8(row.left_census[p][u]);
        for (int d = 0; d < nd; d += n8) {
            cv::v_uint8 sum = cv::v_popcount(cv::vx_load(row.right_census[0] + base + d) ^ left[0]);
            for (int p = 1; p < 3; ++p)
                sum = sum + cv::v_popcount(cv::vx_load(row.right_census[p] + base + d) ^ left[p]);
            cv::v_uint16 lo, hi;
            cv::v_expand(sum, lo, hi);
            cv::v_store(cost + u * nd + d, cv::v_reinterpret_as_s16(lo));
            cv::v_store(cost + u * nd + d + n16, cv::v_reinterpret_as_s16(hi));
        }
    }
}

void BirchfieldTomasiCost(const CostRow& row, std::int16_t* cost) {
    const int w = row.width, nd = row.num_disparities;
    const int n = cv::v_int16::nlanes;
    if (nd % n != 0) return ScalarKernels().bt_cost(row, cost);
    const cv::v_int16 zero = cv::vx_setzero_s16();
    for (int u = 0; u < w; ++u) {
        const int base = w - 1 - u;
        for (int d = 0; d < nd; d += n) {
            cv::v_int16 bt[2];
            for (int c = 0; c < 2; ++c) {  // samples <= 255: the int16 differences are exact
                const cv::v_int16 lv = cv::vx_setall_s16(row.left_value[c][u]);
                const cv::v_int16 llo = cv::vx_setall_s16(row.left_low[c][u]);
                const cv::v_int16 lhi = cv::vx_setall_s16(row.left_high[c][u]);
                const auto load = [&](const std::uint8_t* p) {
                    return cv::v_reinterpret_as_s16(cv::vx_load_expand(p + base + d));
                };
                const cv::v_int16 rv = load(row.right_value[c]);
                const cv::v_int16 to_right =
                    cv::v_max(lv - load(row.right_high[c]), load(row.right_low[c]) - lv);
                const cv::v_int16 to_left = cv::v_max(rv - lhi, llo - rv);
                bt[c] = cv::v_max(cv::v_min(to_right, to_left), zero);
            }
            cv::v_store(cost + u * nd + d, bt[0] + (bt[1] >> 2));
        }
    }
}

void BoxSumRow(const std::int16_t* in, int width, int nd, int block, std::int16_t* out) {
    const int r = block / 2;
    const auto at = [&](int u) { return in + (u < 0 ? 0 : u >= width ? width - 1 : u) * nd; };
    for (int d = 0; d < nd; ++d) {
        int sum = 0;
        for (int i = -r; i <= r; ++i) sum += at(i)[d];
        out[d] = static_cast<std::int16_t>(sum);
    }
    // The window sums fit 15 bits (Validate bounds the block): the running sum in wrapping
    // arithmetic is exact, the sum of sgm_scalar.cpp.
    const int n = cv::v_int16::nlanes;
    for (int u = 1; u < width; ++u) {
        const std::int16_t *add = at(u + r), *sub = at(u - r - 1), *prev = out + (u - 1) * nd;
        std::int16_t* o = out + u * nd;
        int d = 0;
        for (; d + n <= nd; d += n)
            cv::v_store(o + d,
                        cv::v_sub_wrap(cv::v_add_wrap(cv::vx_load(prev + d), cv::vx_load(add + d)),
                                       cv::vx_load(sub + d)));
        for (; d < nd; ++d) o[d] = static_cast<std::int16_t>(prev[d] + add[d] - sub[d]);
    }
}

void SumRows(const std::int16_t* const* in, int count, int size, std::int16_t* out) {
    const int n = cv::v_int16::nlanes;
    int i = 0;
    for (; i + n <= size; i += n) {
        cv::v_int16 sum = cv::vx_load(in[0] + i);
        for (int k = 1; k < count; ++k) sum = cv::v_add_wrap(sum, cv::vx_load(in[k] + i));
        cv::v_store(out + i, sum);
    }
    for (; i < size; ++i) {
        int sum = 0;
        for (int k = 0; k < count; ++k) sum += in[k][i];
        out[i] = static_cast<std::int16_t>(sum);
    }
}

/// update_pixel for N paths: disparities in the lanes. The neighbours d - 1 and d + 1 of a column
/// path are loaded one element off (the sentinels at either end); those of the row path (the
/// last with `kRowLast`), which the previous pixel has just stored, are shifted in from the
/// adjacent vectors: a load across two recent stores would stall on store forwarding.
template <int N, bool kRowLast>
void UpdatePixelN(const PathStep* steps, const std::int16_t* cost, int nd, int p1, int p2,
                  bool accumulate, std::int16_t* sum, std::int16_t* mins) {
    constexpr int n = cv::v_int16::nlanes;
    const cv::v_int16 vp1 = cv::vx_setall_s16(static_cast<std::int16_t>(p1));
    const cv::v_int16 inf = cv::vx_setall_s16(kMaxCost);
    cv::v_int16 pmin[N], big[N], vmin[N];
    for (int j = 0; j < N; ++j) {
        pmin[j] = cv::vx_setall_s16(steps[j].previous_min);
        big[j] = pmin[j] + cv::vx_setall_s16(static_cast<std::int16_t>(p2));
        vmin[j] = inf;
    }
    const std::int16_t* row_prev = steps[N - 1].previous;
    cv::v_int16 row_low = inf, row_cur = cv::vx_load(row_prev);
    for (int d = 0; d < nd; d += n) {
        const cv::v_int16 c = cv::vx_load(cost + d);
        cv::v_int16 s = accumulate ? cv::vx_load(sum + d) : cv::vx_setzero_s16();
        for (int j = 0; j < N; ++j) {
            const std::int16_t* prev = steps[j].previous + d;
            cv::v_int16 here, near;
            if (kRowLast && j == N - 1) {
                const cv::v_int16 next = d + n < nd ? cv::vx_load(row_prev + d + n) : inf;
                here = row_cur;
                near = cv::v_min(cv::v_extract<n - 1>(row_low, row_cur),
                                 cv::v_extract<1>(row_cur, next));
                row_low = row_cur;
                row_cur = next;
            } else {
                here = cv::vx_load(prev);
                near = cv::v_min(cv::vx_load(prev - 1), cv::vx_load(prev + 1));
            }
            const cv::v_int16 m = cv::v_min(cv::v_min(here, big[j]), near + vp1);
            const cv::v_int16 l = (c + m) - pmin[j];
            cv::v_store(steps[j].out + d, l);
            vmin[j] = cv::v_min(vmin[j], l);
            s = s + l;
        }
        cv::v_store(sum + d, s);
    }
    for (int j = 0; j < N; ++j) mins[j] = cv::v_reduce_min(vmin[j]);
}

void UpdatePixel(const PathStep* steps, int num_steps, const std::int16_t* cost, int nd, int p1,
                 int p2, bool accumulate, bool row_last, std::int16_t* sum, std::int16_t* mins) {
    if (nd % cv::v_int16::nlanes == 0) {
        const int key = num_steps * 2 + (row_last ? 1 : 0);
        switch (key) {
#define DYNOBS_SGM_CASE(n_steps, row) \
    case n_steps * 2 + row:           \
        return UpdatePixelN<n_steps, row>(steps, cost, nd, p1, p2, accumulate, sum, mins);
            DYNOBS_SGM_CASE(1, 0)
            DYNOBS_SGM_CASE(1, 1)
            DYNOBS_SGM_CASE(2, 0)
            DYNOBS_SGM_CASE(2, 1)
            DYNOBS_SGM_CASE(3, 0)
            DYNOBS_SGM_CASE(3, 1)
            DYNOBS_SGM_CASE(4, 0)
            DYNOBS_SGM_CASE(4, 1)
#undef DYNOBS_SGM_CASE
            default:
                break;
        }
    }
    ScalarKernels().update_pixel(steps, num_steps, cost, nd, p1, p2, accumulate, row_last, sum,
                                 mins);
}

void AggregateRow(const RowSweep& row) {
    if (row.nd % cv::v_int16::nlanes != 0) return ScalarKernels().aggregate_row(row);
    // The per-pixel update inlined: the path counts of a row are constants of its loop.
    SweepRow(
        row, [](const PathStep* steps, int num_steps, const std::int16_t* cost, int nd, int p1,
                int p2, bool accumulate, bool row_last, std::int16_t* sum, std::int16_t* mins) {
            if (row_last && num_steps == 4)
                UpdatePixelN<4, true>(steps, cost, nd, p1, p2, accumulate, sum, mins);
            else if (row_last && num_steps == 1)
                UpdatePixelN<1, true>(steps, cost, nd, p1, p2, accumulate, sum, mins);
            else
                UpdatePixel(steps, num_steps, cost, nd, p1, p2, accumulate, row_last, sum, mins);
        });
}

/// Transposes the 8x8 block of int16 at `in` (row stride in_stride) to `out` (out_stride).
void Transpose8x8(const std::int16_t* in, int in_stride, std::int16_t* out, int out_stride) {
    cv::v_int16x8 r[8], t[8];
    for (int i = 0; i < 8; ++i) r[i] = cv::v_load(in + i * in_stride);
    for (int i = 0; i < 8; i += 2) cv::v_zip(r[i], r[i + 1], t[i], t[i + 1]);
    cv::v_int32x4 s[8];
    for (int i = 0; i < 8; i += 4) {
        cv::v_zip(cv::v_reinterpret_as_s32(t[i]), cv::v_reinterpret_as_s32(t[i + 2]), s[i],
                  s[i + 1]);
        cv::v_zip(cv::v_reinterpret_as_s32(t[i + 1]), cv::v_reinterpret_as_s32(t[i + 3]), s[i + 2],
                  s[i + 3]);
    }
    for (int i = 0; i < 4; ++i) {
        // Columns 2 i and 2 i + 1: the 64-bit halves of rows 0-3 and of rows 4-7.
        cv::v_store(out + (2 * i) * out_stride,
                    cv::v_reinterpret_as_s16(cv::v_combine_low(s[i], s[i + 4])));
        cv::v_store(out + (2 * i + 1) * out_stride,
                    cv::v_reinterpret_as_s16(cv::v_combine_high(s[i], s[i + 4])));
    }
}

void Transpose(const std::int16_t* row, int width, int nd, int stride, std::int16_t* out) {
    if (nd % 8 != 0) return ScalarKernels().transpose(row, width, nd, stride, out);
    int u0 = 0;
    for (; u0 + 8 <= width; u0 += 8)
        for (int d0 = 0; d0 < nd; d0 += 8)
            Transpose8x8(row + u0 * nd + d0, nd, out + d0 * stride + u0, stride);
    ScalarKernels().transpose(row + u0 * nd, width - u0, nd, stride, out + u0);
}

void WinnerTakeAll(const std::int16_t* transposed, int stride, int nd, int count, int skew,
                   const Winners& out) {
    const int n = cv::v_int16::nlanes;
    const cv::v_int16 inf = cv::vx_setall_s16(kMaxCost);
    int u = 0;
    for (; u + n <= count; u += n) {
        // The costs beside the best are kept as it moves: `before` from the previous d, `after`
        // at the d following an improvement.
        cv::v_int16 best = inf, index = cv::vx_setzero_s16(), before = inf, after = inf;
        cv::v_int16 previous = inf, improved = cv::vx_setzero_s16();
        for (int d = 0; d < nd; ++d) {
            const cv::v_int16 s = cv::vx_load(transposed + d * stride + u + skew * d);
            after = cv::v_select(improved, s, after);
            improved = s < best;
            before = cv::v_select(improved, previous, before);
            index = cv::v_select(improved, cv::vx_setall_s16(static_cast<std::int16_t>(d)), index);
            best = cv::v_min(best, s);
            previous = s;
        }
        after = cv::v_select(improved, inf, after);  // the best at nd - 1 has no d + 1
        cv::v_store(out.d + u, index);
        cv::v_store(out.cost + u, best);
        cv::v_store(out.before + u, before);
        cv::v_store(out.after + u, after);
    }
    const Winners tail{out.d + u, out.cost + u, out.before + u, out.after + u};
    ScalarKernels().winner_take_all(transposed + u, stride, nd, count - u, skew, tail);
}
#endif

}  // namespace

const Kernels& DYNOBS_SGM_SIMD_TABLE() {
#if CV_SIMD
    static constexpr Kernels kKernels{Census,       CensusCost, BirchfieldTomasiCost,
                                      BoxSumRow,    SumRows,    UpdatePixel,
                                      AggregateRow, Transpose,  WinnerTakeAll};
    return kKernels;
#else
    return ScalarKernels();
#endif
}

}  // namespace dynobs::sgm
