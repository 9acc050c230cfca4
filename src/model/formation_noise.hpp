// The seeded randomness of an ensemble member (P20, P21): the member's seed, a small fully
// specified generator (xoshiro256**, so that a member reproduces bit for bit on every platform),
// and the Ornstein-Uhlenbeck formation noise of the web entering at roll 1.
#pragma once

#include <cstdint>

#include "scene/scene.hpp"

namespace opendraw {

// Member i's seed, derived from the ensemble's (splitmix64 of both): what the ensemble report
// lists, and what `ensemble.member: i` with the same `ensemble.seed` uses again.
std::uint64_t member_seed(long long ensemble_seed, int member);

// xoshiro256** (Blackman & Vigna), seeded through splitmix64.
struct Random {
    std::uint64_t s[4] = {0, 0, 0, 0};
    explicit Random(std::uint64_t seed = 0);
    std::uint64_t next();
    double uniform();  // in (0, 1)
    double normal();   // standard normal, Box-Muller (the cosine branch only)
    template <class Ar>
    void fields(Ar& ar) {
        ar(s);
    }
};

// The entering web's noise as it stands (state: it travels with WebState).
struct FormationState {
    Random rng;
    double z_grammage = 0, z_modulus = 0, z_adhesion = 0;  // the OU processes, unit variance
    bool started = false;  // the first node draws z from the stationary law
    long clipped = 0;      // factors clipped to [0.5, 1.5]
    template <class Ar>
    void fields(Ar& ar) {
        ar(rng), ar(z_grammage), ar(z_modulus), ar(z_adhesion), ar(started), ar(clipped);
    }
};

struct MaterialFactors {
    double grammage = 1.0, modulus = 1.0, adhesion = 1.0;
};

// The factors of the next node to enter (a0 of material after the last): each chosen quantity's
// z_{k+1} = rho z_k + sqrt(1 - rho^2) xi, rho = exp(-a0 / correlation length), factor 1 + cv z
// clipped to [0.5, 1.5]. The other quantities' factors are exactly 1.
MaterialFactors next_material(const FormationNoise& noise, double a0_m, FormationState& state);

}  // namespace opendraw
