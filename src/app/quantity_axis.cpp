#include "app/quantity_axis.hpp"

#include <map>

namespace opendraw {

Axis axis_of(const std::string& name) {
    static const std::map<std::string, Axis> known = {
        {"eps_T", {"total strain ε_{T} (%)", 100}},
        {"eps_max", {"largest strain ε_{max} (%)", 100}},
        {"phi1_deg", {"release angle φ_{1} (°)", 1}},
        {"takeoff_deg", {"take-off angle φ (°)", 1}},
        {"web_length_m", {"free web length (m)", 1}},
        {"nodes", {"free nodes", 1}},
        {"t_end_s", {"end time (s)", 1}},
        {"eps_T_final", {"ε_{T} at the end (%)", 100}},
        {"eps_T_max", {"largest ε_{T} (%)", 100}},
        {"eps_T_tail_mean", {"ε_{T}, mean over the run's tail (%)", 100}},
        {"eps_max_peak", {"peak strain ε_{max} (%)", 100}},
        {"phi1_deg_final", {"release angle φ_{1} at the end (°)", 1}},
        {"phi1_deg_tail_mean", {"φ_{1}, mean over the run's tail (°)", 1}},
        {"takeoff_deg_final", {"take-off angle φ at the end (°)", 1}},
        {"web_length_m_final", {"free web length at the end (m)", 1}},
        {"web_length_m_max", {"longest free web (m)", 1}},
        {"nodes_final", {"free nodes at the end", 1}},
        {"releases", {"releases", 1}},
        {"break_time_s", {"break time (s)", 1}},
        {"machine.speed_m_per_min", {"machine speed v_{2} (m/min)", 1}},
        {"machine.draw", {"draw (%)", 100}},
        {"web.youngs_modulus_Pa", {"Young's modulus E (10^{7} Pa)", 1e-7}},
        {"web.density_kg_per_m3", {"density ρ (kg/m^{3})", 1}},
        {"web.viscosity_m2_per_s", {"viscosity ν (m^{2}/s)", 1}},
        {"adhesion.roll1_J_per_m2", {"adhesion W_{a}' of roll 1 (J/m^{2})", 1}},
        {"numerics.nodes", {"nodes N", 1}},
    };
    const auto it = known.find(name);
    return it == known.end() ? Axis{name, 1} : it->second;
}

}  // namespace opendraw
