// Running the opendraw binary from tests: exit code and captured output, in a scratch directory.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace opendraw::testing {

struct CommandResult {
    int exit_code;
    std::string output;  // stdout and stderr
};

inline std::filesystem::path scratch_dir(const std::string& tag) {
    std::random_device rd;
    auto dir = std::filesystem::temp_directory_path() / ("opendraw_test_" + tag + "_" + std::to_string(rd()));
    std::filesystem::create_directories(dir);
    return dir;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Runs `opendraw <args>` with the working directory `cwd`. The output goes to a file of its own:
// ctest -j runs tests that share a cwd (the source tree) at once, and one shared file let one
// test read or remove another's output.
// With timeout_s > 0 a command still running then is killed and the result's exit code is 124:
// a regression to a hang fails its test instead of stalling the suite.
inline CommandResult run_opendraw(const std::filesystem::path& cwd, const std::string& args, int timeout_s = 0) {
    const auto log = scratch_dir("output") / "cmd_output";
    const std::string prefix = timeout_s > 0 ? "timeout " + std::to_string(timeout_s) + " " : "";
    const std::string cmd =
        "cd '" + cwd.string() + "' && " + prefix + "'" OPENDRAW_BIN "' " + args + " > '" + log.string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    CommandResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(log)};
    std::filesystem::remove_all(log.parent_path());
    return r;
}

// Starts `opendraw <args>` in `cwd` with its output discarded, for tests that signal it: the pid.
inline pid_t start_opendraw(const std::filesystem::path& cwd, const std::vector<std::string>& args) {
    const pid_t pid = fork();
    if (pid == 0) {
        if (chdir(cwd.c_str()) != 0) _exit(127);
        const int devnull = open("/dev/null", O_WRONLY);
        dup2(devnull, 1), dup2(devnull, 2);
        std::vector<char*> argv = {const_cast<char*>(OPENDRAW_BIN)};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(OPENDRAW_BIN, argv.data());
        _exit(127);
    }
    return pid;
}

// Waits until `path` holds more than `bytes` bytes (or exists, for 0), at most `timeout_s`.
inline bool wait_for_file(const std::filesystem::path& path, std::uintmax_t bytes, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
        std::error_code ec;
        const auto size = std::filesystem::file_size(path, ec);
        if (!ec && (size > bytes || bytes == 0)) return true;
        if (std::chrono::steady_clock::now() > end) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

// Sends `signal` to a child from start_opendraw and reaps it: its exit status from waitpid.
inline int signal_and_wait(pid_t pid, int signal) {
    kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
}

}  // namespace opendraw::testing
