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

// F = g(d) (r - c), g = (A / r) e^{-d/r} / d: dF/dr = g I + g'(d) (r - c)(r - c)^T / d.
void add_roll_contact_jacobian(const WebFrame& f, double cx, double cy, double r, double A, double factor,
                               ForceJacobian& J) {
    const double limit_sq = factor * r * factor * r;
    for (int i = 1; i + 1 < f.n; ++i) {
        const double dx = f.x[i] - cx, dy = f.y[i] - cy;
        const double d_sq = dx * dx + dy * dy;
        if (d_sq >= limit_sq) continue;
        const double d = std::sqrt(d_sq);
        const double e = A / r * std::exp(-d / r);
        const double g = e / d, dg = e * (-1.0 / (r * d) - 1.0 / d_sq);
        const double h = dg / d;
        const double B[4] = {g + h * dx * dx, h * dx * dy, h * dy * dx, g + h * dy * dy};
        add_block(J.q(i, i), 1.0, B);
    }
}

}  // namespace opendraw
