#include <cmath>

#include "forces/forces.hpp"
#include "forces/turn_angle.hpp"

namespace opendraw {

namespace {

// theta_c = signed angle from bond (c-1, c) to bond (c, c+1) (P8: pi - gamma of the paper).
// A moment M_c turns both arms towards straight: the neighbour across bond d gets M/l
// perpendicular to d (the exact gradient of 1/2 kappa theta^2 at fixed kappa), the centre minus
// their sum. Summed over the nodes that is, per bond j, a shear force (M_{j+1} - M_j) / l_j
// along the bond normal, +s on node j and -s on node j+1: two passes without scattered writes.
template <bool Elastic, bool Viscous>
void bending_moments(const WebFrame& f, const double* kappa_num, const double* cvb) {
    f.moment[0] = 0.0;
    f.moment[f.n - 1] = 0.0;
    for (int c = 1; c + 1 < f.n; ++c) {
        const double d1x = f.bond_dx[c - 1], d1y = f.bond_dy[c - 1], l1 = f.bond_len[c - 1];
        const double d2x = f.bond_dx[c], d2y = f.bond_dy[c], l2 = f.bond_len[c];
        double moment = 0.0;
        if constexpr (Elastic) {
            const double theta = turn_angle(d1x * d2y - d1y * d2x, d1x * d2x + d1y * d2y);
            moment += kappa_num[c] / (l1 + l2) * theta;  // Eq. (7), (8)
        }
        if constexpr (Viscous) {
            // P9: relative angular velocity of the two arms, so a rigid turn is not damped.
            const double w1x = f.vx[c] - f.vx[c - 1], w1y = f.vy[c] - f.vy[c - 1];
            const double w2x = f.vx[c + 1] - f.vx[c], w2y = f.vy[c + 1] - f.vy[c];
            const double theta_rate = (d2x * w2y - d2y * w2x) / (l2 * l2) - (d1x * w1y - d1y * w1x) / (l1 * l1);
            moment += cvb[c] * theta_rate;  // Eq. (9)
        }
        f.moment[c] = moment;
    }
}

void apply_shear(const WebFrame& f) {
    for (int j = 0; j + 1 < f.n; ++j) {
        const double l = f.bond_len[j];
        const double s = (f.moment[j + 1] - f.moment[j]) / (l * l);
        const double sx = s * f.bond_dy[j], sy = -s * f.bond_dx[j];
        f.fx[j] += sx;
        f.fy[j] += sy;
        f.fx[j + 1] -= sx;
        f.fy[j + 1] -= sy;
    }
}

}  // namespace

void add_bending(const WebFrame& f, const double* kappa_num, const double* cvb, bool elastic, bool viscous) {
    if (elastic && viscous) bending_moments<true, true>(f, kappa_num, cvb);
    else if (elastic) bending_moments<true, false>(f, kappa_num, cvb);
    else if (viscous) bending_moments<false, true>(f, kappa_num, cvb);
    else return;
    apply_shear(f);
}

}  // namespace opendraw
