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
    if (m.formation.active()) {
        // The initial web's nodes entered oldest first: node n-1, then towards node 0; bond j
        // carries the material of its upstream node j (as a release creates it).
        s.formation.rng = Random(m.member_seed ^ 0x6A09E667F3BCC909ull);
        for (int i = n - 1; i >= 0; --i) {
            const MaterialFactors f = next_material(m.formation, m.a0, s.formation);
            s.node_density[i] *= f.grammage;
            s.node_adhesion[i] *= f.adhesion;
            if (i < n - 1) s.bond_modulus[i] *= f.modulus;
        }
    }
    if (m.initial_jitter > 0.0) {
        // P21's sensitivity probe: each free node's position moved by a relative jitter * xi.
        Random rng(m.member_seed ^ 0xBB67AE8584CAA73Bull);
        const PackedLayout lay = s.layout();
        for (int i = 0; i < lay.free_nodes; ++i)
            for (const int c : {lay.x(), lay.y()}) s.y[c + i] *= 1.0 + m.initial_jitter * rng.normal();
    }
    return s;
}

}  // namespace opendraw
