// Spectral radius of df/dy by the nonlinear power method (as in RKC: Sommeijer, Shampine & Verwer
// 1998), for the explicit steppers whose step is bound by stability (gbs, rkc).
#pragma once

#include <Eigen/Core>

#include "integrate/ode_system.hpp"

namespace opendraw {

class SpectralRadius {
public:
    // Power iterations at (t, y), f0 = f(t, y), at most `iterations` (fewer once the estimate
    // settles to 1 %). A changed state size restarts the direction. Returns the estimate (1/s).
    double update(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                  const Eigen::VectorXd& scales, int iterations, long& rhs);
    double rho() const { return rho_; }

    // The checkpoint's field list (observe/archive.hpp): every member that a resumed run needs.
    template <class Ar>
    void fields(Ar& ar) {
        ar(rho_), ar(direction_), ar(probe_);
    }

private:
    double rho_ = 0.0;
    Eigen::VectorXd direction_, probe_;
};

// Root-mean-square of x / scales: the error norm of the adaptive steppers.
double scaled_rms(const Eigen::VectorXd& x, const Eigen::VectorXd& scales);

}  // namespace opendraw
