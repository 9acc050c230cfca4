#pragma once

#include <filesystem>
#include <vector>

#include "app/cli.hpp"
#include "scene/scene.hpp"
#include "sim/simulation.hpp"

namespace opendraw {

// Exit codes (docs/outputs.md): 0 success, 2 bad input, 3 numerical failure, 128 + signal, 1 anything else.
int run_command(const CliArgs& args);
int validate_command(const CliArgs& args);

struct SceneRunOptions {
    bool quiet = false;
    bool render = true;    // pictures the scene asks for (false: --no-render)
    bool progress = true;  // the progress line, on a terminal only
    bool report_failure = true;  // divergence and interruption messages on stderr (--quiet or not)
    std::vector<Observer*> observers;  // extra observers beside the file writers
};
struct SceneRun {
    int exit_code = 0;
    RunResult result;
};

// One open-draw run into `dir` (which exists): timeseries, profiles, pictures, summary.json.
// Stops with status "interrupted" on SIGINT, SIGTERM or SIGHUP while an InterruptScope is alive
// (exit code 128 + the signal's number).
SceneRun run_open_draw(const Scene& scene, const std::filesystem::path& dir, const SceneRunOptions& opts);

// Catches SIGINT, SIGTERM and SIGHUP for the lifetime of a command (a batch system sends SIGTERM
// first), then restores the default actions.
struct InterruptScope {
    InterruptScope();
    ~InterruptScope();
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;
};

// 128 + the number of the signal that interrupted the command (130 for SIGINT, 143 for SIGTERM,
// 129 for SIGHUP), the shells' convention.
int interrupted_exit_code();
inline bool is_interrupted_exit_code(int code) { return code > 128; }

}  // namespace opendraw
