#include "dynobs/eval/clear_mot.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>

namespace dynobs {
namespace {

/// Relative slack on the threshold, so that decimal coordinates read from a CSV (1.1 - 0.7 is
/// 0.40000000000000013 in doubles) still match at exactly the threshold.
constexpr double kThresholdSlack = 1e-9;

/// Cost of a pair beyond the threshold (real costs, a distance or 1 - IoU, are >= 0).
constexpr double kBeyond = -1.0;

using Matrix = std::vector<std::vector<double>>;

/// Kuhn-Munkres with row/column potentials for rows <= cols (e-maxx formulation, 1-based).
std::vector<int> SolveWide(const Matrix& a) {
    const size_t n = a.size(), m = a[0].size();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0), min_v(m + 1);
    std::vector<size_t> row_of(m + 1, 0), way(m + 1, 0);  // row_of[0] is the row being added
    std::vector<char> used(m + 1);
    for (size_t i = 1; i <= n; ++i) {
        row_of[0] = i;
        size_t j0 = 0;
        std::fill(min_v.begin(), min_v.end(), inf);
        std::fill(used.begin(), used.end(), 0);
        do {  // grow the alternating tree until it reaches a free column
            used[j0] = 1;
            const size_t i0 = row_of[j0];
            double delta = inf;
            size_t j1 = 0;
            for (size_t j = 1; j <= m; ++j) {
                if (used[j]) continue;
                const double reduced = a[i0 - 1][j - 1] - u[i0] - v[j];
                if (reduced < min_v[j]) {
                    min_v[j] = reduced;
                    way[j] = j0;
                }
                if (min_v[j] < delta) {
                    delta = min_v[j];
                    j1 = j;
                }
            }
            for (size_t j = 0; j <= m; ++j) {
                if (used[j]) {
                    u[row_of[j]] += delta;
                    v[j] -= delta;
                } else {
                    min_v[j] -= delta;
                }
            }
            j0 = j1;
        } while (row_of[j0] != 0);
        do {  // flip the augmenting path
            const size_t j1 = way[j0];
            row_of[j0] = row_of[j1];
            j0 = j1;
        } while (j0 != 0);
    }
    std::vector<int> col_of_row(n, -1);
    for (size_t j = 1; j <= m; ++j)
        if (row_of[j] != 0) col_of_row[row_of[j] - 1] = static_cast<int>(j - 1);
    return col_of_row;
}

/// One frame: the ids, and the cost of each (ground truth, hypothesis) pair or kBeyond.
struct Frame {
    int number{0};
    std::vector<int> gt_ids, hyp_ids;
    Matrix cost;
};

/// The frames in increasing order; cost(o, h) is nullopt when the pair is beyond the threshold.
template <typename Item, typename PairCost>
std::vector<Frame> BuildFrames(const std::vector<Item>& gt, const std::vector<Item>& hyp,
                               const PairCost& cost) {
    std::map<int, std::pair<std::vector<const Item*>, std::vector<const Item*>>> by_frame;
    for (const Item& o : gt) by_frame[o.frame].first.push_back(&o);
    for (const Item& h : hyp) by_frame[h.frame].second.push_back(&h);
    std::vector<Frame> frames;
    for (const auto& [number, items] : by_frame) {
        Frame& f = frames.emplace_back();
        f.number = number;
        for (const Item* o : items.first) f.gt_ids.push_back(o->id);
        for (const Item* h : items.second) f.hyp_ids.push_back(h->id);
        for (const Item* o : items.first) {
            std::vector<double>& row = f.cost.emplace_back();
            for (const Item* h : items.second) row.push_back(cost(*o, *h).value_or(kBeyond));
        }
    }
    return frames;
}

/// The correspondences remembered across frames, also across misses and absences.
struct Memory {
    std::map<int, int> hyp_of_object;  ///< last hypothesis id each ground-truth id matched
    std::map<int, int> object_of_hyp;  ///< last ground-truth id each hypothesis id matched
};

/// Step 1: keep (o, h) when h was o's last match, o was h's last match, and the pair is within
/// the threshold. The second condition resolves two objects remembering the same hypothesis.
/// Returns the hypothesis index of each ground-truth index, -1 where none.
std::vector<int> KeepCorrespondences(const Frame& f, const Memory& memory) {
    std::vector<int> match(f.gt_ids.size(), -1);
    for (size_t i = 0; i < f.gt_ids.size(); ++i) {
        const auto remembered = memory.hyp_of_object.find(f.gt_ids[i]);
        if (remembered == memory.hyp_of_object.end()) continue;
        if (memory.object_of_hyp.at(remembered->second) != f.gt_ids[i]) continue;
        for (size_t j = 0; j < f.hyp_ids.size(); ++j)
            if (f.hyp_ids[j] == remembered->second && f.cost[i][j] != kBeyond)
                match[i] = static_cast<int>(j);
    }
    return match;
}

/// Step 2: an exact assignment of the rest. Pairs beyond the threshold cost more than all
/// pairs within it together, so the minimum first maximises the matches, then minimises the
/// summed cost; assigned pairs beyond the threshold are dropped afterwards.
void AssignRest(const Frame& f, std::vector<int>& match) {
    std::vector<bool> used(f.hyp_ids.size(), false);
    for (const int j : match)
        if (j >= 0) used[static_cast<size_t>(j)] = true;
    std::vector<size_t> rows, cols;
    for (size_t i = 0; i < match.size(); ++i)
        if (match[i] < 0) rows.push_back(i);
    for (size_t j = 0; j < used.size(); ++j)
        if (!used[j]) cols.push_back(j);
    Matrix costs(rows.size(), std::vector<double>(cols.size()));
    double within_sum = 0.0;
    for (size_t r = 0; r < rows.size(); ++r)
        for (size_t c = 0; c < cols.size(); ++c) {
            costs[r][c] = f.cost[rows[r]][cols[c]];
            if (costs[r][c] != kBeyond) within_sum += costs[r][c];
        }
    for (auto& row : costs) std::replace(row.begin(), row.end(), kBeyond, 1.0 + within_sum);
    const std::vector<int> col_of_row = SolveAssignment(costs);
    for (size_t r = 0; r < rows.size(); ++r) {
        if (col_of_row[r] < 0) continue;
        const size_t j = cols[static_cast<size_t>(col_of_row[r])];
        if (f.cost[rows[r]][j] != kBeyond) match[rows[r]] = static_cast<int>(j);
    }
}

/// Totals plus the matched/unmatched history of each ground-truth id in frame order.
struct Tally {
    ClearMotResult result;
    std::map<int, std::vector<bool>> history;
};

/// Counts one frame's matches, misses, false positives and switches and updates the memory.
void CountFrame(const Frame& f, const std::vector<int>& match, Memory& memory, Tally& tally) {
    ClearMotResult& r = tally.result;
    r.num_false_positives += static_cast<int>(f.hyp_ids.size());
    for (size_t i = 0; i < match.size(); ++i) {
        const int o = f.gt_ids[i];
        tally.history[o].push_back(match[i] >= 0);
        if (match[i] < 0) {
            ++r.num_misses;
            continue;
        }
        const int h = f.hyp_ids[static_cast<size_t>(match[i])];
        const auto remembered = memory.hyp_of_object.find(o);
        if (remembered != memory.hyp_of_object.end() && remembered->second != h) ++r.num_switches;
        memory.hyp_of_object[o] = h;
        memory.object_of_hyp[h] = o;
        ++r.num_matches;
        r.matches.push_back({f.number, o, h});
        --r.num_false_positives;
        r.total_cost += f.cost[i][static_cast<size_t>(match[i])];
    }
}

/// Number of times a matched run is followed by an unmatched run and then by a matched one.
int Fragmentations(const std::vector<bool>& matched) {
    int count = 0;
    bool seen_match = false, interrupted = false;
    for (const bool m : matched) {
        if (m && interrupted) ++count;
        if (m) seen_match = true;
        interrupted = !m && seen_match;
    }
    return count;
}

/// The per-object counts and the ratios from the totals.
ClearMotResult Finish(Tally tally, int num_frames, int num_gt) {
    ClearMotResult r = tally.result;
    r.num_frames = num_frames;
    r.num_gt = num_gt;
    r.num_objects = static_cast<int>(tally.history.size());
    for (const auto& [id, matched] : tally.history) {
        const auto n = static_cast<std::ptrdiff_t>(matched.size());
        const std::ptrdiff_t hits = std::count(matched.begin(), matched.end(), true);
        if (5 * hits >= 4 * n) {
            ++r.mostly_tracked;
        } else if (5 * hits <= n) {
            ++r.mostly_lost;
        } else {
            ++r.partially_tracked;
        }
        r.num_fragmentations += Fragmentations(matched);
    }
    if (r.num_matches > 0) r.motp = r.total_cost / r.num_matches;
    if (num_gt > 0) {
        const double gt_count = num_gt;
        r.fn_rate = r.num_misses / gt_count;
        r.fp_rate = r.num_false_positives / gt_count;
        r.mismatch_rate = r.num_switches / gt_count;
        r.mota = 1.0 - (r.num_misses + r.num_false_positives + r.num_switches) / gt_count;
    }
    return r;
}

/// The CLEAR MOT loop over frames in increasing order (docs/evaluation.md).
ClearMotResult Evaluate(const std::vector<Frame>& frames, int num_gt) {
    Memory memory;
    Tally tally;
    for (const Frame& f : frames) {
        std::vector<int> match = KeepCorrespondences(f, memory);
        AssignRest(f, match);
        CountFrame(f, match, memory, tally);
    }
    return Finish(std::move(tally), static_cast<int>(frames.size()), num_gt);
}

/// Shortest text that reads back as the same double.
std::string Number(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
}

}  // namespace

std::string Validate(const ClearMotConfig& config) {
    if (!(std::isfinite(config.max_distance_m) && config.max_distance_m > 0.0))
        return "max_distance_m must be a positive, finite distance [m], got " +
               Number(config.max_distance_m);
    if (!(config.min_iou > 0.0 && config.min_iou <= 1.0))
        return "min_iou must lie in (0, 1], got " + Number(config.min_iou);
    return "";
}

double Iou(const MotBox& a, const MotBox& b) {
    const double iw = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x);
    const double ih = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
    const double inter = std::max(iw, 0.0) * std::max(ih, 0.0);
    const double uni = a.w * a.h + b.w * b.h - inter;
    return uni > 0.0 ? inter / uni : 0.0;
}

std::vector<int> SolveAssignment(const Matrix& cost) {
    if (cost.empty() || cost[0].empty()) return std::vector<int>(cost.size(), -1);
    if (cost.size() <= cost[0].size()) return SolveWide(cost);
    Matrix transposed(cost[0].size(), std::vector<double>(cost.size()));
    for (size_t i = 0; i < cost.size(); ++i)
        for (size_t j = 0; j < cost[0].size(); ++j) transposed[j][i] = cost[i][j];
    const std::vector<int> row_of_col = SolveWide(transposed);
    std::vector<int> col_of_row(cost.size(), -1);
    for (size_t j = 0; j < row_of_col.size(); ++j)
        col_of_row[static_cast<size_t>(row_of_col[j])] = static_cast<int>(j);
    return col_of_row;
}

ClearMotResult EvaluateGroundPlane(const std::vector<MotPoint>& gt,
                                   const std::vector<MotPoint>& hyp, const ClearMotConfig& config) {
    const double gate = config.max_distance_m * (1.0 + kThresholdSlack);
    const auto cost = [gate](const MotPoint& o, const MotPoint& h) -> std::optional<double> {
        const double d = std::hypot(o.x - h.x, o.y - h.y);
        return d <= gate ? std::optional<double>(d) : std::nullopt;
    };
    return Evaluate(BuildFrames(gt, hyp, cost), static_cast<int>(gt.size()));
}

ClearMotResult EvaluateBoxes(const std::vector<MotBox>& gt, const std::vector<MotBox>& hyp,
                             const ClearMotConfig& config) {
    const double gate = config.min_iou * (1.0 - kThresholdSlack);
    const auto cost = [gate](const MotBox& o, const MotBox& h) -> std::optional<double> {
        const double iou = Iou(o, h);
        return iou >= gate ? std::optional<double>(std::max(1.0 - iou, 0.0)) : std::nullopt;
    };
    return Evaluate(BuildFrames(gt, hyp, cost), static_cast<int>(gt.size()));
}

}  // namespace dynobs
