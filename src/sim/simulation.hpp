// The open-draw run loop: steps the system with the chosen integrator, applies release/attach
// events where the stepper stops for them, samples observers at exact output instants, and
// watches for a break (P17 eps_max over the break strain) and for numerical divergence.
#pragma once

#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include "model/web_state.hpp"
#include "scene/scene.hpp"
#include "sim/observer.hpp"

namespace opendraw {

struct RunResult {
    std::string status;  // steady | transient | break | diverged | completed | interrupted | checkpointed
    // P22's verdict: steady | runaway | break, or diverged | interrupted as the status, and
    // undecided for a run too short to classify (status completed).
    std::string verdict;
    // First sample past verdict.runaway_phi1_deg or runaway_web_length_m after the start-up
    // (verdict.startup_s) and the inputs' last change.
    double runaway_time_s = -1;
    bool stopped_at_verdict = false;  // ensemble.stop_at_verdict ended the run before time.end_s
    long formation_clipped = 0;       // P20 factors clipped to [0.5, 1.5]
    double t_end_s = 0;
    double break_time_s = -1;
    std::string message;  // for diverged: time and node
    long steps = 0;
    long rhs_evaluations = 0;
    long jacobian_evaluations = 0;
    long rejected_steps = 0;
    double macro_step_s = 0;
    double wall_s = 0;
    Snapshot final_state;
};

// Checkpoints of a run (docs/clusters.md): the loop asks `due` before every step; a checkpoint's
// payload holds the web, the stepper, the loop's positions and every observer's save().
enum class CheckpointAction { none, write, write_and_stop };
struct CheckpointHooks {
    std::function<CheckpointAction()> due;
    std::function<void(const std::string& payload, double t_s)> write;
};

struct RunOptions {
    bool progress = false;  // a progress line on stderr (the caller decides whether it is a terminal)
    double progress_log_every_s = 0;  // > 0: instead a line on stderr this often (batch logs)
    const volatile std::sig_atomic_t* cancel = nullptr;  // set by a signal handler: stop, status "interrupted"
    bool images = true;  // stop at movie frames and snapshots (off with --no-render: none is scheduled)
    WebState* final_state = nullptr;          // if set, receives the state at the end (benchmarks, restarts)
    const WebState* initial_state = nullptr;  // if set, the run continues from it (at its t) instead of P3
    bool differenced_jacobian = false;        // seulex differences the derivative instead of the analytic
                                              // Jacobian (the benchmark's and tests' comparison)
    const CheckpointHooks* checkpoint = nullptr;
    // A payload `checkpoint->write` received: the run goes on from there, observers restored, and
    // ends as the uninterrupted run would. Throws CheckpointError if it does not fit this scene.
    const std::string* resume = nullptr;
};

RunResult simulate(const Scene& scene, const std::vector<Observer*>& observers, const RunOptions& opts = {});

// Macro step used when numerics.macro_step_s is auto: step_safety times the stability limit of
// the scheme on the fastest decay rate of the chain, 4 nu / a0^2 (+ the elastic rate 2 sqrt(E/rho) / a0).
double auto_macro_step(const Scene& scene);

}  // namespace opendraw
