/// Stands in for test_pcl_baseline.cpp where CMake found no PCL 1.13: the comparison of the
/// PCL baseline with the dynobs core is reported as skipped rather than silently absent.
#include <gtest/gtest.h>

TEST(PclBaseline, NotBuiltWithoutPcl) {
    GTEST_SKIP() << "PCL baseline not built: PCL 1.13 (Debian libpcl-dev) was not found by "
                    "CMake, so dynobs_pcl_baseline and its comparison tests are missing. "
                    "Install it (scripts/install-deps.sh) and re-run cmake.";
}
