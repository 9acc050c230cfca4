#include "model/initial_state.hpp"

#include <cmath>
#include <numbers>

#include "boundary/events.hpp"
#include "boundary/free_nodes.hpp"

namespace opendraw {

WebState make_initial_state(const Model& m) {
    const int n = m.initial_nodes;
    const double a = m.alpha_rad;
    const double ux = std::sin(a), uy = -std::cos(a);  // web direction
    const double x0 = m.r1 * std::cos(a), y0 = m.r1 * std::sin(a);
    const double v1 = m.v1_at(0.0), v2 = m.v2_at(0.0);
    FreeNodes free;
    for (int i = 1; i + 1 < n; ++i) {
        const double v = v1 + (v2 - v1) * i / (n - 1.0);
        free.x.push_back(x0 + i * m.a0 * ux);
        free.y.push_back(y0 + i * m.a0 * uy);
        free.vx.push_back(v * ux);
        free.vy.push_back(v * uy);
    }
    WebState s;
    // Node n-1 sits where the tangent meets roll 2, at polar angle pi + alpha about its centre.
    s.y = free.pack(a, std::numbers::pi + a);
    const EnteringMaterial mat = entering_material(m, 0.0);
    s.node_density.assign(n, mat.density);
    s.node_adhesion.assign(n, mat.adhesion);
    s.bond_modulus.assign(n - 1, mat.modulus);
    s.bond_viscosity.assign(n - 1, mat.viscosity);
    s.phi1_rad = a;  // P5: phi1(0) = alpha
    return s;
}

}  // namespace opendraw
