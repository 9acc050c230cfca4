// CVODE on the open draw with its release and attach events (scenario (b)): CVODE's root finding
// (CVodeRootInit) locates P14's threshold and P15's touch, the run loop applies the event and
// starts a new CVODE session on the changed state (its size changes at every event).
#pragma once

#include <string>
#include <vector>

#include "model/web_state.hpp"
#include "scene/scene.hpp"

namespace opendraw::bench {

struct EventPeerRun {
    std::vector<double> eps_T;     // at the run's sample instants, as simulate() samples them
    std::vector<double> phi1_deg;  // at each release from roll 1
    std::vector<double> attach_t_s;  // at each attach to roll 2
    WebState final_state;
    long rhs = 0, jacobians = 0, steps = 0;  // rhs includes the root functions' and the loop's derivative calls
    long events = 0;       // event instants applied (each restarts CVODE)
    long late_events = 0;  // events CVODE's root finding missed, applied at the next sample instead
    double wall_s = 0;
    std::string error;     // non-empty if the run failed
};

// From start to scene.time.end_s, CVODE BDF with its banded solver at absolute tolerance rtol on
// the scaled state (as run_peer). Scenes with time-dependent inputs are refused: the loop does not
// stop at their breakpoints.
EventPeerRun run_cvode_with_events(const Scene& scene, const WebState& start, double rtol);

}  // namespace opendraw::bench
