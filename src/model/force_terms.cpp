#include "model/force_terms.hpp"

#include <cmath>
#include <numbers>

#include "forces/forces.hpp"

namespace opendraw {

namespace {

constexpr ForceTerm kTerms[] = {
    {"kelvin_voigt (P7, Eq. 5-6)", true, true, [](const Model&, const ForceInputs&) { return true; },
     [](const ForceInputs& in, const WebFrame& f) {
         add_kelvin_voigt(f, in.bond_stiffness_N_per_m, in.bond_damping_N_s_per_m, in.model.a0);
     },
     [](const ForceInputs& in, const WebFrame& f, ForceJacobian& J) {
         add_kelvin_voigt_jacobian(f, in.bond_stiffness_N_per_m, in.bond_damping_N_s_per_m, in.model.a0, J);
     }},
    {"bending (P8-P9, Eq. 7-9)", true, true,
     [](const Model& m, const ForceInputs&) { return m.bending || m.viscous_bending; },
     [](const ForceInputs& in, const WebFrame& f) {
         add_bending(f, in.kappa_num, in.viscous_bend, in.model.bending, in.model.viscous_bending);
     },
     [](const ForceInputs& in, const WebFrame& f, ForceJacobian& J) {
         add_bending_jacobian(f, in.kappa_num, in.viscous_bend, in.model.bending, in.model.viscous_bending, J);
     }},
    {"gravity (P10, Eq. 14)", true, true, [](const Model& m, const ForceInputs&) { return m.gravity; },
     [](const ForceInputs& in, const WebFrame& f) {
         add_gravity(f, in.mass_kg, in.model.gravity_x, in.model.gravity_y, 0, f.n);
     },
     nullptr},
    {"air_friction (P11, Eq. 15)", false, true, [](const Model& m, const ForceInputs&) { return m.air_friction; },
     [](const ForceInputs& in, const WebFrame& f) {
         add_air_friction(f, in.model.air_friction_N_per_m_per_speed * in.roll2_speed_m_per_s);
     },
     [](const ForceInputs& in, const WebFrame& f, ForceJacobian& J) {
         add_air_friction_jacobian(f, in.model.air_friction_N_per_m_per_speed * in.roll2_speed_m_per_s, J);
     }},
    {"air_gust (P12, Eq. 16)", false, true,
     [](const Model&, const ForceInputs& in) { return in.gust_amplitude_N != 0.0; },
     [](const ForceInputs& in, const WebFrame& f) {
         const double dir = in.model.gust.direction_deg * std::numbers::pi / 180.0;
         add_air_gust(f, in.gust_amplitude_N, std::cos(dir), std::sin(dir));
     },
     [](const ForceInputs& in, const WebFrame& f, ForceJacobian& J) {
         const double dir = in.model.gust.direction_deg * std::numbers::pi / 180.0;
         add_air_gust_jacobian(f, in.gust_amplitude_N, std::cos(dir), std::sin(dir), J);
     }},
    {"roll_contact (P13, Eq. 13)", false, true, [](const Model& m, const ForceInputs&) { return m.contact; },
     [](const ForceInputs& in, const WebFrame& f) {
         const Model& m = in.model;
         add_roll_contact(f, 0.0, 0.0, m.r1, m.contact_A1, m.contact_radius_factor);
         add_roll_contact(f, m.L, 0.0, m.r2, m.contact_A2, m.contact_radius_factor);
     },
     [](const ForceInputs& in, const WebFrame& f, ForceJacobian& J) {
         const Model& m = in.model;
         add_roll_contact_jacobian(f, 0.0, 0.0, m.r1, m.contact_A1, m.contact_radius_factor, J);
         add_roll_contact_jacobian(f, m.L, 0.0, m.r2, m.contact_A2, m.contact_radius_factor, J);
     }},
};

}  // namespace

std::span<const ForceTerm> force_terms() { return kTerms; }

}  // namespace opendraw
