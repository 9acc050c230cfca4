// Event location inside a step (issue 4): the crossing of the system's event margin (release
// P14, attach P15) on the step's cubic Hermite interpolant, by the Illinois method, and its
// refinement with the stepper's own steps, which puts the event at the method's accuracy.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>

#include "integrate/ode_system.hpp"

namespace opendraw {

// The step's cubic Hermite interpolant at fraction s: out = y(t + s H).
void hermite_state(double s, double H, const Eigen::VectorXd& y0, const Eigen::VectorXd& f0, const Eigen::VectorXd& y1,
                   const Eigen::VectorXd& f1, Eigen::VectorXd& out);

// Whether an event holds in the accepted step from (t, y0, f0) to (t + H, y1, f1), whose end
// the system has just evaluated: 1 at the end; s in (0, 1) at a point inside the step that the
// system reports (OdeSystem::event_inside_step, confirmed by one derivative call at the
// interpolant's state, left in y_inside); 0 for none.
double event_in_step(OdeSystem& sys, double t, double H, const Eigen::VectorXd& y0, const Eigen::VectorXd& f0,
                     const Eigen::VectorXd& y1, const Eigen::VectorXd& f1, Eigen::VectorXd& y_inside,
                     Eigen::VectorXd& work, long& rhs);

// Over the step from (t, y0, f0) to (t + H, y1, f1): the fraction s in (0, s_end] of the first
// state past the crossing, which is left in y_at (the event applies there); the margin holds at
// s_end (the step's end, or a point inside it found by OdeSystem::event_inside_step). s_end when
// the margin is not bracketed. Evaluates margins only (OdeSystem::event_margin_at), which are not
// counted as derivative calls; `work` is their derivative space.
double locate_event_on_hermite(OdeSystem& sys, double t, double H, const Eigen::VectorXd& y0,
                               const Eigen::VectorXd& f0, const Eigen::VectorXd& y1, const Eigen::VectorXd& f1,
                               Eigen::VectorXd& y_at, Eigen::VectorXd& work,
                               double* margin_slope = nullptr, double s_end = 1.0);

// The interpolant's crossing s_guess is only as accurate as the interpolant (O(H^4)), which would
// cap the global error's order through events. Secant iterations on s -> the margin of the
// accurate state at t + s H (`margin_after_step`) move it to the method's own crossing; each s
// asked for lies past every earlier one whose margin was <= 0, so a stepper may step on from the
// last of those. `keep` stores the state just stepped to, called for the nearest state past the
// crossing. Starts from the interpolant's slope of the margin (per unit s) and returns the final
// s with holds = true, or s_end when no state past the crossing closer than s_end was found
// (nothing kept then). When s_end < 1 came from the interpolant and no accurate step confirms
// it, there is no event: the whole step is taken and kept, {1, false}. margin_after_step returns
// NaN for a step that failed; that throws std::runtime_error (a numerical failure of the run).
// The iterations end once the bracket is within 1e-13 s, or (margin_tol > 0) once a state past
// the crossing has a margin of at most margin_tol: a stepper whose margins are only accurate to
// its tolerance gains nothing from resolving the crossing further.
struct RefinedEvent {
    double s;
    bool holds;
};
RefinedEvent refine_event_by_steps(double H, double s_guess, double slope,
                                   const std::function<double(double)>& margin_after_step,
                                   const std::function<void()>& keep, double s_end = 1.0,
                                   double margin_tol = 0.0);

// Scratch states of event_in_accepted_step: the interpolant's and the graze probe's.
struct EventScratch {
    Eigen::VectorXd interp, inside;
    template <class Ar>
    void fields(Ar& ar) {
        ar(interp), ar(inside);
    }
};

// The event tail of the one-step methods that step from the start (gbs, dop853, rkc, rodas),
// after an accepted step from (t, y0, f0) over H to (y1, f1) whose end the system has just
// evaluated. No event in the step (event_in_step): nullopt. Else the crossing is located on the
// cubic Hermite interpolant and refined by refine_event_by_steps (with margin_tol), where
// `step_from_start(s)` is the method's own step from (t, y0, f0) over s H, returning the state it
// reached (nullptr if the step failed): the fraction and whether the event holds, with the state
// to hand back in y_event (which may be y0: it is written last). step_from_start may overwrite
// y1's storage; `work` is derivative space, `rhs` counts the derivative calls.
std::optional<RefinedEvent> event_in_accepted_step(OdeSystem& sys, double t, double H, const Eigen::VectorXd& y0,
                                                   const Eigen::VectorXd& f0, const Eigen::VectorXd& y1,
                                                   const Eigen::VectorXd& f1,
                                                   const std::function<const Eigen::VectorXd*(double)>& step_from_start,
                                                   EventScratch& scratch, Eigen::VectorXd& work, long& rhs,
                                                   Eigen::VectorXd& y_event, double margin_tol = 0.0);

}  // namespace opendraw
