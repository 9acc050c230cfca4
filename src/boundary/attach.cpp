#include <cmath>

#include "boundary/events.hpp"
#include "boundary/free_nodes.hpp"

namespace opendraw {

void attach_to_roll2(const Model& m, WebState& s, double /*t*/, int node) {
    FreeNodes free = FreeNodes::from(s.y, s.layout());
    const int idx = node - 1;  // index among the free nodes
    const double psi = std::atan2(free.y[idx], free.x[idx] - m.L);
    for (auto* v : {&free.x, &free.y, &free.vx, &free.vy}) v->resize(idx);
    s.y = free.pack(s.y[kPhi0], psi);
    const int n = node + 1;
    s.node_density.resize(n);
    s.node_adhesion.resize(n);
    s.bond_modulus.resize(n - 1);
    s.bond_viscosity.resize(n - 1);
    s.attachments += 1;
}

}  // namespace opendraw
