#include "observe/snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/open_draw_system.hpp"

namespace opendraw {

void take_snapshot(const OpenDrawSystem& sys, double t, Snapshot& s) {
    const WebFrame& f = sys.frame();
    const Model& m = sys.model();
    const WebState& st = sys.state();
    const int n = f.n;
    constexpr double deg = 180.0 / std::numbers::pi;
    s.t_s = t;
    s.nodes = n;
    s.x_m.assign(f.x, f.x + n);
    s.y_m.assign(f.y, f.y + n);
    s.vx_m_per_s.assign(f.vx, f.vx + n);
    s.vy_m_per_s.assign(f.vy, f.vy + n);
    s.v1_m_per_s = m.v1_at(t);
    s.v2_m_per_s = m.v2_at(t);
    s.roll1_normal_force_N = sys.probe().roll1_normal_force_N;
    s.roll1_adhesion_limit_N = sys.probe().roll1_threshold_N;
    s.arc_m.assign(n, 0.0);
    s.strain.assign(n - 1, 0.0);
    s.strain_rate_per_s.assign(n - 1, 0.0);
    s.curvature_per_m.assign(n, 0.0);
    for (int j = 0; j + 1 < n; ++j) {
        const double len = f.bond_len[j];
        s.arc_m[j + 1] = s.arc_m[j] + len;
        s.strain[j] = len / m.a0 - 1.0;
        const double closing = ((f.vx[j + 1] - f.vx[j]) * f.bond_dx[j] + (f.vy[j + 1] - f.vy[j]) * f.bond_dy[j]) / len;
        s.strain_rate_per_s[j] = closing / m.a0;
    }
    for (int c = 1; c + 1 < n; ++c) {
        const double d1x = f.bond_dx[c - 1], d1y = f.bond_dy[c - 1], d2x = f.bond_dx[c], d2y = f.bond_dy[c];
        const double turn = std::atan2(d1x * d2y - d1y * d2x, d1x * d2x + d1y * d2y);  // pi - gamma
        s.curvature_per_m[c] = 2.0 * std::abs(std::sin(0.5 * turn)) / (0.5 * (f.bond_len[c - 1] + f.bond_len[c]));
    }
    s.eps_T = sys.probe().eps_T;
    s.eps_max = sys.probe().eps_max;
    s.web_length_m = s.arc_m[n - 1];
    s.phi1_deg = st.phi1_rad * deg;
    const double phi0 = st.y[kPhi0];
    s.node0_polar_deg = phi0 * deg;
    // Take-off angle (Fig 12, P17): between the roll-1 tangent at node 0 (direction of travel) and
    // the line from node 0 to the node nearest 25% of the web length; positive away from the roll.
    const double target = 0.25 * s.web_length_m;
    int k = 1;
    for (int i = 1; i < n; ++i)
        if (std::abs(s.arc_m[i] - target) < std::abs(s.arc_m[k] - target)) k = i;
    const double ux = f.x[k] - f.x[0], uy = f.y[k] - f.y[0];
    const double tx = std::sin(phi0), ty = -std::cos(phi0);  // clockwise tangent
    const double rx = std::cos(phi0), ry = std::sin(phi0);   // outward normal
    s.takeoff_deg = std::atan2(ux * rx + uy * ry, ux * tx + uy * ty) * deg;
    s.releases = st.releases;
    s.attachments = st.attachments;
    s.roll1_angle_rad = st.roll1_angle_rad;
    s.roll2_angle_rad = st.roll2_angle_rad;
}

}  // namespace opendraw
