/// Numbers and strings as the writers' text (src/dynobs/io/number_text.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "dynobs/io/number_text.hpp"

namespace dynobs {
namespace {

TEST(NumberText, ShortestTextReadsBackAsTheSameDouble) {
    EXPECT_EQ(ShortestText(0.1), "0.1");
    EXPECT_EQ(ShortestText(3.0), "3");
    for (const double v : {1.0 / 3.0, 1e-7, -2.5e300, 123456.789})
        EXPECT_EQ(std::stod(ShortestText(v)), v) << v;
}

TEST(NumberText, JsonNumberIsNullForUndefinedAndNonFiniteValues) {
    EXPECT_EQ(JsonNumber(0.25), "0.25");
    EXPECT_EQ(JsonNumber(std::nullopt), "null");
    EXPECT_EQ(JsonNumber(std::numeric_limits<double>::quiet_NaN()), "null");
    EXPECT_EQ(JsonNumber(-std::numeric_limits<double>::infinity()), "null");
}

TEST(NumberText, JsonStringEscapesQuotesBackslashesAndControlCharactersOnly) {
    EXPECT_EQ(JsonString(""), "\"\"");
    EXPECT_EQ(JsonString("a \"b\" \\ c"), "\"a \\\"b\\\" \\\\ c\"");
    EXPECT_EQ(JsonString(std::string("t\tn\nz") + '\0'), "\"t\\u0009n\\u000az\\u0000\"");
    EXPECT_EQ(JsonString("Zürich / 東京"), "\"Zürich / 東京\"");  // UTF-8 as it is
}

}  // namespace
}  // namespace dynobs
