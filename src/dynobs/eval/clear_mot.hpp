#pragma once
/// CLEAR MOT tracking metrics (Bernardin & Stiefelhagen, "Evaluating Multiple Object Tracking
/// Performance: The CLEAR MOT Metrics", 2008) on the ground plane or on 2-D image boxes.
/// Pure functions; the rules and the undefined cases are in docs/evaluation.md.
#include <optional>
#include <string>
#include <vector>

namespace dynobs {

/// One ground-truth object or hypothesis on the ground plane in one frame [m].
struct MotPoint {
    int frame{0}, id{0};
    double x{0.0}, y{0.0};
};

/// One ground-truth object or hypothesis as an image box (x, y = top-left corner) [px].
struct MotBox {
    int frame{0}, id{0};
    double x{0.0}, y{0.0}, w{0.0}, h{0.0};
};

/// A matched (ground truth, hypothesis) pair of one frame, switches included.
struct MotMatch {
    int frame{0}, gt_id{0}, hyp_id{0};
};

struct ClearMotConfig {
    /// Ground-plane mode: a pair matches when its Euclidean distance is <= this [m].
    double max_distance_m{0.4};
    /// Box mode: a pair matches when its intersection over union is >= this (0, 1].
    double min_iou{0.5};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const ClearMotConfig& config);

/// Counts over the whole sequence. Ratios are nullopt where their denominator is zero.
struct ClearMotResult {
    int num_frames{0};              ///< distinct frames in ground truth and hypotheses together
    int num_objects{0};             ///< distinct ground-truth ids
    int num_gt{0};                  ///< ground-truth positions (rows), the MOTA denominator
    int num_matches{0};             ///< matched pairs, switches included
    int num_misses{0};              ///< unmatched ground-truth positions
    int num_false_positives{0};     ///< unmatched hypotheses
    int num_switches{0};            ///< matches whose hypothesis differs from the last-known one
    int mostly_tracked{0};          ///< objects matched in >= 80 % of their frames
    int partially_tracked{0};       ///< objects that are neither mostly tracked nor mostly lost
    int mostly_lost{0};             ///< objects matched in <= 20 % of their frames
    int num_fragmentations{0};      ///< matched -> unmatched -> matched again, over all objects
    double total_cost{0.0};         ///< summed distance [m] or summed (1 - IoU) of the matches
    std::optional<double> mota;     ///< 1 - (misses + FP + switches) / num_gt
    std::optional<double> motp;     ///< total_cost / num_matches
    std::optional<double> fn_rate;  ///< num_misses / num_gt
    std::optional<double> fp_rate;  ///< num_false_positives / num_gt
    std::optional<double> mismatch_rate;  ///< num_switches / num_gt
    std::vector<MotMatch> matches;  ///< every matched pair, in frame order (num_matches of them)
};

/// CLEAR MOT with centre distances. Ids must be unique within a frame (the CSV reader checks)
/// and Validate(config) empty; only config.max_distance_m is used.
ClearMotResult EvaluateGroundPlane(const std::vector<MotPoint>& gt,
                                   const std::vector<MotPoint>& hyp, const ClearMotConfig& config);

/// CLEAR MOT with image boxes (w, h > 0): a match needs IoU >= config.min_iou, and MOTP is
/// the mean (1 - IoU). Same preconditions as EvaluateGroundPlane.
ClearMotResult EvaluateBoxes(const std::vector<MotBox>& gt, const std::vector<MotBox>& hyp,
                             const ClearMotConfig& config);

/// Intersection over union of two boxes; 0 when the union has no area.
double Iou(const MotBox& a, const MotBox& b);

/// Minimum-cost assignment (Kuhn-Munkres with potentials, O(n^2 m)) of a rows x cols matrix of
/// finite costs: min(rows, cols) pairs, each row and column at most once. Returns the column of
/// each row, or -1 for the rows left over when rows > cols.
std::vector<int> SolveAssignment(const std::vector<std::vector<double>>& cost);

}  // namespace dynobs
