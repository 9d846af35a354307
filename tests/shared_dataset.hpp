#pragma once
/// The dataset folders that several CLI test processes read (test_data.hpp): ctest renders
/// each once; run without ctest, a test binary renders its own.
#include <filesystem>
#include <string>

#include "dynobs/sim_io/sim_writer.hpp"
#include "test_data.hpp"

namespace dynobs::test {

/// The folder of the shared dataset `name` (a kDataset entry of SharedDataNamed): its shared
/// copy when that is current, else `own` after rendering the dataset there. The shared copy is
/// read only (TestData.Unchanged checks it): a test that changes a dataset changes a copy.
inline std::filesystem::path DatasetFolder(const std::string& name,
                                           const std::filesystem::path& own) {
    if (const auto copy = CurrentSharedCopy(name)) return *copy;
    WriteSimulation(SharedDataNamed(name).sim, own.string());
    return own;
}

}  // namespace dynobs::test
