// What the run loop asks of an integrator: advance the state by at most dt_max, stopping early
// at an event crossing (release/attach) so the loop can apply it.
#pragma once

#include <Eigen/Core>
#include <string>

#include "integrate/ode_system.hpp"
#include "observe/archive.hpp"

namespace opendraw {

class Stepper {
public:
    struct Result {
        double dt_taken;
        bool cut_at_event;
    };
    virtual ~Stepper() = default;
    // f0 holds the derivative at (t, y). dt_max is the distance to the next output instant or
    // input discontinuity; an adaptive stepper takes less when its error control asks for it.
    virtual Result step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0, double dt_max) = 0;
    // The derivative at the state the last step handed back, when that step's last derivative()
    // call was there (steppers that evaluate it for their event check), else nullptr.
    // The caller may take it instead of a call of its own: the system then also describes that
    // state (event_pending()), as after the caller's call. It was taken at t + dt_taken, which
    // the caller may round to its output instant: a difference of an ulp in t.
    virtual const Eigen::VectorXd* derivative_at_end() const { return nullptr; }
    virtual long rhs_evaluations() const = 0;
    virtual long jacobian_evaluations() const { return 0; }
    virtual long rejected_steps() const { return 0; }
    // Everything the next step() depends on, so that a run resumed from a checkpoint takes the
    // steps the uninterrupted run takes, to the bit (its caches and counters included).
    virtual void save(ArchiveWriter& ar) const = 0;
    virtual void restore(ArchiveReader& ar) = 0;
};

}  // namespace opendraw
