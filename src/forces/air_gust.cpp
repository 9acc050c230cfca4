#include <cmath>

#include "forces/forces.hpp"

namespace opendraw {

// P12 / Eq. (16): f = 1/2 rho_air v^2 c_d a0 W sin(vartheta) cos(2 pi nu t) e_v, vartheta the angle
// between the air flow and the local web tangent.
void add_air_gust(const WebFrame& f, double amplitude, double dir_x, double dir_y) {
    for (int i = 1; i + 1 < f.n; ++i) {
        const double tx = f.x[i + 1] - f.x[i - 1], ty = f.y[i + 1] - f.y[i - 1];
        const double sin_angle = std::abs(tx * dir_y - ty * dir_x) / std::sqrt(tx * tx + ty * ty);
        f.fx[i] += amplitude * sin_angle * dir_x;
        f.fy[i] += amplitude * sin_angle * dir_y;
    }
}

// d/dt of amplitude |t x e_v| / |t| e_v, t = r_{i+1} - r_{i-1}: e_v times
// sign(t x e_v) (e_v,y, -e_v,x) / |t| - |t x e_v| t / |t|^3.
void add_air_gust_jacobian(const WebFrame& f, double amplitude, double dir_x, double dir_y, ForceJacobian& J) {
    for (int i = 1; i + 1 < f.n; ++i) {
        const double tx = f.x[i + 1] - f.x[i - 1], ty = f.y[i + 1] - f.y[i - 1];
        const double cross = tx * dir_y - ty * dir_x, len = std::sqrt(tx * tx + ty * ty);
        const double sign = cross > 0.0 ? 1.0 : cross < 0.0 ? -1.0 : 0.0;
        const double len3 = len * len * len;
        const double gx = sign * dir_y / len - std::abs(cross) * tx / len3;
        const double gy = -sign * dir_x / len - std::abs(cross) * ty / len3;
        const double A[4] = {amplitude * dir_x * gx, amplitude * dir_x * gy, amplitude * dir_y * gx, amplitude * dir_y * gy};
        add_block(J.q(i, i + 1), 1.0, A);
        add_block(J.q(i, i - 1), -1.0, A);
    }
}

}  // namespace opendraw
