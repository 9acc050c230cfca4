#include <cmath>

#include "forces/forces.hpp"

namespace opendraw {

// P13 / Eq. (13): V = A e^{-d/r}; radial force (A/r) e^{-d/r} outward when d < factor * r.
void add_roll_contact(const WebFrame& f, double cx, double cy, double r, double A, double factor) {
    const double limit_sq = factor * r * factor * r;
    for (int i = 1; i + 1 < f.n; ++i) {
        const double dx = f.x[i] - cx, dy = f.y[i] - cy;
        const double d_sq = dx * dx + dy * dy;
        if (d_sq >= limit_sq) continue;
        const double d = std::sqrt(d_sq);
        const double push = A / r * std::exp(-d / r) / d;
        f.fx[i] += push * dx;
        f.fy[i] += push * dy;
    }
}

}  // namespace opendraw
