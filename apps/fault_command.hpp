#pragma once

namespace dynobs::cli {

/// `dynobs fault DATASET KIND --out DIR`: a clean dataset rewritten with one fault.
int FaultCommand(int argc, char** argv);

}  // namespace dynobs::cli
