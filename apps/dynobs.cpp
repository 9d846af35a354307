/// dynobs: dynamic obstacle detection and tracking from a stereo camera and its pose.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "args.hpp"
#include "bench_command.hpp"
#include "command_specs.hpp"
#include "front_end.hpp"
#include "commands.hpp"
#include "detect_command.hpp"
#include "dynobs/core/config_error.hpp"
#include "dynobs/io/errors.hpp"
#include "eval_commands.hpp"
#include "eval_run_commands.hpp"
#include "fault_command.hpp"
#include "sim_command.hpp"

namespace {

using namespace dynobs::cli;

/// A subcommand: its usage (the one list of its options) and what runs it.
struct Command {
    const CommandSpec& (*spec)();
    int (*run)(int, char**);
};

const Command kCommands[] = {{RunSpec, RunCommand},
                             {DemoSpec, DemoCommand},
                             {SimSpec, SimCommand},
                             {ConfigSpec, ConfigCommand},
                             {EvalMotSpec, EvalMotCommand},
                             {EvalRunSpec, EvalRunCommand},
                             {EvalDisparitySpec, EvalDisparityCommand},
                             {EvalOdometrySpec, EvalOdometryCommand},
                             {DetectSpec, DetectCommand},
                             {BenchSpec, BenchCommand},
                             {FaultSpec, FaultCommand}};

/// The program's usage: each command's synopsis and summary, from its CommandSpec.
std::string Usage() {
    std::string text = "usage: dynobs <command> [options]\n\ncommands:\n";
    for (const Command& c : kCommands) {
        std::string summary = c.spec().summary;
        for (size_t at = summary.find('\n'); at != std::string::npos;
             at = summary.find('\n', at + 1))
            summary.replace(at, 1, "\n      ");
        const std::string synopsis = Synopsis(c.spec()).substr(std::strlen("dynobs "));
        text += "  " + synopsis + "\n      " + summary + "\n";
    }
    return text +
           "\n`dynobs <command> --help` lists a command's options and their defaults.\n\n"
           "output folders: dynobs writes only into a new or empty folder or one it wrote before\n"
           "(it holds a .dynobs marker) and refuses any other; --force moves such a folder aside\n"
           "to DIR.old-<time> (nothing is deleted). A folder in use by another dynobs run is\n"
           "refused too. run and demo stop on SIGINT or SIGTERM after the current frame, with the\n"
           "summary written.\n\n"
           "exit codes: 0 ok, 1 bad input (the message names the file or field), 2 bad usage,\n"
           "            128 + N stopped by signal N (130: SIGINT)\n";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::fputs(Usage().c_str(), argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const char* command = argv[1];
    SetUpMallocForFrames();
    try {
        for (const Command& c : kCommands)
            if (c.spec().name == command) return c.run(argc, argv);
        std::fprintf(stderr, "dynobs: unknown command '%s'\n\n%s", command, Usage().c_str());
        return 2;
    } catch (const HelpRequest& help) {
        std::fputs(help.what(), stdout);
        return 0;
    } catch (const UsageError& e) {
        std::fprintf(stderr, "dynobs %s: %s\n", command, e.what());
        return 2;
    } catch (const dynobs::InputError& e) {
        std::fprintf(stderr, "dynobs %s: error: %s\n", command, e.what());
        return 1;
    } catch (const dynobs::ConfigError& e) {  // a config a module refused (names the key)
        std::fprintf(stderr, "dynobs %s: error: config: %s\n", command, e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dynobs %s: unexpected error: %s\n", command, e.what());
        return 1;
    }
}
