// Topology changes of the web (Sec 2.7): release from roll 1 (P14), attach to roll 2 (P15) and
// the mirror release from roll 2 when its adhesion is finite. Each edits the packed state and the
// Lagrangian material arrays; the system rebuilds its coefficients afterwards.
#pragma once

#include "model/model.hpp"
#include "model/web_state.hpp"

namespace opendraw {

// Node 0 becomes free with its current position and the surface velocity; a new node 0 is
// created a chord a0 upstream, carrying the material entering now (P6, P14).
void release_from_roll1(const Model& model, WebState& state, double t);

// Free node `node` (1..n-2) has come within r2 of roll 2's centre: it is put on the surface, takes
// the surface velocity, and every node downstream of it is dropped (P15).
void attach_to_roll2(const Model& model, WebState& state, double t, int node);

// Mirror of P14 at roll 2: node n-1 becomes free; a new end node is placed downstream on roll 2 at
// the chord of the released bond's current length, with that bond's material.
void release_from_roll2(const Model& model, WebState& state, double t, double last_bond_length_m);

// Material of a node or bond created at roll 1 at time t (P6): nominal values times the active
// material perturbations.
struct EnteringMaterial {
    double density, adhesion, modulus, viscosity;
};
EnteringMaterial entering_material(const Model& model, double t);

}  // namespace opendraw
