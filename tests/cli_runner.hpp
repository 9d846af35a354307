#pragma once
/// Runs the dynobs program (DYNOBS_CLI) as a user does, for the CLI tests.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace dynobs::test {

struct CliResult {
    int exit_code{-1};
    std::string output;  ///< stdout and stderr together
};

/// `command` through the shell, stderr with stdout; exit code -1 when it did not exit normally.
inline CliResult RunShell(const std::string& command_line) {
    const std::string command = command_line + " 2>&1";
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

/// `dynobs ARGUMENTS` through the shell; exit code -1 when it did not exit normally.
inline CliResult RunCli(const std::string& arguments) {
    return RunShell(std::string(DYNOBS_CLI) + " " + arguments);
}

/// `dynobs ARGUMENTS` started in the background, its stdout and stderr into `log`; the pid.
inline pid_t StartCli(const std::string& arguments, const std::filesystem::path& log) {
    const std::string command =
        "exec " + std::string(DYNOBS_CLI) + " " + arguments + " > " + log.string() + " 2>&1";
    const pid_t pid = fork();
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

/// Waits for `pid`: its exit code, or 1000 + the signal that ended it.
inline int WaitCli(pid_t pid) {
    int status = 0;
    if (waitpid(pid, &status, 0) != pid) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
}

inline std::string ReadFile(const std::filesystem::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace dynobs::test
