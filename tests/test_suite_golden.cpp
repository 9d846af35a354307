/// Refactors change no output (issue 11): the whole scenario suite, rendered, run with the
/// simulated detector on and off and scored by `dynobs bench`, gives the results.json committed
/// in tests/golden/, byte for byte apart from the timing fields. A change that means to change
/// the results updates the golden file with scripts/update-golden.sh, in its own commit, and
/// says why.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;
using test::RunCli;

/// results.json without the fields that time the run (throughput, latency and the module
/// times vary by machine and load).
std::string WithoutTimings(const std::string& json) {
    static const std::regex kTimingObject(R"re(, "timing_ms": \{[^}]*\})re");
    static const std::regex kTiming(R"re(, "(hz|median_latency_ms)": [^,}\]]*)re");
    return std::regex_replace(std::regex_replace(json, kTimingObject, ""), kTiming, "");
}

/// The first line where a and b differ, for the failure message.
std::string FirstDifference(const std::string& a, const std::string& b) {
    std::istringstream sa(a), sb(b);
    std::string la, lb;
    for (int line = 1;; ++line) {
        const bool more_a = static_cast<bool>(std::getline(sa, la));
        const bool more_b = static_cast<bool>(std::getline(sb, lb));
        if (!more_a && !more_b) return "none";
        if (la != lb || more_a != more_b)
            return "line " + std::to_string(line) + ":\n  golden: " + la + "\n  now:    " + lb;
    }
}

TEST(SuiteGolden, ResultsMatchTheCommittedGoldenApartFromTimings) {
    const test::TempDir dir("golden");
    const fs::path root = dir.path;
    const test::CliResult r =
        RunCli("bench " DYNOBS_SOURCE_DIR "/scenarios --out " + (root / "report").string() +
               " --data " + (root / "data").string() + " --detector both");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string golden =
        WithoutTimings(ReadFile(DYNOBS_SOURCE_DIR "/tests/golden/results.json"));
    const std::string now = WithoutTimings(ReadFile(root / "report" / "results.json"));
    ASSERT_FALSE(golden.empty()) << "tests/golden/results.json is missing";
    EXPECT_EQ(golden, now) << "first difference at " << FirstDifference(golden, now)
                           << "\n(scripts/update-golden.sh writes a new golden file)";
}

}  // namespace
}  // namespace dynobs
