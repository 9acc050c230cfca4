// Static parameters of an open-draw run, derived once from the Scene (MuJoCo's mjModel role).
// Nothing here changes while the web evolves; the evolving state is WebState.
#pragma once

#include <cstdint>

#include "model/perturbations.hpp"
#include "scene/scene.hpp"

namespace opendraw {

struct Model {
    // Geometry (P1, P3).
    double L = 0, r1 = 0, r2 = 0;
    double alpha_rad = 0;        // initial release angle, arccos((r1 + r2)/L)
    double a0 = 0;               // rest spacing of nodes
    double roll1_chord_rad = 0;  // polar step between nodes on roll 1: 2 asin(a0 / (2 r1))
    int initial_nodes = 0;

    // Nominal material (per node/bond values are in WebState).
    double thickness_m = 0, width_m = 0;
    double density_kg_per_m3 = 0, youngs_modulus_Pa = 0, viscosity_m2_per_s = 0;
    double roll1_adhesion_N_per_m = 0, roll2_adhesion_N_per_m = 0;
    TakeUp take_up = TakeUp::any_node;  // P15
    double break_strain = 0;

    // Machine.
    double speed_m_per_s = 0, draw = 0;

    // Force terms; a switched-off term and a zero coefficient both mean "not evaluated".
    bool bending = false, viscous_bending = false, gravity = false, air_friction = false, contact = false;
    double gravity_x = 0, gravity_y = 0;      // g (sin theta, cos theta) with the sign of Eq. 14 applied
    double air_friction_N_per_m_per_speed = 0;  // 2 eta / T * a0 W: times v2 gives |f_fric| (Eq. 15)
    double contact_radius_factor = 0;
    double contact_A1 = 0, contact_A2 = 0;    // A of Eq. 13 for each roll
    AirGust gust;
    bool gust_on = false;

    PerturbationSet perturbations{{}};

    // An ensemble member's seeded perturbations (P20, P21): formation noise of the entering web
    // and a relative jitter of the initial positions, both from the member's seed.
    FormationNoise formation;
    double initial_jitter = 0.0;
    std::uint64_t member_seed = 0;

    // Roll speeds at time t (P2), with draw and speed perturbations applied.
    double v2_at(double t) const {
        return speed_m_per_s * perturbations.multiplier(PerturbedQuantity::machine_speed, t);
    }
    double draw_at(double t) const { return draw * perturbations.multiplier(PerturbedQuantity::draw, t); }
    double v1_at(double t) const { return v2_at(t) / (1.0 + draw_at(t)); }
};

Model make_model(const Scene& scene);

// Fewest nodes at which a node on roll 1 stays there against its own centrifugal force at the
// nominal speed: m0 v1^2 / r1 < W_a' W with m0 = rho a0 T W (P14 compares a per-node force with
// a per-width adhesion, so coarse webs fly off fast rolls). 3 when adhesion is infinite.
int min_nodes_to_adhere(const Scene& scene);
// The roll-2 adhesion (per width) below which the node on roll 2 leaves it by its centrifugal
// force alone, rho T a0 v2^2 / r2: each new end node would leave at once.
double min_roll2_adhesion_N_per_m(const Scene& scene);

}  // namespace opendraw
