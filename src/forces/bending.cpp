#include <algorithm>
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


namespace {

// R d = (d_y, -d_x): the bond normal the shear acts along; d(atan2 d)/dd = -R d / |d|^2.
struct V2 {
    double x = 0, y = 0;
};
inline V2 rot(double x, double y) { return {y, -x}; }

}  // namespace

// M_c depends on r and v of nodes c-1, c, c+1 (through d1 = r_c - r_{c-1}, d2 = r_{c+1} - r_c and
// w1, w2 likewise); the shear s_j = (M_{j+1} - M_j) / l_j^2 along R d_j then reaches nodes j-1..j+2.
void add_bending_jacobian(const WebFrame& f, const double* kappa_num, const double* cvb, bool elastic, bool viscous,
                          ForceJacobian& J) {
    if (!elastic && !viscous) return;
    const int n = f.n;
    // work: per centre c, the gradients of M_c for nodes c-1, c, c+1: q then v, 2 each (12 doubles).
    auto grad = [&](int c, int node, bool of_v) -> V2 {
        const int p = node - c + 1;
        if (c < 1 || c > n - 2 || p < 0 || p > 2) return {};
        const double* g = &J.work[static_cast<std::size_t>(c) * 12 + (of_v ? 6 : 0) + 2 * p];
        return {g[0], g[1]};
    };
    f.moment[0] = 0.0;
    f.moment[n - 1] = 0.0;
    for (int c = 1; c + 1 < n; ++c) {
        const double d1x = f.bond_dx[c - 1], d1y = f.bond_dy[c - 1], l1 = f.bond_len[c - 1];
        const double d2x = f.bond_dx[c], d2y = f.bond_dy[c], l2 = f.bond_len[c];
        const double l1s = l1 * l1, l2s = l2 * l2;
        V2 G1, G2, H1, H2;  // dM/dd1, dM/dd2, dM/dw1, dM/dw2
        double moment = 0.0;
        if (elastic) {
            const double theta = turn_angle(d1x * d2y - d1y * d2x, d1x * d2x + d1y * d2y);
            const double S = l1 + l2, kappa = kappa_num[c] / S, dk = -kappa_num[c] / (S * S) * theta;
            moment += kappa * theta;
            const V2 r1 = rot(d1x, d1y), r2 = rot(d2x, d2y);
            G1.x += dk * d1x / l1 + kappa * r1.x / l1s, G1.y += dk * d1y / l1 + kappa * r1.y / l1s;
            G2.x += dk * d2x / l2 - kappa * r2.x / l2s, G2.y += dk * d2y / l2 - kappa * r2.y / l2s;
        }
        if (viscous) {
            const double w1x = f.vx[c] - f.vx[c - 1], w1y = f.vy[c] - f.vy[c - 1];
            const double w2x = f.vx[c + 1] - f.vx[c], w2y = f.vy[c + 1] - f.vy[c];
            const double X1 = d1x * w1y - d1y * w1x, X2 = d2x * w2y - d2y * w2x;
            const double k = cvb[c];
            moment += k * (X2 / l2s - X1 / l1s);
            const V2 rw1 = rot(w1x, w1y), rw2 = rot(w2x, w2y), rd1 = rot(d1x, d1y), rd2 = rot(d2x, d2y);
            G2.x += k * (rw2.x / l2s - 2.0 * X2 * d2x / (l2s * l2s)), G2.y += k * (rw2.y / l2s - 2.0 * X2 * d2y / (l2s * l2s));
            G1.x -= k * (rw1.x / l1s - 2.0 * X1 * d1x / (l1s * l1s)), G1.y -= k * (rw1.y / l1s - 2.0 * X1 * d1y / (l1s * l1s));
            H2.x -= k * rd2.x / l2s, H2.y -= k * rd2.y / l2s;
            H1.x += k * rd1.x / l1s, H1.y += k * rd1.y / l1s;
        }
        f.moment[c] = moment;
        double* g = &J.work[static_cast<std::size_t>(c) * 12];
        const double q[6] = {-G1.x, -G1.y, G1.x - G2.x, G1.y - G2.y, G2.x, G2.y};
        const double v[6] = {-H1.x, -H1.y, H1.x - H2.x, H1.y - H2.y, H2.x, H2.y};
        std::copy_n(q, 6, g);
        std::copy_n(v, 6, g + 6);
    }
    for (int j = 0; j + 1 < n; ++j) {
        const double dx = f.bond_dx[j], dy = f.bond_dy[j], l = f.bond_len[j], ls = l * l;
        const double delta = f.moment[j + 1] - f.moment[j];
        const double s = delta / ls;
        const V2 nrm = rot(dx, dy);
        for (int m = std::max(0, j - 1); m <= std::min(n - 1, j + 2); ++m) {
            const V2 aq = grad(j + 1, m, false), bq = grad(j, m, false);
            const V2 av = grad(j + 1, m, true), bv = grad(j, m, true);
            double dsx = (aq.x - bq.x) / ls, dsy = (aq.y - bq.y) / ls;
            const double side = m == j + 1 ? 1.0 : m == j ? -1.0 : 0.0;  // d(r_{j+1} - r_j)/dr_m
            dsx -= side * 2.0 * delta / (ls * l) * dx / l;
            dsy -= side * 2.0 * delta / (ls * l) * dy / l;
            // d(s R d)/dr_m = (R d) ds^T + s R side, R = [[0, 1], [-1, 0]]
            const double Aq[4] = {nrm.x * dsx, nrm.x * dsy + s * side, nrm.y * dsx - s * side, nrm.y * dsy};
            const double Av[4] = {nrm.x * (av.x - bv.x) / ls, nrm.x * (av.y - bv.y) / ls, nrm.y * (av.x - bv.x) / ls,
                                  nrm.y * (av.y - bv.y) / ls};
            add_block(J.q(j, m), 1.0, Aq), add_block(J.q(j + 1, m), -1.0, Aq);
            add_block(J.v(j, m), 1.0, Av), add_block(J.v(j + 1, m), -1.0, Av);
        }
    }
}

}  // namespace opendraw
