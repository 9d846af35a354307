#pragma once
/// The inner loops of sgm_matcher.cpp as tables of functions that give identical bits: plain C++
/// (sgm_scalar.cpp) and OpenCV's universal intrinsics (sgm_simd.cpp, built for the baseline ISA
/// and, where the compiler can, once more for AVX2, chosen at run time). Costs and aggregated
/// costs are int16 >= 0 (signed: SSE2, the x86-64 baseline, has min and compare for int16 only)
/// in rows of `width` pixels x `num_disparities` (D) values, pixel-major (disparity d of pixel u
/// at u * D + d). Every sum saturates at kMaxCost in both versions. No OpenCV types here: the
/// AVX2 build of sgm_simd.cpp must not compile OpenCV's inline functions with AVX2.
#include <cstdint>

namespace dynobs::sgm {

/// The largest (saturated) cost.
inline constexpr std::int16_t kMaxCost = 32767;
/// Radius of the census window (5x5, 24 neighbours: three bytes).
inline constexpr int kCensusRadius = 2;

/// One image row prepared for the matching cost of every disparity. The right row is stored
/// reversed and extended so that pixel u - d of the right image is entry W - 1 - u + d (the
/// entries for u - d < 0 repeat its first pixel): the D costs of a left pixel read consecutive
/// entries. Census uses `*_census`; Birchfield-Tomasi `value`, `low` and `high` of its two
/// channels (0: Sobel prefiltered, 1: intensity).
struct CostRow {
    int width{0}, num_disparities{0};
    const std::uint8_t* left_census[3]{};
    std::uint8_t* right_census[3]{};  ///< reversed, width + D entries each
    std::uint8_t* left_value[2]{};
    std::uint8_t* left_low[2]{};
    std::uint8_t* left_high[2]{};
    std::uint8_t* right_value[2]{};  ///< reversed, width + D entries each
    std::uint8_t* right_low[2]{};
    std::uint8_t* right_high[2]{};
};

/// One path's previous costs for a pixel: L_r(p - r, d) for all d and their minimum.
/// previous[-1] and previous[D] must be readable and kMaxCost (the path buffers' sentinels).
struct PathStep {
    const std::int16_t* previous;
    std::int16_t previous_min;
    std::int16_t* out;  ///< L_r(p, d) is written here
};

/// One row of a sweep (SgmMatcher's AggregateRow): the column paths of row `cost`/`sum` from
/// the previous row into `out`, with `forward` also the left-to-right path, S = their sum
/// (added to `sum` without `forward`); and, when `back_cost`, the right-to-left path of that
/// row added to `back_sum`. Column path buffers hold W + 2 pixels per path (a zero pixel at
/// each end), each of nd + 2 values (the sentinels, PathStep); `row_buffers` the previous and
/// current pixel of the row paths (->, ->, <-, <-), their first value at [0].
struct RowSweep {
    int width{0}, nd{0}, p1{0}, p2{0};
    int column_paths{0};
    int offsets[3]{};  ///< column offset of each column path's previous pixel
    const std::int16_t* previous{nullptr};
    const std::int16_t* previous_min{nullptr};
    std::int16_t* out{nullptr};
    std::int16_t* out_min{nullptr};
    bool forward{false};
    std::int16_t* row_buffers[4]{};
    const std::int16_t* cost{nullptr};
    std::int16_t* sum{nullptr};
    const std::int16_t* back_cost{nullptr};
    std::int16_t* back_sum{nullptr};
};

/// The loop of Kernels::aggregate_row over `update`, a Kernels::update_pixel.
template <typename Update>
void SweepRow(const RowSweep& r, Update update) {
    const int nd = r.nd, pw = r.width + 2, ps = nd + 2;
    std::int16_t forward_min = 0, back_min = 0;
    for (int u = 0; u < r.width; ++u) {
        if (r.cost != nullptr) {
            PathStep steps[4];
            std::int16_t mins[4];
            for (int j = 0; j < r.column_paths; ++j) {
                const int from = j * pw + u + 1 + r.offsets[j];
                steps[j] = {r.previous + from * ps + 1, r.previous_min[from],
                            r.out + (j * pw + u + 1) * ps + 1};
            }
            if (r.forward)
                steps[r.column_paths] = {r.row_buffers[u & 1], forward_min,
                                         r.row_buffers[(u + 1) & 1]};
            update(steps, r.column_paths + (r.forward ? 1 : 0), r.cost + u * nd, nd, r.p1, r.p2,
                   !r.forward, r.forward, r.sum + u * nd, mins);
            for (int j = 0; j < r.column_paths; ++j) r.out_min[j * pw + u + 1] = mins[j];
            if (r.forward) forward_min = mins[r.column_paths];
        }
        if (r.back_cost != nullptr) {
            const int x = r.width - 1 - u;
            const PathStep step{r.row_buffers[2 + (u & 1)], back_min,
                                r.row_buffers[2 + ((u + 1) & 1)]};
            update(&step, 1, r.back_cost + x * nd, nd, r.p1, r.p2, true, true, r.back_sum + x * nd,
                   &back_min);
        }
    }
}

/// Outputs of Kernels::winner_take_all, [count] each.
struct Winners {
    std::int16_t *d, *cost, *before, *after;
};

struct Kernels {
    /// Census bytes of one row: `rows` are the 5 rows around it of the image padded by
    /// kCensusRadius; bit k of byte p is set where the (8 p + k)-th neighbour (row-major, centre
    /// skipped) is darker than the centre.
    void (*census)(const std::uint8_t* const* rows, int width, std::uint8_t** out);
    /// Per-pixel costs of one row [W * D]: the Hamming distance of the census codes (0..24).
    void (*census_cost)(const CostRow& row, std::int16_t* cost);
    /// Per-pixel costs of one row [W * D]: Birchfield-Tomasi of channel 0 + that of channel 1 / 4.
    void (*bt_cost)(const CostRow& row, std::int16_t* cost);
    /// Sums `in` [W * D] over `block` pixels along the row (borders replicate).
    void (*box_sum_row)(const std::int16_t* in, int width, int nd, int block, std::int16_t* out);
    /// out = sum of the `count` rows `in` [size each].
    void (*sum_rows)(const std::int16_t* const* in, int count, int size, std::int16_t* out);
    /// Updates up to four paths at one pixel (Hirschmuller 2008, Eq. 13):
    /// L_r(p, d) = C(p, d) + min(L_r(p - r, d), L_r(p - r, d +- 1) + P1, min_k L_r(p - r, k) + P2)
    ///             - min_k L_r(p - r, k),
    /// writes each path's L_r and its minimum over d to `mins`, and their sum to `sum` (added to
    /// it when `accumulate`). `row_last`: the last step is along the row (its `previous` was
    /// written by the previous call), a hint for the vector code.
    void (*update_pixel)(const PathStep* steps, int num_steps, const std::int16_t* cost, int nd,
                         int p1, int p2, bool accumulate, bool row_last, std::int16_t* sum,
                         std::int16_t* mins);
    /// SweepRow over update_pixel.
    void (*aggregate_row)(const RowSweep& row);
    /// The row [W * D] transposed to disparity-major [d * stride + u].
    void (*transpose)(const std::int16_t* row, int width, int nd, int stride, std::int16_t* out);
    /// Winner-take-all over a disparity-major row: for each u in [0, count), the smallest d with
    /// the least cost S(d, u + skew * d) (skew 0: left view, 1: right view), that cost and the
    /// costs at d - 1 and d + 1 (kMaxCost beyond the range).
    void (*winner_take_all)(const std::int16_t* transposed, int stride, int nd, int count, int skew,
                            const Winners& out);
};

const Kernels& ScalarKernels();
/// Universal intrinsics at OpenCV's baseline (SSE2 on x86-64); tails call ScalarKernels().
const Kernels& BaselineSimdKernels();
/// The same built for AVX2 (defined only where DYNOBS_HAVE_SGM_AVX2).
const Kernels& Avx2SimdKernels();

}  // namespace dynobs::sgm
