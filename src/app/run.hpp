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
    double progress_log_every_s = 0;   // > 0: a progress line this often on stderr, terminal or not
    bool resume = false;               // continue from <dir>/checkpoint.bin (CheckpointError if unusable)
    long checkpoint_stop_at_call = -1;  // >= 0: checkpoint and stop at that step, as on SIGTERM (tests)
    // The movie's frames kept as web states (frames.states, for a sweep's movie plot) instead
    // of encoded; with render only.
    bool frames_as_states = false;
};
struct SceneRun {
    int exit_code = 0;
    RunResult result;
};

// One open-draw run into `dir` (which exists): timeseries, profiles, pictures, summary.json.
// While an InterruptScope is alive it writes <dir>/checkpoint.bin every
// outputs.checkpoint_every_s of wall time, and on SIGTERM, SIGUSR1 or SIGUSR2 writes one and stops
// (status "checkpointed", exit code kCheckpointedExit); on SIGINT or SIGHUP it stops with status
// "interrupted" (exit code 128 + the signal's number). A finished run removes its checkpoint.
SceneRun run_open_draw(const Scene& scene, const std::filesystem::path& dir, const SceneRunOptions& opts);

inline constexpr int kCheckpointedExit = 75;  // EX_TEMPFAIL: checkpointed, not finished; --resume continues

// Catches SIGINT, SIGHUP (interrupt) and SIGTERM, SIGUSR1, SIGUSR2 (checkpoint and stop: what a
// batch system sends before a time limit or a preemption) for the lifetime of a command, then
// restores the default actions.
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
// True once a checkpoint signal came (a sweep then starts no more runs).
bool checkpoint_requested();
bool interrupt_requested();  // SIGINT or SIGHUP came
const char* checkpoint_signal_name();

}  // namespace opendraw
