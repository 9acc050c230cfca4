// Library peers of the work-precision benchmark: Boost odeint (dopri5, Bulirsch-Stoer,
// rosenbrock4) and SUNDIALS CVODE (BDF, banded Newton) on the same OdeSystem as our steppers.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "integrate/ode_system.hpp"

namespace opendraw::bench {

struct PeerRun {
    std::vector<Eigen::VectorXd> at_outputs;  // state at each t_out
    long rhs = 0, jacobians = 0, steps = 0;   // derivative calls (including those for Jacobians), Jacobian evaluations, accepted steps
    double wall_s = 0;
    std::string error;                        // non-empty if the method failed (then at_outputs may be short)
};

// {"odeint_dopri5", "odeint_bulirsch_stoer", "odeint_rosenbrock4", "cvode_bdf_band"}
std::vector<std::string> peer_methods();

// Integrates sys from (t0, y0) through the increasing output times t_out (each >= t0). The
// tolerance is absolute per component, rtol * sys.state_scales(y0)[i]: every peer integrates
// z = y / scale with absolute tolerance rtol and no relative part. Each library keeps its own
// error norm: max norm for dopri5 and Bulirsch-Stoer (like our steppers), RMS for rosenbrock4
// and CVODE (up to sqrt(dim) looser than the max norm at the same rtol).
PeerRun run_peer(const std::string& method, OdeSystem& sys, double t0, const Eigen::VectorXd& y0,
                 const std::vector<double>& t_out, double rtol);

}  // namespace opendraw::bench
