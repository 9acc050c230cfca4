#include <cmath>

#include "forces/forces.hpp"

namespace opendraw {

// P11 / Eq. (15): f = -2 eta (v2 / T) a0 W e_t, e_t the unit tangent (r_{i+1} - r_{i-1}) / |...|.
void add_air_friction(const WebFrame& f, double magnitude) {
    for (int i = 1; i + 1 < f.n; ++i) {
        const double tx = f.x[i + 1] - f.x[i - 1], ty = f.y[i + 1] - f.y[i - 1];
        const double s = magnitude / std::sqrt(tx * tx + ty * ty);
        f.fx[i] -= s * tx;
        f.fy[i] -= s * ty;
    }
}

}  // namespace opendraw
