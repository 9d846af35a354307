#pragma once
/// The usage of every subcommand: its operands, summary and options with their defaults. Each
/// list is the one definition of its command's options: Parse reads it, --help prints it, and
/// the program's own usage lists the commands from it.
#include "args.hpp"

namespace dynobs::cli {

/// The default --out of `dynobs run` and `dynobs demo`.
inline constexpr const char* kRunDefaultOut = "out/run";
inline constexpr const char* kDemoDefaultOut = "out/demo";

const CommandSpec& RunSpec();
const CommandSpec& DemoSpec();
const CommandSpec& ConfigSpec();
const CommandSpec& EvalMotSpec();
const CommandSpec& EvalRunSpec();
const CommandSpec& EvalDisparitySpec();
const CommandSpec& EvalOdometrySpec();
const CommandSpec& DetectSpec();
const CommandSpec& SimSpec();
const CommandSpec& BenchSpec();
const CommandSpec& FaultSpec();

}  // namespace dynobs::cli
