#pragma once
/// The reference implementations of tools/ros2-reference (Node.js with the packages of its
/// committed lock file) for the tests that check dynobs' ROS 2 files and its Foxglove server
/// against them. Without node or the packages those tests skip, saying why.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace dynobs::test {

/// tools/ros2-reference in the source tree.
inline std::filesystem::path ReferenceTooling() {
    return std::filesystem::path(DYNOBS_SOURCE_DIR) / "tools" / "ros2-reference";
}

/// Why the reference tooling cannot run here; empty when it can.
inline std::string ReferenceToolingMissing() {
    if (std::system("command -v node > /dev/null 2>&1") != 0)
        return "node is not on the PATH (scripts/install-deps.sh installs Debian's nodejs)";
    const std::filesystem::path modules = ReferenceTooling() / "node_modules";
    if (!std::filesystem::exists(modules / "@mcap" / "core"))
        return modules.string() +
               " is absent (`npm ci --prefix tools/ros2-reference --ignore-scripts` installs it)";
    return "";
}

}  // namespace dynobs::test

/// Skips the test, saying why, where the reference tooling cannot run.
#define SKIP_WITHOUT_REFERENCE_TOOLING()                                                 \
    if (const std::string why = ::dynobs::test::ReferenceToolingMissing(); !why.empty()) \
    GTEST_SKIP() << "SKIPPED: the reference check needs Node.js and its packages: " << why
