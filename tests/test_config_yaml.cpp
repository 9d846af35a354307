#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "dynobs/config/config_yaml.hpp"
#include "dynobs/io/errors.hpp"

namespace dynobs {
namespace {

/// Converts to anything: T{AnyField{}, ...} compiles for up to as many AnyFields as T has fields.
struct AnyField {
    template <typename T>
    operator T() const;  // declared only: used in unevaluated contexts
};

template <typename T, typename... A>
constexpr auto BraceConstructible(int) -> decltype(T{std::declval<A>()...}, true) {
    return true;
}
template <typename T, typename... A>
constexpr bool BraceConstructible(...) {
    return false;
}
template <typename T, size_t... I>
constexpr bool ConstructibleFrom(std::index_sequence<I...>) {
    return BraceConstructible<T, decltype((void)I, AnyField{})...>(0);
}
/// The number of fields of an aggregate (a new config field changes it).
template <typename T, size_t N = 0>
constexpr size_t CountFields() {
    if constexpr (ConstructibleFrom<T>(std::make_index_sequence<N + 1>{}))
        return CountFields<T, N + 1>();
    else
        return N;
}

/// Field by field through the key table, which TableMapsEachFieldOfEachSectionExactlyOnce proves
/// covers every field exactly once.
void ExpectSameConfig(const PipelineConfig& a, const PipelineConfig& b) {
    PipelineConfig x = a, y = b;
    for (const ConfigKey& key : ConfigKeys())
        std::visit([&](auto field) { EXPECT_EQ(field(x), field(y)) << key.Path(); }, key.field);
}

/// The message of the InputError thrown by loading `yaml` (fails the test when none is thrown).
std::string LoadError(const std::string& yaml, const std::string& name = "test.yaml") {
    try {
        LoadConfigFromString(yaml, name);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError for:\n" << yaml;
    return "";
}

#define EXPECT_CONTAINS(text, part)                            \
    EXPECT_NE(std::string(text).find(part), std::string::npos) \
        << "'" << (text) << "' lacks " << (part)

/// Where a key's field lives in PipelineConfig, as byte offsets of each section's sub-struct.
template <typename S>
std::pair<size_t, size_t> Span(const PipelineConfig& c, const S& section) {
    const size_t begin = static_cast<size_t>(reinterpret_cast<const char*>(&section) -
                                             reinterpret_cast<const char*>(&c));
    return {begin, begin + sizeof(S)};
}

size_t FieldOffset(const ConfigKey& key, PipelineConfig& c) {
    return std::visit(
        [&](auto accessor) {
            return static_cast<size_t>(reinterpret_cast<const char*>(&accessor(c)) -
                                       reinterpret_cast<const char*>(&c));
        },
        key.field);
}

TEST(ConfigYaml, TableMapsEachFieldOfEachSectionExactlyOnce) {
    PipelineConfig c;
    const std::map<std::string, std::pair<size_t, size_t>> spans{
        {"stereo", Span(c, c.stereo)},         {"stereo.sgm", Span(c, c.stereo.sgm)},
        {"filter", Span(c, c.filter)},
        {"clustering", Span(c, c.clustering)}, {"boxes", Span(c, c.boxes)},
        {"tracking", Span(c, c.tracking)},     {"classification", Span(c, c.classification)},
        {"ground_position", Span(c, c.ground_position)},
        {"motion", Span(c, c.motion)},         {"motion.kalman", Span(c, c.motion.kalman)},
        {"cost_grid", Span(c, c.cost_grid)},   {"people_detector", Span(c, c.people_detector)},
        {"box_tracking", Span(c, c.box_tracking)}, {"fusion", Span(c, c.fusion)},
        {"input_health", Span(c, c.input_health)}, {"odometry", Span(c, c.odometry)},
        {"odometry.features", Span(c, c.odometry.features)}};
    std::set<std::string> paths;
    std::set<size_t> offsets;
    std::map<std::string, size_t> keys_per_section;
    for (const ConfigKey& key : ConfigKeys()) {
        EXPECT_TRUE(paths.insert(key.Path()).second) << "duplicate key " << key.Path();
        const size_t offset = FieldOffset(key, c);
        EXPECT_TRUE(offsets.insert(offset).second) << key.Path() << " aliases another key";
        const std::string section = key.section;
        ++keys_per_section[section];
        if (section.empty()) continue;
        ASSERT_TRUE(spans.count(section)) << "unknown section " << section;
        EXPECT_GE(offset, spans.at(section).first) << key.Path();
        EXPECT_LT(offset, spans.at(section).second) << key.Path();
    }
    // Every field of every struct has a key (a nested struct counts as one field).
    EXPECT_EQ(keys_per_section["stereo"] + 1, CountFields<StereoConfig>());
    EXPECT_EQ(keys_per_section["stereo.sgm"], CountFields<SgmConfig>());
    EXPECT_EQ(keys_per_section["filter"], CountFields<FilterConfig>());
    EXPECT_EQ(keys_per_section["clustering"], CountFields<DbscanConfig>());
    EXPECT_EQ(keys_per_section["boxes"], CountFields<BoxRefinementConfig>());
    EXPECT_EQ(keys_per_section["tracking"], CountFields<TrackerConfig>());
    EXPECT_EQ(keys_per_section["ground_position"], CountFields<GroundPositionConfig>());
    EXPECT_EQ(keys_per_section["classification"], CountFields<ClassifierConfig>());
    EXPECT_EQ(keys_per_section["motion"] + 1, CountFields<MotionConfig>());
    EXPECT_EQ(keys_per_section["motion.kalman"], CountFields<KalmanConfig>());
    EXPECT_EQ(keys_per_section["cost_grid"], CountFields<CostGridConfig>());
    EXPECT_EQ(keys_per_section["people_detector"], CountFields<DetectorConfig>());
    EXPECT_EQ(keys_per_section["box_tracking"], CountFields<BoxTrackerConfig>());
    EXPECT_EQ(keys_per_section["fusion"], CountFields<FusionConfig>());
    EXPECT_EQ(keys_per_section["input_health"], CountFields<InputHealthConfig>());
    EXPECT_EQ(keys_per_section["odometry"] + 1, CountFields<OdometryConfig>());
    EXPECT_EQ(keys_per_section["odometry.features"], CountFields<FeatureTrackerConfig>());
    EXPECT_EQ(keys_per_section[""] + 14, CountFields<PipelineConfig>());
}

TEST(ConfigYaml, KeysHaveTypeUnitAndDescription) {
    for (const ConfigKey& key : ConfigKeys()) {
        EXPECT_TRUE(std::string("int double bool string").find(key.TypeName()) !=
                    std::string::npos);
        EXPECT_NE(std::string(key.unit), "") << key.Path();
        EXPECT_GT(std::string(key.description).size(), 5u) << key.Path();
    }
    EXPECT_STREQ(ConfigKeys().front().TypeName(), "int");  // stereo.downsample_factor
}

TEST(ConfigYaml, DefaultPipelineConfigIsValid) {
    EXPECT_EQ(Validate(PipelineConfig{}), "");
    EXPECT_EQ(PipelineConfig{}.num_threads, 2);
    EXPECT_EQ(PipelineConfig{}.clearing_stride, 16);
}

TEST(ConfigYaml, DumpOfDefaultsLoadsBackToTheStructDefaults) {
    const PipelineConfig defaults;
    ExpectSameConfig(LoadConfigFromString(DumpConfig(defaults), "dump.yaml"), defaults);
}

/// Every field changed to another valid value, doubles chosen to need all 17 digits.
PipelineConfig ModifiedConfig() {
    PipelineConfig c;
    c.stereo = {1, 96, 7, 15, 50, 1, false, false, 6000.5, 0.1 + 0.2, 12.75, false, "sgm",
                {"bt", 8, 5, 3, 40}};
    c.filter = {4.25, 0.1 + 0.05, 2.2, 0.04, 12, 0.35};
    c.clustering = {0.17, 7, 25};
    c.boxes = {0.55, 12, 8};
    c.tracking = {0.75};
    c.classification = {0.3, 0.5, 80, 0.7, 0.6, 4, 2, 5000, 2.5, 0.2, 0.75};
    c.motion.kalman = {1e-7, 0.125, 1.5};
    c.motion.max_lost_time_s = 1.25;
    c.motion.min_reassociation_likelihood = 1.0 / 3.0;
    c.cost_grid = {0.1,
                   300,
                   200,
                   -7.5,
                   -3.0e-3,
                   2.0,
                   0.35,
                   0.5,
                   50,
                   30,
                   std::numeric_limits<double>::infinity(),
                   "off"};
    c.people_detector.backend = "hog";
    c.people_detector.model = "models/a \"quoted\" name.cfg";
    c.people_detector.weights = "C:\\weights";
    c.people_detector.confidence_threshold = 0.55;
    c.people_detector.nms_iou = 0.35;
    c.people_detector.input_width = 416;
    c.people_detector.input_height = 256;
    c.people_detector.image_scale = 1.5;
    c.people_detector.person_class = 3;
    c.box_tracking = {0.45, 0.75};
    c.fusion = {2.5, 1.5};
    c.detect_people = true;
    c.num_threads = 4;
    c.clearing_stride = 8;
    return c;
}

TEST(ConfigYaml, DumpOfAModifiedConfigRoundTripsExactly) {
    const PipelineConfig modified = ModifiedConfig();
    ASSERT_EQ(Validate(modified), "");
    const std::string dump = DumpConfig(modified);
    const PipelineConfig loaded = LoadConfigFromString(dump, "dump.yaml");
    ExpectSameConfig(loaded, modified);
    EXPECT_EQ(DumpConfig(loaded), dump);
    EXPECT_CONTAINS(dump, "wls_sigma: 0.30000000000000004");
    EXPECT_CONTAINS(dump, "max_raytrace_range_m: .inf");
    EXPECT_CONTAINS(dump, "model: \"models/a \\\"quoted\\\" name.cfg\"");
}

TEST(ConfigYaml, DumpHasEveryKeyOnceWithItsUnitAndDescription) {
    const std::string dump = DumpConfig(PipelineConfig{});
    for (const ConfigKey& key : ConfigKeys()) {
        const std::string comment = std::string("# [") + key.unit + "] " + key.description;
        size_t count = 0;
        std::istringstream lines(dump);
        for (std::string line; std::getline(lines, line);) {
            if (line.find(comment) == std::string::npos) continue;
            const size_t start = line.find_first_not_of(' ');
            if (line.compare(start, std::string(key.name).size() + 2,
                             key.name + std::string(": ")) == 0)
                ++count;
        }
        EXPECT_EQ(count, 1u) << key.Path();
    }
    // Nested sections are indented under their parent; the top-level keys are not indented.
    EXPECT_CONTAINS(dump, "\nmotion:\n");
    EXPECT_CONTAINS(dump, "\n  kalman:\n    process_noise: 0.05");
    EXPECT_CONTAINS(dump, "\nnum_threads: 2 ");
    EXPECT_CONTAINS(dump, "\nstereo:\n  downsample_factor: 2 ");
}

TEST(ConfigYaml, LoadOverridesOnlyTheKeysPresent) {
    const PipelineConfig c = LoadConfigFromString(
        "clustering:\n  eps_m: 0.2\nmotion:\n  kalman:\n    process_noise: 1\nnum_threads: 4\n",
        "override.yaml");
    PipelineConfig expected;
    expected.clustering.eps_m = 0.2;
    expected.motion.kalman.process_noise = 1.0;  // an integer literal is a valid double
    expected.num_threads = 4;
    ExpectSameConfig(c, expected);
}

TEST(ConfigYaml, EmptyFileAndEmptySectionsKeepTheDefaults) {
    ExpectSameConfig(LoadConfigFromString("", "empty.yaml"), PipelineConfig{});
    ExpectSameConfig(LoadConfigFromString("# only a comment\n", "c.yaml"), PipelineConfig{});
    ExpectSameConfig(
        LoadConfigFromString("stereo:\n  # block_size: 7\nmotion:\n  kalman:\n", "sections.yaml"),
        PipelineConfig{});
}

TEST(ConfigYaml, BoolsAcceptTrueAndFalse) {
    EXPECT_FALSE(LoadConfigFromString("stereo:\n  three_way: false\n", "b.yaml").stereo.three_way);
    EXPECT_TRUE(LoadConfigFromString("stereo:\n  wls_filter: true\n", "b.yaml").stereo.wls_filter);
}

TEST(ConfigYaml, MissingFileIsNamed) {
    try {
        LoadConfig("/nonexistent/dynobs/config.yaml");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_CONTAINS(e.what(), "/nonexistent/dynobs/config.yaml");
    }
}

TEST(ConfigYaml, LoadConfigReadsAFileAndNamesItInErrors) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("dynobs_test_config_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string good = (dir / "good.yaml").string(), bad = (dir / "bad.yaml").string();
    std::ofstream(good) << "filter:\n  max_depth_m: 4.5\n";
    std::ofstream(bad) << "filter:\n  max_depht_m: 4.5\n";
    EXPECT_EQ(LoadConfig(good).filter.max_depth_m, 4.5);
    std::string message, dir_message;
    try {
        LoadConfig(bad);
    } catch (const InputError& e) {
        message = e.what();
    }
    try {
        LoadConfig(dir.string());
    } catch (const InputError& e) {
        dir_message = e.what();
    }
    std::filesystem::remove_all(dir);
    EXPECT_CONTAINS(message, bad + ":2: filter.max_depht_m");
    EXPECT_CONTAINS(message, "did you mean 'filter.max_depth_m'");
    EXPECT_CONTAINS(dir_message, dir.string());
}

TEST(ConfigYaml, SyntaxErrorNamesFileAndLine) {
    const std::string m = LoadError("stereo:\n  block_size: 5\n  num_disparities: [64, 96\n");
    EXPECT_CONTAINS(m, "test.yaml:");
    EXPECT_CONTAINS(m, "YAML syntax error");
    const std::string bad_indent = LoadError("stereo:\n  block_size: 5\n   bad: 1\n");
    EXPECT_CONTAINS(bad_indent, "test.yaml:3:");
}

TEST(ConfigYaml, UnknownSectionSuggestsTheClosest) {
    const std::string m = LoadError("clusterin:\n  eps_m: 0.2\n");
    EXPECT_CONTAINS(m, "test.yaml:1: clusterin: unknown section or key");
    EXPECT_CONTAINS(m, "did you mean 'clustering'?");
}

TEST(ConfigYaml, UnknownKeySuggestsTheClosest) {
    const std::string m = LoadError("stereo:\n  block_size: 5\n  blok_size: 5\n");
    EXPECT_CONTAINS(m, "test.yaml:3: stereo.blok_size: unknown key");
    EXPECT_CONTAINS(m, "did you mean 'stereo.block_size'?");
    EXPECT_CONTAINS(LoadError("motion:\n  kalman:\n    process_nois: 1.0\n"),
                    "did you mean 'motion.kalman.process_noise'?");
}

TEST(ConfigYaml, AHugeUnknownKeyIsQuotedShortAndStillGetsASuggestion) {
    // An explicit 512 kB key: the message once quoted all of it, after 40 s of edit distances.
    const std::string m =
        LoadError("? stereo.block_sizes" + std::string(512 << 10, 'x') + "\n: 1\n");
    EXPECT_LT(m.size(), 400u) << m.size();
    EXPECT_CONTAINS(m, "test.yaml:1: stereo.block_sizesxxx");
    EXPECT_CONTAINS(m, "did you mean 'stereo.block_size'?");
}

TEST(ConfigYaml, KeyInTheWrongSectionSuggestsItsSection) {
    EXPECT_CONTAINS(LoadError("filter:\n  eps_m: 0.2\n"), "did you mean 'clustering.eps_m'?");
    EXPECT_CONTAINS(LoadError("kalman:\n  process_noise: 1.0\n"), "did you mean 'motion.kalman'?");
    EXPECT_CONTAINS(LoadError("stereo:\n  num_threads: 2\n"), "did you mean 'num_threads'?");
}

TEST(ConfigYaml, WrongTypeForADoubleNamesTheKey) {
    for (const char* value : {"\"4.5\"", "'4.5'", "four", "[4.5]", "{a: 1}", "", "~", "0x10", "nan",
                              ".nan", "1e999", "inf", "!!str 4.5", "4.5m"}) {
        const std::string m = LoadError(std::string("filter:\n  max_depth_m: ") + value + "\n");
        EXPECT_CONTAINS(m, "test.yaml:2: filter.max_depth_m: expects a number (double");
    }
    EXPECT_CONTAINS(LoadError("filter:\n  max_depth_m: \"4.5\"\n"), "got the string \"4.5\"");
    EXPECT_CONTAINS(LoadError("filter:\n  max_depth_m: [4.5]\n"), "got a list");
}

TEST(ConfigYaml, WrongTypeForAnIntNamesTheKey) {
    for (const char* value :
         {"2.5", "10.0", "1e3", "ten", "\"10\"", "[10]", "", "99999999999", "true"}) {
        const std::string m = LoadError(std::string("clustering:\n  min_points: ") + value + "\n");
        EXPECT_CONTAINS(m, "test.yaml:2: clustering.min_points: expects an integer (int)");
    }
    EXPECT_CONTAINS(LoadError("num_threads: 1.5\n"),
                    "test.yaml:1: num_threads: expects an integer");
    EXPECT_EQ(LoadConfigFromString("clustering:\n  min_points: +12\n", "t").clustering.min_points,
              12);
}

TEST(ConfigYaml, BoolsAreOnlyTrueOrFalse) {
    for (const char* value : {"yes", "no", "on", "1", "0", "True", "FALSE", "\"true\"", ""}) {
        const std::string m = LoadError(std::string("stereo:\n  three_way: ") + value + "\n");
        EXPECT_CONTAINS(m, "test.yaml:2: stereo.three_way: expects true or false (bool)");
    }
}

TEST(ConfigYaml, StringsTakeAnyScalarButNotAListOrMap) {
    EXPECT_EQ(LoadConfigFromString("people_detector:\n  backend: hog\n", "s.yaml").people_detector.backend,
              "hog");
    EXPECT_EQ(LoadConfigFromString("people_detector:\n  model: \"a b.cfg\"\n", "s.yaml")
                  .people_detector.model,
              "a b.cfg");
    EXPECT_CONTAINS(LoadError("people_detector:\n  model: [a, b]\n"),
                    "people_detector.model: expects a string");
    EXPECT_CONTAINS(LoadError("people_detector:\n  backend: yolo\n"), "people_detector.");
}

TEST(ConfigYaml, RollingTakesOffOnAutoAndNamesTheKeyOtherwise) {
    // off and on are YAML 1.1 booleans: a string key takes them as the words.
    for (const char* value : {"off", "on", "auto"})
        EXPECT_EQ(LoadConfigFromString(std::string("cost_grid:\n  rolling: ") + value + "\n",
                                       "r.yaml")
                      .cost_grid.rolling,
                  value);
    const std::string m = LoadError("cost_grid:\n  rolling: sideways\n", "r.yaml");
    EXPECT_CONTAINS(m, "r.yaml: invalid configuration: cost_grid.rolling must be one of off, on");
    EXPECT_CONTAINS(m, "sideways");
}

TEST(ConfigYaml, SectionsMustBeMapsAndTheFileAMap) {
    EXPECT_CONTAINS(LoadError("stereo: 5\n"), "test.yaml:1: stereo: is a section");
    EXPECT_CONTAINS(LoadError("motion:\n  kalman: [1, 2]\n"), "motion.kalman: is a section");
    EXPECT_CONTAINS(LoadError("- stereo\n- filter\n"), "test.yaml:1: (top level): expects a map");
    EXPECT_CONTAINS(LoadError("just text\n"), "test.yaml:1: (top level): expects a map");
}

TEST(ConfigYaml, DuplicateKeyIsAnError) {
    EXPECT_CONTAINS(LoadError("stereo:\n  block_size: 5\n  block_size: 7\n"),
                    "test.yaml:3: duplicate key 'stereo.block_size' (first at line 2)");
    EXPECT_CONTAINS(LoadError("stereo:\n  block_size: 5\nstereo:\n  num_disparities: 32\n"),
                    "test.yaml:3: duplicate key 'stereo' (first at line 1)");
}

TEST(ConfigYaml, InvalidValueFailsValidateWithTheFileName) {
    const std::string m = LoadError("clustering:\n  eps_m: -0.5\n", "mine.yaml");
    EXPECT_CONTAINS(m, "mine.yaml: invalid configuration: ");
    EXPECT_CONTAINS(m, "eps_m");
    EXPECT_CONTAINS(LoadError("num_threads: 0\n"), "num_threads");
    EXPECT_CONTAINS(LoadError("filter:\n  max_depth_m: .inf\n"), "max_depth_m");
}

TEST(ConfigYaml, ReferenceTableHasOneRowPerKeyWithTheDefault) {
    const std::string table = ConfigReferenceTable();
    EXPECT_CONTAINS(table, "| `clustering.eps_m` | double | 0.15 | m | Neighbourhood radius [m]: ");
    EXPECT_CONTAINS(table, "| `stereo.three_way` | bool | true |");
    EXPECT_CONTAINS(table, "N(c_j \\| c_i, C_i)");  // '|' escaped for Markdown
    EXPECT_EQ(static_cast<size_t>(std::count(table.begin(), table.end(), '\n')),
              ConfigKeys().size() + 2);
}

// The descriptions are the config structs' field comments (cmake/ConfigDocs.cmake), not a copy.
TEST(ConfigYaml, EveryKeyIsDocumentedByItsFieldComment) {
    for (const ConfigKey& key : ConfigKeys()) {
        EXPECT_FALSE(std::string(key.description).empty()) << key.Path();
        EXPECT_FALSE(std::string(key.unit).empty()) << key.Path();
    }
    const auto find = [](const std::string& path) {
        for (const ConfigKey& key : ConfigKeys())
            if (key.Path() == path) return key;
        ADD_FAILURE() << path;
        return ConfigKeys().front();
    };
    // Text and unit as cost_grid.hpp and motion.hpp (a nested section) write them.
    EXPECT_CONTAINS(std::string(find("cost_grid.static_hit_increment").description),
                    "once per frame, not per hit");
    EXPECT_STREQ(find("cost_grid.static_hit_increment").unit, "cost");
    EXPECT_STREQ(find("motion.kalman.process_noise").unit, "m^2/s^3");
    EXPECT_STREQ(find("num_threads").unit, "threads");
    EXPECT_STREQ(find("stereo.wls_lambda").unit, "-");
}

std::filesystem::path ConfigDir() {
    return std::filesystem::path(DYNOBS_SOURCE_DIR) / "config";
}

TEST(ConfigYaml, ReadmeDocumentsEveryKeyWithItsCurrentDefault) {
    std::ifstream in(ConfigDir() / "README.md");
    ASSERT_TRUE(in) << (ConfigDir() / "README.md");
    std::stringstream readme;
    readme << in.rdbuf();
    std::istringstream rows(ConfigReferenceTable());
    for (std::string row; std::getline(rows, row);)
        EXPECT_NE(readme.str().find(row), std::string::npos)
            << "config/README.md lacks (or has an outdated) row:\n"
            << row;
}

TEST(ConfigYaml, DefaultYamlLoadsToTheStructDefaults) {
    ExpectSameConfig(LoadConfig((ConfigDir() / "default.yaml").string()), PipelineConfig{});
}

TEST(ConfigYaml, ShippedDetectorConfigTurnsOnYoloFastest) {
    const PipelineConfig c = LoadConfig((ConfigDir() / "yolo-fastest.yaml").string());
    EXPECT_TRUE(c.detect_people);
    EXPECT_EQ(c.people_detector.backend, "darknet");
    EXPECT_NE(c.people_detector.model.find("yolo-fastest-1.1_body.cfg"), std::string::npos);
    EXPECT_NE(c.people_detector.weights.find("yolo-fastest-1.1_body.weights"), std::string::npos);
}

}  // namespace
}  // namespace dynobs
