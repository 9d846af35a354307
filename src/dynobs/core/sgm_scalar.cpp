// The plain C++ kernels of sgm_kernels.hpp: the reference the vector kernels must equal bit for
// bit (tests/test_sgm_matcher.cpp), and their tails.
#include <algorithm>
#include <cstdint>

#include "dynobs/core/sgm_kernels.hpp"

namespace dynobs::sgm {
namespace {

std::int16_t SatAdd(int a, int b) {
    return static_cast<std::int16_t>(std::min<int>(a + b, kMaxCost));
}

void Census(const std::uint8_t* const* rows, int width, std::uint8_t** out) {
    for (int u = 0; u < width; ++u) {
        const std::uint8_t centre = rows[kCensusRadius][u + kCensusRadius];
        int bytes[3] = {0, 0, 0}, bit = 0;
        for (int dy = 0; dy <= 2 * kCensusRadius; ++dy)
            for (int dx = 0; dx <= 2 * kCensusRadius; ++dx) {
                if (dy == kCensusRadius && dx == kCensusRadius) continue;
                if (rows[dy][u + dx] < centre) bytes[bit >> 3] |= 1 << (bit & 7);
                ++bit;
            }
        for (int p = 0; p < 3; ++p) out[p][u] = static_cast<std::uint8_t>(bytes[p]);
    }
}

void CensusCost(const CostRow& row, std::int16_t* cost) {
    const int w = row.width, nd = row.num_disparities;
    for (int u = 0; u < w; ++u) {
        const int base = w - 1 - u;
        for (int d = 0; d < nd; ++d) {
            int sum = 0;
            for (int p = 0; p < 3; ++p)
                sum += __builtin_popcount(row.left_census[p][u] ^ row.right_census[p][base + d]);
            cost[u * nd + d] = static_cast<std::int16_t>(sum);
        }
    }
}

/// max(0, a - b), as the vector code's saturating subtraction.
int Above(int a, int b) { return std::max(a - b, 0); }

void BirchfieldTomasiCost(const CostRow& row, std::int16_t* cost) {
    const int w = row.width, nd = row.num_disparities;
    for (int u = 0; u < w; ++u) {
        const int base = w - 1 - u;
        for (int d = 0; d < nd; ++d) {
            int bt[2];
            for (int c = 0; c < 2; ++c) {
                const int lv = row.left_value[c][u], rv = row.right_value[c][base + d];
                bt[c] = std::min(
                    std::max(Above(lv, row.right_high[c][base + d]),
                             Above(row.right_low[c][base + d], lv)),
                    std::max(Above(rv, row.left_high[c][u]), Above(row.left_low[c][u], rv)));
            }
            cost[u * nd + d] = static_cast<std::int16_t>(bt[0] + (bt[1] >> 2));  // <= 189
        }
    }
}

void BoxSumRow(const std::int16_t* in, int width, int nd, int block, std::int16_t* out) {
    const int r = block / 2;
    for (int u = 0; u < width; ++u)
        for (int d = 0; d < nd; ++d) {
            int sum = 0;
            for (int i = -r; i <= r; ++i) sum += in[std::clamp(u + i, 0, width - 1) * nd + d];
            out[u * nd + d] = static_cast<std::int16_t>(sum);
        }
}

void SumRows(const std::int16_t* const* in, int count, int size, std::int16_t* out) {
    for (int i = 0; i < size; ++i) {
        int sum = 0;
        for (int k = 0; k < count; ++k) sum += in[k][i];
        out[i] = static_cast<std::int16_t>(sum);
    }
}

void UpdatePixel(const PathStep* steps, int num_steps, const std::int16_t* cost, int nd, int p1,
                 int p2, bool accumulate, bool /*row_last*/, std::int16_t* sum,
                 std::int16_t* mins) {
    for (int j = 0; j < num_steps; ++j) mins[j] = kMaxCost;
    for (int d = 0; d < nd; ++d) {
        int s = accumulate ? sum[d] : 0;
        for (int j = 0; j < num_steps; ++j) {
            const std::int16_t* prev = steps[j].previous;  // prev[-1], prev[D]: sentinels
            const int pmin = steps[j].previous_min;
            const int m = std::min<int>(std::min<int>(prev[d], SatAdd(pmin, p2)),
                                        SatAdd(std::min(prev[d - 1], prev[d + 1]), p1));
            const auto l = static_cast<std::int16_t>(SatAdd(cost[d], m) - pmin);
            steps[j].out[d] = l;
            mins[j] = std::min(mins[j], l);
            s = SatAdd(s, l);
        }
        sum[d] = static_cast<std::int16_t>(s);
    }
}

void AggregateRow(const RowSweep& row) { SweepRow(row, UpdatePixel); }

void Transpose(const std::int16_t* row, int width, int nd, int stride, std::int16_t* out) {
    for (int u = 0; u < width; ++u)
        for (int d = 0; d < nd; ++d) out[d * stride + u] = row[u * nd + d];
}

void WinnerTakeAll(const std::int16_t* transposed, int stride, int nd, int count, int skew,
                   const Winners& out) {
    for (int u = 0; u < count; ++u) {
        const auto at = [&](int d) { return transposed[d * stride + u + skew * d]; };
        std::int16_t best = kMaxCost, index = 0;
        for (int d = 0; d < nd; ++d) {
            if (at(d) < best) {
                best = at(d);
                index = static_cast<std::int16_t>(d);
            }
        }
        out.d[u] = index;
        out.cost[u] = best;
        out.before[u] = index > 0 ? at(index - 1) : kMaxCost;
        out.after[u] = index + 1 < nd ? at(index + 1) : kMaxCost;
    }
}

}  // namespace

const Kernels& ScalarKernels() {
    static constexpr Kernels kKernels{Census,       CensusCost, BirchfieldTomasiCost,
                                      BoxSumRow,    SumRows,    UpdatePixel,
                                      AggregateRow, Transpose,  WinnerTakeAll};
    return kKernels;
}

}  // namespace dynobs::sgm
