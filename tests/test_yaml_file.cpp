/// io/yaml_file: the one YAML loader of calib.yaml, config files and scenarios.
#include <gtest/gtest.h>

#include <string>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/input_limits.hpp"
#include "dynobs/io/yaml_file.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

/// The InputError message of ParseYaml(text, "f.yaml"), or "" when it parses.
std::string ErrorOf(const std::string& text) {
    try {
        ParseYaml(text, "f.yaml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(YamlFile, DuplicateKeyNamesFileKeyAndBothLines) {
    EXPECT_EQ(ErrorOf("fx: 500\nfy: 500\nfx: 400\n"),
              "f.yaml:3: duplicate key 'fx' (first at line 1)");
    EXPECT_EQ(ErrorOf("stereo:\n  block_size: 5\n  block_size: 7\n"),
              "f.yaml:3: duplicate key 'stereo.block_size' (first at line 2)");
    EXPECT_EQ(ErrorOf("agents:\n  - {path: 1, path: 2}\n"),
              "f.yaml:2: duplicate key 'agents[0].path' (first at line 2)");
}

TEST(YamlFile, EqualKeysInDifferentMapsAreNotDuplicates) {
    EXPECT_EQ(ErrorOf("a: {x: 1}\nb: {x: 2}\nc: [{x: 1}, {x: 2}]\n"), "");
}

TEST(YamlFile, SyntaxErrorNamesFileLineAndColumn) {
    EXPECT_EQ(ErrorOf("a: [1, 2\n").rfind("f.yaml:", 0), 0u);
    EXPECT_NE(ErrorOf("a: [1, 2\n").find(": YAML syntax error: "), std::string::npos);
}

TEST(YamlFile, AliasBombIsRefusedQuicklyNamingTheFile) {
    // Nine levels of ten aliases: 10^9 nodes from a few hundred bytes (the hostile-input sweep).
    std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int level = 1; level <= 9; ++level) {
        const std::string below = "*a" + std::to_string(level - 1);
        text += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
        for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + below;
        text += "]\n";
    }
    const std::string error = ErrorOf(text);
    EXPECT_NE(error.find("f.yaml:"), std::string::npos) << error;
    EXPECT_NE(error.find("alias"), std::string::npos) << error;
}

TEST(YamlFile, AnAnchorUsedAFewTimesIsFine) {
    EXPECT_EQ(ErrorOf("p: &p {a: 1, b: [1, 2]}\nq: *p\nr: *p\n"), "");
}

TEST(YamlFile, TextOverTheCapIsRefusedBeforeParsing) {
    const std::string list = "[" + std::string(kMaxYamlBytes, '1') + "]";
    EXPECT_EQ(ErrorOf(list).rfind("f.yaml: " + std::to_string(list.size()) + " bytes", 0), 0u)
        << ErrorOf(list);
    EXPECT_NE(ErrorOf(list).find("more than the 1048576 bytes (1.0 MiB)"), std::string::npos);
}

TEST(YamlFile, FileOverTheCapIsRefusedNamingFileAndSizes) {
    const test::TempDir dir("yaml_file");
    const std::string big = dir.Write("big.yaml", "a: [" + std::string(2 << 20, '1') + "]\n");
    try {
        LoadYamlFile(big);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  big + ": 2097158 bytes (2.0 MiB) is more than the 1048576 bytes (1.0 MiB) " +
                      "this file may have");
    }
    EXPECT_EQ(LoadYamlFile(dir.Write("ok.yaml", "a: 1\n"))["a"].as<int>(), 1);
    EXPECT_THROW(LoadYamlFile(dir.dir() + "/missing.yaml"), InputError);
    EXPECT_THROW(LoadYamlFile(dir.dir()), InputError);
}

}  // namespace
}  // namespace dynobs
