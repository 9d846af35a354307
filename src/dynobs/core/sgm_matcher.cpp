#include "dynobs/core/sgm_matcher.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "dynobs/core/config_error.hpp"
#include "dynobs/core/sgm_kernels.hpp"
#include "dynobs/core/sgm_rows.hpp"

namespace dynobs {
namespace {

/// Row bands matched in parallel (cv::parallel_for_), a constant so that the result does not
/// depend on the machine's thread count: the paths along the columns restart in each band.
constexpr int kBands = 2;
/// Rows above (and, with the upward paths, below) its own that a band's column paths start at,
/// so that they reach its first row with some history, as OpenCV's 3-way SGBM does.
constexpr int kBandOverlap = 8;

/// Paths along the columns of one sweep: the column offsets of their previous pixel.
struct ColumnPaths {
    int count{0};
    int offsets[3]{};
};

/// Path buffers hold each pixel's D costs between two kMaxCost sentinels (see PathStep).
int PathStride(int nd) { return nd + 2; }

/// Every pixel slot of a path buffer to: sentinel, D zeros (a path starts there), sentinel.
void ResetPaths(std::vector<std::int16_t>& paths, int nd) {
    const int ps = PathStride(nd);
    std::fill(paths.begin(), paths.end(), 0);
    for (size_t k = 0; k < paths.size(); k += static_cast<size_t>(ps)) {
        paths[k] = sgm::kMaxCost;
        paths[k + static_cast<size_t>(ps) - 1] = sgm::kMaxCost;
    }
}

/// A row's C and S in a sweep (null: no such row).
struct RowIo {
    const std::int16_t* cost{nullptr};
    std::int16_t* sum{nullptr};
};

/// One band's buffers, kept across frames.
struct Band {
    std::vector<std::uint8_t> row_bytes;             ///< CostRow storage
    std::vector<std::int16_t> pixel_cost;            ///< a ring of `block` box-summed cost rows
    std::vector<int> ring_row;                       ///< the image row in each ring slot (-1: none)
    std::vector<std::int16_t> cost, sum;             ///< C and S: one row, or every row swept
    std::vector<std::int16_t> path[2], path_min[2];  ///< column paths, previous and current row
    std::vector<std::int16_t> horizontal[4];  ///< row paths, previous and current pixel: ->, <-
    sgm::WtaBuffers wta;
};

/// The vector kernels for this CPU: the AVX2 build where it runs, else OpenCV's baseline.
const sgm::Kernels& SimdKernels() {
#ifdef DYNOBS_HAVE_SGM_AVX2
    if (cv::checkHardwareSupport(CV_CPU_AVX2)) return sgm::Avx2SimdKernels();
#endif
    return sgm::BaselineSimdKernels();
}

}  // namespace

std::string Validate(const SgmConfig& c) {
    if (c.cost != "census" && c.cost != "bt")
        return "cost must be census or bt, not '" + c.cost + "'";
    if (c.paths != 4 && c.paths != 5 && c.paths != 8) return "paths must be 4, 5 or 8";
    if (c.block_size != 0 &&
        (c.block_size < 1 || c.block_size > kMaxSgmBlockSize || c.block_size % 2 == 0))
        return "block_size must be 0 or odd in [1, " + std::to_string(kMaxSgmBlockSize) + "]";
    if (c.p1 < 0 || c.p1 > 255) return "p1 must be in [0, 255]";
    if (c.p2 < 0 || c.p2 > 255) return "p2 must be in [0, 255]";
    if (c.P2(1) < c.P1(1)) return "p2 must be at least p1";
    return {};
}

struct SgmMatcher::Impl {
    SgmConfig config;
    int nd{0}, block{1}, uniqueness{0}, p1{0}, p2{0};
    const sgm::Kernels* k{nullptr};  ///< scalar or vector
    int w{0}, h{0}, stride{0};
    cv::Mat census[2][3];    ///< census byte planes of the left and right image (CV_8UC1)
    cv::Mat prefiltered[2];  ///< Birchfield-Tomasi's channel 0 of the left and right image
    const cv::Mat* images[2]{};
    Band bands[kBands];
    cv::Mat* out[2]{};

    bool TwoSweeps() const { return config.paths != 5; }
    void Prepare(const cv::Mat& left, const cv::Mat& right);
    void Allocate(Band& b, int rows) const;
    sgm::CostRow MakeRow(Band& b, int y) const;
    void RowCost(Band& b, int y, std::int16_t* cost) const;
    void AggregateRow(Band& b, const ColumnPaths& paths, bool forward, bool first, const RowIo& row,
                      const RowIo& back) const;
    void Disparities(Band& b, int y, const std::int16_t* sum) const;
    void RunBand(int index);
};

void SgmMatcher::Impl::Prepare(const cv::Mat& left, const cv::Mat& right) {
    images[0] = &left;
    images[1] = &right;
    cv::parallel_for_(cv::Range(0, 2), [&](const cv::Range& r) {
        for (int i = r.start; i < r.end; ++i) {
            if (config.cost == "census")
                sgm::CensusPlanes(*images[i], *k, census[i]);
            else
                sgm::Prefilter(*images[i], &prefiltered[i]);
        }
    });
}

void SgmMatcher::Impl::Allocate(Band& b, int rows) const {
    const auto row = static_cast<size_t>(w) * static_cast<size_t>(nd);
    b.row_bytes.resize(static_cast<size_t>(15 * (w + nd)));
    b.pixel_cost.resize(row * static_cast<size_t>(block));
    b.ring_row.assign(static_cast<size_t>(block), -1);
    b.cost.resize(row * static_cast<size_t>(rows));
    b.sum.resize(row * static_cast<size_t>(rows));
    for (int i = 0; i < 2; ++i) {
        b.path[i].resize(static_cast<size_t>(3 * (w + 2) * PathStride(nd)));
        ResetPaths(b.path[i], nd);
        b.path_min[i].assign(static_cast<size_t>(3 * (w + 2)), 0);
    }
    for (auto& buffer : b.horizontal) buffer.resize(static_cast<size_t>(PathStride(nd)));
    b.wta.transposed.assign(static_cast<size_t>(nd * stride), sgm::kMaxCost);
    b.wta.winners.resize(static_cast<size_t>(4 * w));
}

sgm::CostRow SgmMatcher::Impl::MakeRow(Band& b, int y) const {
    sgm::CostRow row;
    row.width = w;
    row.num_disparities = nd;
    const int n = w + nd;
    std::uint8_t* bytes = b.row_bytes.data();
    if (config.cost == "census") {
        for (int p = 0; p < 3; ++p) {
            row.left_census[p] = census[0][p].ptr<std::uint8_t>(y);
            row.right_census[p] = bytes + p * n;
            const std::uint8_t* src = census[1][p].ptr<std::uint8_t>(y);
            for (int k = 0; k < n; ++k) row.right_census[p][k] = src[std::max(w - 1 - k, 0)];
        }
        return row;
    }
    for (int c = 0; c < 2; ++c) {
        std::uint8_t* base = bytes + 6 * c * n;
        row.left_value[c] = base, row.left_low[c] = base + n, row.left_high[c] = base + 2 * n;
        row.right_value[c] = base + 3 * n, row.right_low[c] = base + 4 * n;
        row.right_high[c] = base + 5 * n;
        const cv::Mat& l = c == 0 ? prefiltered[0] : *images[0];
        const cv::Mat& r = c == 0 ? prefiltered[1] : *images[1];
        sgm::FillInterval(l.ptr<std::uint8_t>(y), w, nd, false, row.left_value[c], row.left_low[c],
                          row.left_high[c]);
        sgm::FillInterval(r.ptr<std::uint8_t>(y), w, nd, true, row.right_value[c], row.right_low[c],
                          row.right_high[c]);
    }
    return row;
}

void SgmMatcher::Impl::RowCost(Band& b, int y, std::int16_t* cost) const {
    const int r = block / 2;
    const size_t size = static_cast<size_t>(w) * static_cast<size_t>(nd);
    const std::int16_t* rows[kMaxSgmBlockSize];
    for (int i = -r; i <= r; ++i) {
        const int yy = std::clamp(y + i, 0, h - 1);
        const int slot = yy % block;
        std::int16_t* pc = b.pixel_cost.data() + static_cast<size_t>(slot) * size;
        if (b.ring_row[static_cast<size_t>(slot)] != yy) {
            const sgm::CostRow row = MakeRow(b, yy);
            std::int16_t* raw = block == 1 ? pc : cost;  // cost is free scratch until the sum
            if (config.cost == "census")
                k->census_cost(row, raw);
            else
                k->bt_cost(row, raw);
            if (block > 1) k->box_sum_row(raw, w, nd, block, pc);
            b.ring_row[static_cast<size_t>(slot)] = yy;
        }
        rows[i + r] = pc;
    }
    k->sum_rows(rows, block, static_cast<int>(size), cost);
}

/// One step of a sweep over the row: the column paths of `row` from the previous row (b.path[0],
/// zero on the sweep's first row, where they start) into b.path[1], with `forward` also the
/// left-to-right path; S of `row` = their sum (added to it without `forward`: the upward sweep).
/// In the same loop the right-to-left path of `back` (the previous row of the downward sweep) is
/// added to its S: an independent chain of dependent pixels that the first one's work hides.
void SgmMatcher::Impl::AggregateRow(Band& b, const ColumnPaths& paths, bool forward, bool first,
                                    const RowIo& row, const RowIo& back) const {
    if (first) {
        ResetPaths(b.path[0], nd);
        std::fill(b.path_min[0].begin(), b.path_min[0].end(), 0);
    }
    for (auto& buffer : b.horizontal) ResetPaths(buffer, nd);
    sgm::RowSweep sweep;
    sweep.width = w, sweep.nd = nd, sweep.p1 = p1, sweep.p2 = p2;
    sweep.column_paths = paths.count;
    std::copy(paths.offsets, paths.offsets + 3, sweep.offsets);
    sweep.previous = b.path[0].data(), sweep.previous_min = b.path_min[0].data();
    sweep.out = b.path[1].data(), sweep.out_min = b.path_min[1].data();
    sweep.forward = forward;
    for (int i = 0; i < 4; ++i) sweep.row_buffers[i] = b.horizontal[i].data() + 1;
    sweep.cost = row.cost, sweep.sum = row.sum;
    sweep.back_cost = back.cost, sweep.back_sum = back.sum;
    k->aggregate_row(sweep);
    std::swap(b.path[0], b.path[1]);
    std::swap(b.path_min[0], b.path_min[1]);
}

/// Winner-take-all of row y for both views from its S (sgm_rows.hpp).
void SgmMatcher::Impl::Disparities(Band& b, int y, const std::int16_t* sum) const {
    sgm::RowDisparities(*k, sum, w, nd, stride, uniqueness, b.wta, out[0]->ptr<std::int16_t>(y),
                        out[1]->ptr<std::int16_t>(y));
}

void SgmMatcher::Impl::RunBand(int index) {
    Band& b = bands[index];
    // Bands of equal work: one pass down makes every band but the first sweep kBandOverlap
    // more rows, so the first is that much taller.
    const int extra = TwoSweeps() ? 0 : kBandOverlap;
    const auto start = [&](int i) {
        return i == kBands ? h : std::min(h, i * (h + extra) / kBands);
    };
    const int y0 = start(index), y1 = start(index + 1);
    if (y0 >= y1) return;
    const int top = std::max(0, y0 - kBandOverlap);
    const int bottom = TwoSweeps() ? std::min(h, y1 + kBandOverlap) : y1;
    Allocate(b, TwoSweeps() ? bottom - top : 2);
    std::fill(b.ring_row.begin(), b.ring_row.end(), -1);
    const ColumnPaths down = config.paths == 4 ? ColumnPaths{1, {0}} : ColumnPaths{3, {0, -1, 1}};
    const size_t row = static_cast<size_t>(w) * static_cast<size_t>(nd);
    const auto at = [&](std::vector<std::int16_t>& v, int y) {
        return v.data() + (TwoSweeps() ? static_cast<size_t>(y - top) : (y & 1)) * row;
    };
    // Row y's right-to-left path runs with row y + 1's other paths (AggregateRow).
    for (int y = top; y <= bottom; ++y) {
        const RowIo row = y < bottom ? RowIo{at(b.cost, y), at(b.sum, y)} : RowIo{};
        const RowIo back = y > top ? RowIo{at(b.cost, y - 1), at(b.sum, y - 1)} : RowIo{};
        if (y < bottom) RowCost(b, y, at(b.cost, y));
        AggregateRow(b, down, true, y == top, row, back);
        if (!TwoSweeps() && y > y0) Disparities(b, y - 1, at(b.sum, y - 1));
    }
    if (!TwoSweeps()) return;
    // The mirrored column paths (from below), on a second sweep up the stored C and S.
    ColumnPaths up = down;
    for (int j = 0; j < up.count; ++j) up.offsets[j] = -up.offsets[j];
    for (int y = bottom - 1; y >= y0; --y) {
        AggregateRow(b, up, false, y == bottom - 1, RowIo{at(b.cost, y), at(b.sum, y)}, RowIo{});
        if (y < y1) Disparities(b, y, at(b.sum, y));
    }
}

SgmMatcher::SgmMatcher(const SgmConfig& config, int num_disparities, int block_size,
                       int uniqueness_ratio, SgmKernel kernel)
    : impl_(std::make_unique<Impl>()) {
    ThrowIfInvalid("sgm", Validate(config));
    Impl& m = *impl_;
    m.config = config;
    m.nd = num_disparities;
    m.block = block_size;
    m.uniqueness = uniqueness_ratio;
    m.p1 = config.P1(block_size);
    m.p2 = std::min<int>(config.P2(block_size), sgm::kMaxCost);
    m.k = kernel == SgmKernel::kScalar         ? &sgm::ScalarKernels()
          : kernel == SgmKernel::kBaselineSimd ? &sgm::BaselineSimdKernels()
                                               : &SimdKernels();
}

SgmMatcher::~SgmMatcher() = default;

void SgmMatcher::Compute(const cv::Mat& left, const cv::Mat& right, cv::Mat* left16,
                         cv::Mat* right16) {
    CV_Assert(left.type() == CV_8UC1 && right.type() == CV_8UC1 && left.size() == right.size());
    Impl& m = *impl_;
    left16->create(left.size(), CV_16S);
    right16->create(left.size(), CV_16S);
    if (left.cols <= m.nd || left.rows == 0) {  // no pixel has its whole search range
        left16->setTo(-16);
        right16->setTo(-16 * m.nd);
        return;
    }
    m.w = left.cols;
    m.h = left.rows;
    m.stride = (m.w + m.nd + 7) / 8 * 8;
    m.out[0] = left16;
    m.out[1] = right16;
    m.Prepare(left, right);
    cv::parallel_for_(
        cv::Range(0, kBands),
        [&](const cv::Range& r) {
            for (int i = r.start; i < r.end; ++i) m.RunBand(i);
        },
        kBands);
}

}  // namespace dynobs
