#include <cmath>

#include "boundary/events.hpp"
#include "boundary/free_nodes.hpp"
#include "boundary/rolls.hpp"

namespace opendraw {

EnteringMaterial entering_material(const Model& m, double t) {
    const PerturbationSet& p = m.perturbations;
    return {m.density_kg_per_m3 * p.multiplier(PerturbedQuantity::grammage, t),
            m.roll1_adhesion_N_per_m * p.multiplier(PerturbedQuantity::adhesion_roll1, t),
            m.youngs_modulus_Pa * p.multiplier(PerturbedQuantity::youngs_modulus, t),
            m.viscosity_m2_per_s * p.multiplier(PerturbedQuantity::viscosity, t)};
}

void release_from_roll1(const Model& m, WebState& s, double t) {
    FreeNodes free = FreeNodes::from(s.y, s.layout());
    const double phi0 = s.y[kPhi0];
    const Vec2 r = on_roll1(m.r1, phi0);
    const Vec2 v = roll1_surface_velocity(m.v1_at(t), phi0);
    free.x.insert(free.x.begin(), r.x);
    free.y.insert(free.y.begin(), r.y);
    free.vx.insert(free.vx.begin(), v.x);
    free.vy.insert(free.vy.begin(), v.y);
    s.y = free.pack(phi0 + m.roll1_chord_rad, s.y[kPsiEnd]);

    const EnteringMaterial mat = entering_material(m, t);
    // P20: factors of exactly 1 without noise, so the noiseless run is unchanged to the bit.
    const MaterialFactors noise = next_material(m.formation, m.a0, s.formation);
    s.node_density.insert(s.node_density.begin(), mat.density * noise.grammage);
    s.node_adhesion.insert(s.node_adhesion.begin(), mat.adhesion * noise.adhesion);
    s.bond_modulus.insert(s.bond_modulus.begin(), mat.modulus * noise.modulus);
    s.bond_viscosity.insert(s.bond_viscosity.begin(), mat.viscosity);

    s.releases += 1;
    s.phi1_rad = phi0;  // P5
}

void release_from_roll2(const Model& m, WebState& s, double t, double last_bond_length_m) {
    FreeNodes free = FreeNodes::from(s.y, s.layout());
    const double psi = s.y[kPsiEnd];
    const Vec2 r = on_roll2(m.L, m.r2, psi);
    const Vec2 v = roll2_surface_velocity(m.v2_at(t), psi);
    free.x.push_back(r.x);
    free.y.push_back(r.y);
    free.vx.push_back(v.x);
    free.vy.push_back(v.y);
    const double chord = std::min(last_bond_length_m, 2.0 * m.r2);
    s.y = free.pack(s.y[kPhi0], psi + 2.0 * std::asin(chord / (2.0 * m.r2)));
    s.node_density.push_back(s.node_density.back());
    s.node_adhesion.push_back(s.node_adhesion.back());
    s.bond_modulus.push_back(s.bond_modulus.back());
    s.bond_viscosity.push_back(s.bond_viscosity.back());
    s.roll2_releases += 1;
}

}  // namespace opendraw
