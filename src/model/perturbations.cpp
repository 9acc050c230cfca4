#include "model/perturbations.hpp"

#include <algorithm>
#include <cmath>

namespace opendraw {

double envelope(RampShape shape, double start_s, double duration_s, double ramp_s, double t) {
    if (t < start_s) return 0.0;
    const double ramp_out_s = start_s + duration_s;
    if (shape == RampShape::step || ramp_s <= 0.0) return t < ramp_out_s ? 1.0 : 0.0;
    if (t < start_s + ramp_s && t < ramp_out_s) return (t - start_s) / ramp_s;
    if (t < ramp_out_s) return 1.0;
    // The ramp-out starts from wherever the ramp-in had got to (a hold shorter than the ramp).
    const double reached = std::min(1.0, duration_s / ramp_s);
    const double out = (t - ramp_out_s) / ramp_s;
    return out >= 1.0 ? 0.0 : reached * (1.0 - out);
}

double multiplier_at(RampShape shape, double factor, double strength) {
    if (strength <= 0.0) return 1.0;
    if (shape == RampShape::exponential) return std::pow(factor, strength);
    return 1.0 + (factor - 1.0) * strength;
}

double PerturbationSet::multiplier(PerturbedQuantity q, double t) const {
    double m = 1.0;
    for (const Perturbation& p : items_) {
        if (p.quantity != q) continue;
        m *= multiplier_at(p.shape, p.factor, envelope(p.shape, p.start_s, p.duration_s, p.ramp_s, t));
    }
    return m;
}

double PerturbationSet::max_multiplier(PerturbedQuantity q) const {
    double m = 1.0;
    for (const Perturbation& p : items_)
        if (p.quantity == q) m *= std::max(1.0, p.factor);
    return m;
}

bool PerturbationSet::any(PerturbedQuantity q) const {
    return std::any_of(items_.begin(), items_.end(),
                       [q](const Perturbation& p) { return p.quantity == q; });
}

}  // namespace opendraw
