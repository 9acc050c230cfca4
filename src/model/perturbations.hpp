// Perturbations in time (Sec 3.3): envelopes and the multipliers they apply to nominal values.
#pragma once

#include <vector>

#include "scene/scene.hpp"

namespace opendraw {

// Strength in [0, 1] of an envelope at time t (step, linear or exponential ramp in and out).
double envelope(RampShape shape, double start_s, double duration_s, double ramp_s, double t);

// Multiplier of the nominal value at strength s: linear in s for step/linear ramps; for the
// paper's exponential ramp (Fig 15, g = g0 e^{tau (t - t_i)}) it is factor^s.
double multiplier_at(RampShape shape, double factor, double strength);

class PerturbationSet {
public:
    explicit PerturbationSet(std::vector<Perturbation> items) : items_(std::move(items)) {}
    // Product of the multipliers of every perturbation of quantity q at time t (1 when none).
    double multiplier(PerturbedQuantity q, double t) const;
    // Largest multiplier q can reach during the run (for stability bounds).
    double max_multiplier(PerturbedQuantity q) const;
    bool any(PerturbedQuantity q) const;

private:
    std::vector<Perturbation> items_;
};

}  // namespace opendraw
