#include <cmath>

#include "forces/forces.hpp"

namespace opendraw {

void compute_bond_geometry(const WebFrame& f) {
    for (int j = 0; j + 1 < f.n; ++j) {
        const double dx = f.x[j + 1] - f.x[j];
        const double dy = f.y[j + 1] - f.y[j];
        f.bond_dx[j] = dx;
        f.bond_dy[j] = dy;
        f.bond_len[j] = std::sqrt(dx * dx + dy * dy);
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

}  // namespace opendraw
