#include <cmath>

#include "forces/forces.hpp"

namespace opendraw {

// P11 / Eq. (15): f = -2 eta (v2 / T) a0 W e_t, e_t the unit tangent (r_{i+1} - r_{i-1}) / |...|.
void add_air_friction(const WebFrame& f, double magnitude) {
    // Restrict-qualified: the forces do not alias the positions, so the square roots and
    // divisions (most of this term's time) run two at a time.
    const double* __restrict x = f.x;
    const double* __restrict y = f.y;
    double* __restrict fx = f.fx;
    double* __restrict fy = f.fy;
    for (int i = 1; i + 1 < f.n; ++i) {
        const double tx = x[i + 1] - x[i - 1], ty = y[i + 1] - y[i - 1];
        const double s = magnitude / std::sqrt(tx * tx + ty * ty);
        fx[i] -= s * tx;
        fy[i] -= s * ty;
    }
}

// d/d(r_{i+1} - r_{i-1}) of -|f| t/|t|: -|f| (I - e_t e_t^T) / |t|.
void add_air_friction_jacobian(const WebFrame& f, double magnitude, ForceJacobian& J) {
    for (int i = 1; i + 1 < f.n; ++i) {
        const double tx = f.x[i + 1] - f.x[i - 1], ty = f.y[i + 1] - f.y[i - 1];
        const double len = std::sqrt(tx * tx + ty * ty), ex = tx / len, ey = ty / len;
        const double s = -magnitude / len;
        const double A[4] = {s * (1.0 - ex * ex), -s * ex * ey, -s * ex * ey, s * (1.0 - ey * ey)};
        add_block(J.q(i, i + 1), 1.0, A);
        add_block(J.q(i, i - 1), -1.0, A);
    }
}

}  // namespace opendraw
