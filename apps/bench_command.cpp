#include "bench_command.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>

#include "args.hpp"
#include "command_specs.hpp"
#include "dynobs/config/config_yaml.hpp"
#include "dynobs/io/output_folder.hpp"
#include "dynobs/report/suite_bench.hpp"
#include "dynobs/report/suite_markdown.hpp"
#include "dynobs/report/suite_timing.hpp"
#include "dynobs/sim_io/scenario_suite.hpp"
#include "front_end.hpp"

#ifdef DYNOBS_HAVE_PCL
#include "dynobs/baseline/core_comparison.hpp"
#endif

namespace dynobs::cli {
namespace {

namespace fs = std::filesystem;

std::string CommandLine(int argc, char** argv) {
    std::string s = "dynobs";
    for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
    return s;
}

/// The variants of --detector on, off, both or config (the simulated detector as configured),
/// each on the dataset's poses and, for --odometry stereo, on the stereo odometry beside it.
std::vector<BenchVariant> Variants(const std::string& detector, const std::string& odometry) {
    std::vector<BenchVariant> variants;
    if (detector == "config") variants.push_back({"as configured", std::nullopt, ""});
    if (detector == "on" || detector == "both") variants.push_back({"detector on", true, ""});
    if (detector == "off" || detector == "both") variants.push_back({"detector off", false, ""});
    if (variants.empty())
        throw UsageError("--detector expects on, off, both or config, got '" + detector + "'");
    if (odometry != "external" && odometry != "stereo")
        throw UsageError("--odometry expects external or stereo, got '" + odometry + "'");
    if (odometry == "stereo") {
        std::vector<BenchVariant> both;
        for (const BenchVariant& v : variants) {
            both.push_back({v.label + ", true poses", v.detector, "external"});
            both.push_back({v.label + ", stereo odometry", v.detector, "stereo"});
        }
        variants = both;
    }
    return variants;
}

/// The PCL core beside ours where the program was built with PCL.
CoreComparer CoreComparerOrNone() {
#ifdef DYNOBS_HAVE_PCL
    return baseline::CompareCores;
#else
    return {};
#endif
}

/// `--timing`'s summary: timing.json on stdout with --json, else the paper's Table I layout.
int PrintTiming(const SuiteTiming& s, const std::vector<TimingJob>& jobs, const std::string& path,
                bool json) {
    if (json) {
        std::fputs(s.json.c_str(), stdout);
        return 0;
    }
    const PipelineConfig& config = jobs.front().config;
    std::printf("%zu frames of %zu scenarios, detector %s, %d threads, matcher %s\n", s.num_frames,
                jobs.size(), config.detect_people ? "on" : "off", config.num_threads,
                config.stereo.matcher.c_str());
    std::fputs(PaperTimingTable(s.timing).c_str(), stdout);
    std::printf("throughput %.1f frames/s, median latency %.1f ms, CPU %.1f ms per frame -> %s\n",
                s.throughput_hz, s.latency_ms, s.cpu_ms_per_frame, path.c_str());
    const CoreComparison& c = s.cores;
    if (c.num_frames > 0) {
        const double ours = Median(c.dynobs_ms), pcl = Median(c.other_ms);
        std::printf(
            "core (filter, DBSCAN, votes) on %d frames: dynobs %.2f ms, PCL %.2f ms, "
            "ratio %.1f; identical outputs on %d of %d frames\n",
            c.num_frames, ours, pcl, pcl / ours, c.num_identical, c.num_frames);
    } else {
        std::printf("PCL baseline not built (libpcl-dev missing): no PCL comparison\n");
    }
    return 0;
}

}  // namespace

int BenchCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, BenchSpec());
    args.RequirePositional(1, "one SUITE_DIR folder of scenarios");
    if (!args.options.count("out")) throw UsageError("needs --out DIR");
    const fs::path out = args.options.at("out");
    const fs::path data = args.Get("data", (out / "data").string());
    SuiteBenchOptions o;
    const std::string odometry = args.Get("odometry", "external");
    o.variants = Variants(args.Get("detector", args.Has("timing") ? "off" : "both"),
                          args.Has("timing") ? "external" : odometry);
    o.base = args.options.count("config") ? LoadConfig(args.options.at("config"))
                                          : PipelineConfig{};
    // --timing times one variant: the odometry the flag names.
    if (args.Has("timing") && args.options.count("odometry")) o.base.odometry.source = odometry;
    o.max_frames = args.GetInt("max-frames", 1 << 30, 1);
    o.share_stereo = args.Has("share-stereo");
    o.out_dir = out.string();
    o.command = CommandLine(argc, argv);
    UseProcessThreads(o.base);
    const std::vector<std::string> scenarios = ScenarioFiles(args.positional[0]);
    const OutputFolder out_folder(out.string(), {"dynobs bench", args.Has("force"), {}});
    ReportMovedAside(out_folder, "dynobs bench");
    for (const std::string& file : scenarios) {
        o.datasets.push_back((data / fs::path(file).stem()).string());
        EnsureRendered(file, o.datasets.back(), args.Has("force"));
    }
    if (args.Has("timing")) {
        if (o.variants.size() != 1)
            throw UsageError("--timing takes --detector on, off or config");
        std::vector<TimingJob> jobs;
        for (const std::string& dataset : o.datasets)
            jobs.push_back({fs::path(dataset).filename().string(), dataset,
                            VariantConfig(o.base, o.variants[0].detector, dataset)});
        return PrintTiming(TimeSuite(jobs, o.max_frames, o.out_dir, CoreComparerOrNone()), jobs,
                           (out / "timing.json").string(), args.Has("json"));
    }
    const std::vector<SuiteVariant> report = RunSuiteBench(o);
    if (args.Has("json")) {
        std::fputs(SuiteResultsJson(report).c_str(), stdout);
    } else {
        for (const SuiteVariant& v : report)
            std::printf("%s: %s\n", v.label.c_str(), SuiteTotalLine(SuiteTotalOf(v.scenarios)).c_str());
        std::printf("report: %s\n", (out / "RESULTS.md").c_str());
    }
    return 0;
}

}  // namespace dynobs::cli
