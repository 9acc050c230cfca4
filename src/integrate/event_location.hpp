// Event location inside a step (issue 4): the crossing of the system's event margin (release
// P14, attach P15) on the step's cubic Hermite interpolant, by the Illinois method.
#pragma once

#include <Eigen/Core>

#include "integrate/ode_system.hpp"

namespace opendraw {

// Over the step from (t, y0, f0) to (t + H, y1, f1): the fraction s in (0, 1] of the first state
// past the crossing, which is left in y_at (the event applies there). 1 when the margin is not
// bracketed (the step end as it is). `work` holds derivatives; `rhs` counts the evaluations.
double locate_event_on_hermite(OdeSystem& sys, double t, double H, const Eigen::VectorXd& y0,
                               const Eigen::VectorXd& f0, const Eigen::VectorXd& y1, const Eigen::VectorXd& f1,
                               Eigen::VectorXd& y_at, Eigen::VectorXd& work, long& rhs);

}  // namespace opendraw
