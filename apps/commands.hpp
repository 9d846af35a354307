#pragma once
/// The subcommands of the dynobs program; each returns the process exit code.
namespace dynobs::cli {

int RunCommand(int argc, char** argv);     ///< dynobs run DATASET ...
int DemoCommand(int argc, char** argv);    ///< dynobs demo ...
int ConfigCommand(int argc, char** argv);  ///< dynobs config --dump | --reference | --check FILE

}  // namespace dynobs::cli
