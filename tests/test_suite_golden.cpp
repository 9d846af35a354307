/// Refactors change no output (issue 11): every scenario of the suite, rendered, run with the
/// simulated detector on and off and scored by `dynobs bench`, gives the results committed in
/// tests/golden/results.json, byte for byte apart from the timing fields. One test per scenario
/// (the runs are independent: a scenario's results do not depend on the others), so that ctest
/// spreads the suite over the cores and a failure names the scenario that moved. The suite's
/// totals are sums of these (the aggregation is SuiteReport's, tested in test_suite_report). A
/// change that means to change the results updates the golden file with
/// scripts/update-golden.sh, in its own commit, and says why. The test's bench shares each
/// scenario's disparity maps between its two variants (--share-stereo, a fifth less CPU) while
/// update-golden.sh computes them for each: the comparison also shows that sharing moves no
/// result.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;
using test::RunCli;

const fs::path kSuite = fs::path(DYNOBS_SOURCE_DIR) / "scenarios";
const fs::path kGolden = fs::path(DYNOBS_SOURCE_DIR) / "tests" / "golden" / "results.json";

/// The scenario files of the suite (scenarios/*.yaml), by name.
std::vector<std::string> SuiteScenarios() {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(kSuite))
        if (e.is_regular_file() && e.path().extension() == ".yaml")
            names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// results.json without the fields that time the run (throughput, latency and the module
/// times vary by machine and load).
std::string WithoutTimings(const std::string& json) {
    static const std::regex kTimingObject(R"re(, "timing_ms": \{[^}]*\})re");
    static const std::regex kTiming(R"re(, "(hz|median_latency_ms)": [^,}\]]*)re");
    return std::regex_replace(std::regex_replace(json, kTimingObject, ""), kTiming, "");
}

/// The result objects of scenario `name` in a results.json, in file order: the summary list
/// (the first variant's) and then one per variant. results.json writes each scenario's object
/// on a line of its own, followed by "," or "],".
std::vector<std::string> ScenarioObjects(const std::string& json, const std::string& name) {
    std::vector<std::string> objects;
    std::istringstream lines(json);
    const std::string key = "{\"name\": \"" + name + "\",";
    for (std::string line; std::getline(lines, line);) {
        const size_t start = line.find(key);
        if (start == std::string::npos) continue;
        const size_t end = line.find_last_of('}');
        objects.push_back(end == std::string::npos ? line : line.substr(start, end + 1 - start));
    }
    return objects;
}

TEST(SuiteGolden, HoldsEveryScenarioOfTheSuiteInEachVariant) {
    const std::string golden = ReadFile(kGolden);
    ASSERT_FALSE(golden.empty()) << kGolden << " is missing";
    const std::vector<std::string> names = SuiteScenarios();
    ASSERT_FALSE(names.empty()) << "no scenario in " << kSuite;
    for (const std::string& name : names)
        EXPECT_EQ(ScenarioObjects(golden, name).size(), 3u)
            << name << ": the summary and the two variants (detector on, off) in " << kGolden
            << " (scripts/update-golden.sh writes a new golden file)";
    EXPECT_NE(golden.find("\"num_scenarios\": " + std::to_string(names.size()) + ","),
              std::string::npos)
        << "the golden suite's scenario count is not that of " << kSuite;
}

class SuiteGoldenScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(SuiteGoldenScenario, ResultsMatchTheCommittedGoldenApartFromTimings) {
    const std::string& name = GetParam();
    const test::TempDir dir("golden_" + name);
    const fs::path root = dir.path;
    fs::create_directories(root / "suite");
    fs::copy_file(kSuite / (name + ".yaml"), root / "suite" / (name + ".yaml"));
    const test::CliResult r =
        RunCli("bench " + (root / "suite").string() + " --out " + (root / "report").string() +
               " --data " + (root / "data").string() + " --detector both --share-stereo");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::vector<std::string> golden = ScenarioObjects(WithoutTimings(ReadFile(kGolden)), name);
    const std::vector<std::string> now =
        ScenarioObjects(WithoutTimings(ReadFile(root / "report" / "results.json")), name);
    ASSERT_EQ(golden.size(), 3u) << name << " is not in " << kGolden;
    ASSERT_EQ(now.size(), 3u) << ReadFile(root / "report" / "results.json");
    const char* what[] = {"summary (detector on)", "detector on", "detector off"};
    for (size_t i = 0; i < 3; ++i)
        EXPECT_EQ(golden[i], now[i]) << name << ", " << what[i]
                                     << "\n(scripts/update-golden.sh writes a new golden file)";
}

INSTANTIATE_TEST_SUITE_P(SuiteGolden, SuiteGoldenScenario, ::testing::ValuesIn(SuiteScenarios()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             return info.param;
                         });

}  // namespace
}  // namespace dynobs
