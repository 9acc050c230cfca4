// The model's force terms as one list (P7-P13): each entry says its force, its Jacobian, whether
// it is linear in the velocities, and whether the scene switched it off. OpenDrawSystem's
// derivative, its event frames and its Jacobian assembly walk this list; a new term is one file
// in src/forces/ and one entry here (docs/architecture.md).
#pragma once

#include <span>

#include "forces/force_jacobian.hpp"
#include "forces/web_frame.hpp"
#include "model/model.hpp"

namespace opendraw {

// What a term reads besides the frame: the model, the instant's time-dependent amplitudes, and
// the per-node and per-bond material arrays (each offset to the frame's first node).
struct ForceInputs {
    const Model& model;
    double roll2_speed_m_per_s;  // v2(t): the air friction's speed
    double gust_amplitude_N;     // 0 when no gust blows at t
    const double* bond_stiffness_N_per_m;
    const double* bond_damping_N_s_per_m;
    const double* kappa_num;
    const double* viscous_bend;
    const double* mass_kg;
};

struct ForceTerm {
    const char* name;
    // Chain terms act through bonds and moments and reach the end nodes on the rolls, so they also
    // make the three-node frames that give the end nodes' forces for event location; the others
    // act on free nodes only.
    bool acts_on_end_nodes;
    // Affine in the node velocities: the damping parts are linear in them, the other terms do not
    // depend on them (what a splitting integrator would treat implicitly).
    bool linear_in_velocity;
    bool (*enabled)(const Model&, const ForceInputs&);
    void (*add)(const ForceInputs&, const WebFrame&);
    void (*add_jacobian)(const ForceInputs&, const WebFrame&, ForceJacobian&);  // nullptr: no state dependence
};

// In the order the forces are summed (the order fixes the rounding of every run).
std::span<const ForceTerm> force_terms();

}  // namespace opendraw
