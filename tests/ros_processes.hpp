#pragma once
/// Processes of a ROS 1 test: a free loopback port, a roscore of the test's own on it, programs
/// started with that master and stopped at the end (SIGINT, then SIGKILL after a grace period).
/// The test runs inside its own network namespace where one exists (tests/ros_netns.sh), so
/// that nothing it starts can listen on another address.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

namespace dynobs::test {

/// A TCP port on 127.0.0.1 that was free a moment ago (bound to port 0, then released).
inline int FreeLoopbackPort() {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = 0;
    socklen_t size = sizeof(address);
    int port = -1;
    if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 &&
        getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) == 0)
        port = ntohs(address.sin_port);
    close(fd);
    return port;
}

/// A program run in the background in its own process group, output into `log`.
class ChildProcess {
public:
    ChildProcess(const std::string& command, const std::filesystem::path& log) : log_(log) {
        pid_ = fork();
        if (pid_ == 0) {
            setpgid(0, 0);
            const std::string line = "exec " + command + " > " + log.string() + " 2>&1";
            execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
    }
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;
    ~ChildProcess() { Stop(); }

    /// True while the program runs (false once it has exited and been waited for).
    bool Running() {
        if (exited_) return false;
        int status = 0;
        if (waitpid(pid_, &status, WNOHANG) == pid_) {
            exited_ = true;
            exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
        }
        return !exited_;
    }
    /// Waits up to `timeout` for the program to end by itself; true when it did.
    bool WaitFor(std::chrono::duration<double> timeout) {
        const auto end = std::chrono::steady_clock::now() + timeout;
        while (Running()) {
            if (std::chrono::steady_clock::now() > end) return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        return true;
    }
    /// SIGINT to the process group, SIGKILL after `grace`; the exit code (1000 + signal).
    int Stop(std::chrono::duration<double> grace = std::chrono::seconds(10)) {
        if (pid_ <= 0 || !Running()) return exit_code_;
        kill(-pid_, SIGINT);
        if (!WaitFor(grace)) {
            kill(-pid_, SIGKILL);
            WaitFor(std::chrono::seconds(5));
        }
        return exit_code_;
    }
    int exit_code() const { return exit_code_; }
    const std::filesystem::path& log() const { return log_; }

private:
    std::filesystem::path log_;
    pid_t pid_{-1};
    bool exited_{false};
    int exit_code_{-1};
};

}  // namespace dynobs::test
