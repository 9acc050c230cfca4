// Step-size control of an embedded Runge-Kutta or Rosenbrock pair (Hairer, Norsett & Wanner I,
// Sec II.4): the step is scaled by (err / safe)^(-exponent) within [fac_min, fac_max] of its
// length, where err is the scaled error estimate (accepted at err <= 1) and exponent 1 / (q + 1)
// for an estimate of order q.
#pragma once

#include <algorithm>
#include <cmath>

namespace opendraw {

struct StepControl {
    double exponent, safe, fac_min, fac_max;

    // The retry after a step of length H was rejected with error err (at most fac_min shorter).
    double after_rejection(double H, double err) const {
        return H / std::min(1.0 / fac_min, std::pow(err, exponent) / safe);
    }
    // The next step after an accepted one of length H: no longer than H after a rejection.
    // `limited`: H was cut short by dt_max, which says little about the next step, so the
    // longer of the proposal and `h_next` is kept.
    double after_acceptance(double H, double err, bool rejected, bool limited, double h_next) const {
        double h_new = H / std::clamp(std::pow(err, exponent) / safe, 1.0 / fac_max, 1.0 / fac_min);
        if (rejected) h_new = std::min(h_new, H);
        return limited ? std::max(h_next, h_new) : h_new;
    }
};

}  // namespace opendraw
