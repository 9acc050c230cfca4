// Running the opendraw binary from tests: exit code and captured output, in a scratch directory.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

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

}  // namespace opendraw::testing
