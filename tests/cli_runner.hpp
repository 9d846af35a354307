#pragma once
/// Runs the dynobs program (DYNOBS_CLI) as a user does, for the CLI tests.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

namespace dynobs::test {

struct CliResult {
    int exit_code{-1};
    std::string output;  ///< stdout and stderr together
};

/// `dynobs ARGUMENTS` through the shell; exit code -1 when it did not exit normally.
inline CliResult RunCli(const std::string& arguments) {
    const std::string command = std::string(DYNOBS_CLI) + " " + arguments + " 2>&1";
    CliResult r;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) return r;
    std::array<char, 4096> buffer{};
    size_t n = 0;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline std::string ReadFile(const std::filesystem::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace dynobs::test
