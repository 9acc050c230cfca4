#include <cmath>

#include "forces/forces.hpp"

namespace opendraw {

namespace {

// theta_c = signed angle from bond (c-1, c) to bond (c, c+1) (P8: pi - gamma of the paper).
// A moment M turns both arms towards straight: the neighbour across bond d gets M/l
// perpendicular to d (the exact gradient of 1/2 kappa theta^2 at fixed kappa), the centre minus
// their sum.
template <bool Elastic, bool Viscous>
void bending_loop(const WebFrame& f, const double* kappa_num, const double* cvb) {
    for (int c = 1; c + 1 < f.n; ++c) {
        const double d1x = f.bond_dx[c - 1], d1y = f.bond_dy[c - 1], l1 = f.bond_len[c - 1];
        const double d2x = f.bond_dx[c], d2y = f.bond_dy[c], l2 = f.bond_len[c];
        const double inv_l1sq = 1.0 / (l1 * l1), inv_l2sq = 1.0 / (l2 * l2);
        double moment = 0.0;
        if constexpr (Elastic) {
            const double theta = std::atan2(d1x * d2y - d1y * d2x, d1x * d2x + d1y * d2y);
            moment += kappa_num[c] / (l1 + l2) * theta;  // Eq. (7), (8)
        }
        if constexpr (Viscous) {
            // P9: relative angular velocity of the two arms, so a rigid turn is not damped.
            const double w1x = f.vx[c] - f.vx[c - 1], w1y = f.vy[c] - f.vy[c - 1];
            const double w2x = f.vx[c + 1] - f.vx[c], w2y = f.vy[c + 1] - f.vy[c];
            const double theta_rate = (d2x * w2y - d2y * w2x) * inv_l2sq - (d1x * w1y - d1y * w1x) * inv_l1sq;
            moment += cvb[c] * theta_rate;  // Eq. (9)
        }
        const double f1x = moment * d1y * inv_l1sq, f1y = -moment * d1x * inv_l1sq;
        const double f2x = moment * d2y * inv_l2sq, f2y = -moment * d2x * inv_l2sq;
        f.fx[c - 1] += f1x;
        f.fy[c - 1] += f1y;
        f.fx[c + 1] += f2x;
        f.fy[c + 1] += f2y;
        f.fx[c] -= f1x + f2x;
        f.fy[c] -= f1y + f2y;
    }
}

}  // namespace

void add_bending(const WebFrame& f, const double* kappa_num, const double* cvb, bool elastic, bool viscous) {
    if (elastic && viscous) bending_loop<true, true>(f, kappa_num, cvb);
    else if (elastic) bending_loop<true, false>(f, kappa_num, cvb);
    else if (viscous) bending_loop<false, true>(f, kappa_num, cvb);
}

}  // namespace opendraw
