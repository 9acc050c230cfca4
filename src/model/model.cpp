#include "model/model.hpp"

#include <algorithm>
#include <cmath>

#include "model/formation_noise.hpp"

namespace opendraw {

Model make_model(const Scene& s) {
    Model m;
    m.L = s.geometry.center_distance_m;
    m.r1 = s.geometry.roll1_radius_m;
    m.r2 = s.geometry.roll2_radius_m;
    m.alpha_rad = std::acos((m.r1 + m.r2) / m.L);                 // P3
    const double free_length = (m.r1 + m.r2) * std::tan(m.alpha_rad);  // L_w(0)
    m.initial_nodes = s.numerics.nodes;
    m.a0 = free_length / (m.initial_nodes - 1);
    m.roll1_chord_rad = 2.0 * std::asin(m.a0 / (2.0 * m.r1));     // P14

    m.thickness_m = s.web.thickness_m;
    m.width_m = s.web.width_m;
    m.density_kg_per_m3 = s.web.density_kg_per_m3;
    m.youngs_modulus_Pa = s.web.youngs_modulus_Pa;
    m.viscosity_m2_per_s = s.web.viscosity_m2_per_s;
    m.roll1_adhesion_N_per_m = s.adhesion.roll1_N_per_m;
    m.roll2_adhesion_N_per_m = s.adhesion.roll2_N_per_m;
    m.take_up = s.boundary.take_up;
    m.formation = s.ensemble.formation;
    m.initial_jitter = s.ensemble.initial_jitter;
    m.member_seed = opendraw::member_seed(s.ensemble.seed, std::max(0, s.ensemble.member));
    m.break_strain = s.web.break_strain;

    m.speed_m_per_s = s.machine.speed_m_per_s;
    m.draw = s.machine.draw;

    const Forces& f = s.forces;
    m.bending = f.bending;
    m.viscous_bending = f.viscous_bending;
    m.gravity = f.gravity && f.gravity_m_per_s2 > 0.0;
    const double theta = s.geometry.machine_angle_rad;
    m.gravity_x = -f.gravity_m_per_s2 * std::sin(theta);  // Eq. 14
    m.gravity_y = -f.gravity_m_per_s2 * std::cos(theta);
    m.air_friction_N_per_m_per_speed = 2.0 * f.air_viscosity_Pa_s / m.thickness_m * m.a0 * m.width_m;
    m.air_friction = f.air_friction && m.air_friction_N_per_m_per_speed > 0.0;
    m.contact_radius_factor = f.contact_radius_factor;
    // Eq. 13: A = (r / e^-1) E W T draw. A negative draw would make the wall attract, so the
    // magnitude of the draw sets the scale.
    const double ewt_draw = m.youngs_modulus_Pa * m.width_m * m.thickness_m * std::abs(m.draw);
    m.contact_A1 = m.r1 / std::exp(-1.0) * ewt_draw;
    m.contact_A2 = m.r2 / std::exp(-1.0) * ewt_draw;
    m.contact = f.contact && ewt_draw > 0.0;
    m.gust = f.air_gust;
    m.gust_on = f.air_gust.speed_m_per_s > 0.0 && f.air_gust.drag_coefficient > 0.0;

    m.perturbations = PerturbationSet(s.perturbations);
    return m;
}

int min_nodes_to_adhere(const Scene& s) {
    if (!std::isfinite(s.adhesion.roll1_N_per_m)) return 3;
    const Geometry& g = s.geometry;
    const double alpha = std::acos((g.roll1_radius_m + g.roll2_radius_m) / g.center_distance_m);
    const double free_length = (g.roll1_radius_m + g.roll2_radius_m) * std::tan(alpha);
    const double v1 = s.machine.speed_m_per_s / (1.0 + s.machine.draw);
    const WebMaterial& w = s.web;
    const double force_per_metre_of_spacing = w.density_kg_per_m3 * w.thickness_m * w.width_m * v1 * v1 / g.roll1_radius_m;
    const double a0_max = s.adhesion.roll1_N_per_m * w.width_m / force_per_metre_of_spacing;
    return std::max(3, static_cast<int>(std::floor(free_length / a0_max)) + 2);
}

double min_roll2_adhesion_N_per_m(const Scene& s) {
    const Geometry& g = s.geometry;
    const double alpha = std::acos((g.roll1_radius_m + g.roll2_radius_m) / g.center_distance_m);
    const double free_length = (g.roll1_radius_m + g.roll2_radius_m) * std::tan(alpha);
    const double a0 = free_length / (s.numerics.nodes - 1);
    const double v2 = s.machine.speed_m_per_s;
    const WebMaterial& w = s.web;
    return w.density_kg_per_m3 * w.thickness_m * a0 * v2 * v2 / g.roll2_radius_m;
}

}  // namespace opendraw
