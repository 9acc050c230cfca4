#pragma once

#include <filesystem>
#include <vector>

#include "app/cli.hpp"
#include "scene/scene.hpp"
#include "sim/simulation.hpp"

namespace opendraw {

// Exit codes (contracts.md): 0 success, 2 bad input, 3 numerical failure, 1 anything else.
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
// Stops with status "interrupted" on SIGINT while a SigintScope is alive.
SceneRun run_open_draw(const Scene& scene, const std::filesystem::path& dir, const SceneRunOptions& opts);

// Catches SIGINT for the lifetime of a command, then restores the default action.
struct SigintScope {
    SigintScope();
    ~SigintScope();
    SigintScope(const SigintScope&) = delete;
    SigintScope& operator=(const SigintScope&) = delete;
};

}  // namespace opendraw
