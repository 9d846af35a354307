/// The CLI's parser (apps/args.hpp): options by each command's spec, switches, and options whose
/// value may be left out ("[PORT]": `--foxglove` or `--foxglove 9000`).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "args.hpp"

namespace dynobs::cli {
namespace {

const CommandSpec kSpec{"run",
                        "DATASET",
                        "test",
                        {{"out", "DIR", "output"},
                         {"force", "", "a switch"},
                         {"foxglove", "[PORT]", "an optional value"}}};

Args ParseWords(std::vector<std::string> words) {
    std::vector<char*> argv{const_cast<char*>("dynobs"), const_cast<char*>("run")};
    for (std::string& w : words) argv.push_back(w.data());
    return Parse(static_cast<int>(argv.size()), argv.data(), 2, kSpec);
}

TEST(CliArgs, AnOptionalValueIsTakenWhenTheNextArgumentIsAWholeNumber) {
    const Args a = ParseWords({"data", "--foxglove", "9000", "--force"});
    EXPECT_EQ(a.options.at("foxglove"), "9000");
    EXPECT_FALSE(a.Has("foxglove"));
    EXPECT_TRUE(a.Has("force"));
    EXPECT_EQ(a.positional, std::vector<std::string>{"data"});
}

TEST(CliArgs, AnOptionalValueLeftOutMakesASwitchAndKeepsTheNextArgument) {
    for (const std::vector<std::string>& words :
         {std::vector<std::string>{"--foxglove", "data"},
          std::vector<std::string>{"data", "--foxglove"},
          std::vector<std::string>{"--foxglove", "--out", "o", "data"},
          std::vector<std::string>{"--foxglove", "-3", "data"}}) {
        const Args a = ParseWords(words);
        EXPECT_TRUE(a.Has("foxglove"));
        EXPECT_EQ(a.options.count("foxglove"), 0u);
        EXPECT_EQ(a.positional.back(), "data");
    }
}

TEST(CliArgs, ARequiredValueAndAnUnknownOptionAreUsageErrors) {
    EXPECT_THROW(ParseWords({"data", "--out"}), UsageError);
    EXPECT_THROW(ParseWords({"data", "--fox"}), UsageError);
    EXPECT_THROW(ParseWords({"--help"}), HelpRequest);
}

}  // namespace
}  // namespace dynobs::cli
