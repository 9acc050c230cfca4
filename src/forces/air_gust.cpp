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

}  // namespace opendraw
