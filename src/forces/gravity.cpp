#include "forces/forces.hpp"

namespace opendraw {

// P10 / Eq. (14): f = -m g (sin theta, cos theta); (gx, gy) already carries the sign.
void add_gravity(const WebFrame& f, const double* mass, double gx, double gy, int first, int last) {
    for (int i = first; i < last; ++i) {
        f.fx[i] += mass[i] * gx;
        f.fy[i] += mass[i] * gy;
    }
}

}  // namespace opendraw
