#include <cmath>

#include "forces/forces.hpp"

namespace opendraw {

void compute_bond_geometry(const WebFrame& f) {
    // Restrict-qualified (the outputs alias no input), so the square roots run two at a time.
    const double* __restrict x = f.x;
    const double* __restrict y = f.y;
    double* __restrict bdx = f.bond_dx;
    double* __restrict bdy = f.bond_dy;
    double* __restrict len = f.bond_len;
    for (int j = 0; j + 1 < f.n; ++j) {
        const double dx = x[j + 1] - x[j];
        const double dy = y[j + 1] - y[j];
        bdx[j] = dx;
        bdy[j] = dy;
        len[j] = std::sqrt(dx * dx + dy * dy);
    }
}

// P7 / Eq. (5), (6): f on node j from bond (j, j+1) = [lambda (l - a0) + b (v_{j+1} - v_j).e] e.
void add_kelvin_voigt(const WebFrame& f, const double* lambda, const double* b, double a0) {
    for (int j = 0; j + 1 < f.n; ++j) {
        const double len = f.bond_len[j];
        const double ex = f.bond_dx[j] / len, ey = f.bond_dy[j] / len;
        const double closing = (f.vx[j + 1] - f.vx[j]) * ex + (f.vy[j + 1] - f.vy[j]) * ey;
        const double tension = lambda[j] * (len - a0) + b[j] * closing;
        f.fx[j] += tension * ex;
        f.fy[j] += tension * ey;
        f.fx[j + 1] -= tension * ex;
        f.fy[j + 1] -= tension * ey;
    }
}


// d/d(r_{j+1} - r_j) of T e: lambda e e^T + (b / l) e (P w)^T + (T / l) P, P = I - e e^T, w the
// bond's velocity difference (the closing rate turns with e); d/d(v_{j+1} - v_j): b e e^T.
void add_kelvin_voigt_jacobian(const WebFrame& f, const double* lambda, const double* b, double a0, ForceJacobian& J) {
    for (int j = 0; j + 1 < f.n; ++j) {
        const double len = f.bond_len[j];
        const double ex = f.bond_dx[j] / len, ey = f.bond_dy[j] / len;
        const double wx = f.vx[j + 1] - f.vx[j], wy = f.vy[j + 1] - f.vy[j];
        const double closing = wx * ex + wy * ey;
        const double tension = lambda[j] * (len - a0) + b[j] * closing;
        const double P[4] = {1.0 - ex * ex, -ex * ey, -ex * ey, 1.0 - ey * ey};
        const double pwx = P[0] * wx + P[1] * wy, pwy = P[2] * wx + P[3] * wy;
        const double g = b[j] / len, t = tension / len;
        const double A[4] = {lambda[j] * ex * ex + g * ex * pwx + t * P[0], lambda[j] * ex * ey + g * ex * pwy + t * P[1],
                             lambda[j] * ey * ex + g * ey * pwx + t * P[2], lambda[j] * ey * ey + g * ey * pwy + t * P[3]};
        const double B[4] = {b[j] * ex * ex, b[j] * ex * ey, b[j] * ey * ex, b[j] * ey * ey};
        add_pair_blocks(J, j, j + 1, A, B);
    }
}

}  // namespace opendraw
