#pragma once
/// The scored suite of `dynobs bench SUITE_DIR --out DIR` (docs/evaluation.md): the pipeline on
/// every rendered scenario in each variant (the simulated detector on, off or as configured),
/// each run scored against its ground truth, the first variant's runs plotted (Fig. 7), and the
/// suite report written.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs/report/suite_report.hpp"

namespace dynobs {

/// One configuration of the suite, e.g. {"detector on", true}.
struct BenchVariant {
    std::string label;
    std::optional<bool> detector;  ///< the simulated detector on / off; nullopt: as configured
    /// odometry.source for the variant ("external": the dataset's poses, "stereo"); empty: as
    /// configured.
    std::string odometry;
};

/// What RunSuiteBench runs and where it writes.
struct SuiteBenchOptions {
    std::vector<std::string> datasets;  ///< rendered scenarios, each named by its folder's name
    std::vector<BenchVariant> variants;
    PipelineConfig base;
    /// gets plots/, RESULTS.md and results.json; must exist, held by the caller (OutputFolder)
    std::string out_dir;
    int max_frames{1 << 30};      ///< per scenario
    /// Each scenario's disparity maps computed by its first variant and reused by the others
    /// (the variants share the stereo config, so their results are the same; their Hz and
    /// timings then leave the stereo out).
    bool share_stereo{false};
    std::string command;          ///< the command line, for the report's header
};

/// `config` with the simulated detector (DATASET_DIR/detections.csv, the file backend) on or
/// off, or unchanged for nullopt. InputError when it is on and the dataset has no detections.
PipelineConfig VariantConfig(PipelineConfig config, std::optional<bool> detector,
                             const std::string& dataset_dir);

/// A disparity source that computes each stereo pair once: a pair seen before (the same
/// left and right image bytes) gets the disparity of its first computation. Shared by the
/// variants of one scenario (SuiteBenchOptions::share_stereo); not thread-safe.
class SharedDisparity final : public DisparitySource {
public:
    /// `memo` is shared with the other variants' sources; `source` computes what it lacks.
    SharedDisparity(std::shared_ptr<std::unordered_map<std::uint64_t, DisparityImage>> memo,
                    std::unique_ptr<DisparitySource> source);
    DisparityImage Compute(const cv::Mat& left, const cv::Mat& right) override;
    PinholeCamera CameraAt(const PinholeCamera& camera) const override;
    int num_computed() const { return num_computed_; }

private:
    std::shared_ptr<std::unordered_map<std::uint64_t, DisparityImage>> memo_;
    std::unique_ptr<DisparitySource> source_;
    int num_computed_{0};
};

/// Runs every dataset in every variant into DATASET/run_detector_{on,off} (or
/// run_as_configured; a suffix _stereo_odometry for the stereo odometry's variants; classified
/// clouds every 10 frames, no pictures or grids), scores each run (EvaluateRunFolder, and the
/// estimated poses against the true ones when the run estimated them), writes OUT_DIR/plots/NAME.png of the first variant, RESULTS.md and
/// results.json. Returns the variants' results, as the report has them.
std::vector<SuiteVariant> RunSuiteBench(const SuiteBenchOptions& options);

}  // namespace dynobs
