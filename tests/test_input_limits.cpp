/// io/input_limits: file size caps and the cut of quoted input in messages.
#include <gtest/gtest.h>

#include <string>

#include "dynobs/io/input_limits.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

TEST(InputLimits, ExcerptKeepsShortTextAndCutsLongTextToEightyCharacters) {
    EXPECT_EQ(Excerpt("1,2,abc"), "1,2,abc");
    EXPECT_EQ(Excerpt(std::string(80, 'x')), std::string(80, 'x'));
    EXPECT_EQ(Excerpt(std::string(20 << 20, 'x')), std::string(80, 'x') + "\u2026");
}

TEST(InputLimits, ExcerptDoesNotCutAUtf8Character) {
    const std::string text = std::string(79, 'x') + "\u00e9" + "tail";  // é spans 79..80
    EXPECT_EQ(Excerpt(text), std::string(79, 'x') + "\u2026");
}

TEST(InputLimits, CheckFileSizeNamesTheFileItsSizeAndTheCap) {
    const test::TempDir dir("input_limits");
    const std::string path = dir.Write("poses.txt", std::string(2000, '0'));
    EXPECT_NO_THROW(CheckFileSize(path, 2000));
    try {
        CheckFileSize(path, 1000);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), path +
                                             ": 2000 bytes (0.0 MiB) is more than the 1000 bytes "
                                             "(0.0 MiB) this file may have");
    }
    EXPECT_NO_THROW(CheckFileSize(dir.dir() + "/missing.txt", 1));  // its reader names that
}

}  // namespace
}  // namespace dynobs
