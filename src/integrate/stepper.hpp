// What the run loop asks of an integrator: advance the state by at most dt_max, stopping early
// at an event crossing (release/attach) so the loop can apply it.
#pragma once

#include <Eigen/Core>
#include <string>

#include "integrate/ode_system.hpp"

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
    virtual long rhs_evaluations() const = 0;
    virtual long jacobian_evaluations() const { return 0; }
    virtual long rejected_steps() const { return 0; }
};

}  // namespace opendraw
