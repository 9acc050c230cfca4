#include "model/continuum_law.hpp"

#include <cmath>

namespace opendraw {

ContinuumLaw ContinuumLaw::of(const Scene& sc, double length_m) {
    const double v2 = sc.machine.speed_m_per_s, v1 = v2 / (1 + sc.machine.draw);
    const double k = (sc.web.youngs_modulus_Pa / sc.web.density_kg_per_m3 - v2 * v2) / (sc.web.viscosity_m2_per_s * v2);
    return {k, sc.machine.draw, length_m, v1, v2};
}

double ContinuumLaw::strain(double x) const {
    return draw * (1 - std::exp(-k_per_m * x)) / (1 - std::exp(-k_per_m * length_m));
}

double ContinuumLaw::strain_percent(double x) const {
    return 100 * draw * (1 - std::exp(-k_per_m * x)) / (1 - std::exp(-k_per_m * length_m));
}

double ContinuumLaw::strain_rate_per_s(double x) const {
    return k_per_m * (v2_m_per_s - v1_m_per_s) * std::exp(-k_per_m * x) / (1 - std::exp(-k_per_m * length_m));
}

}  // namespace opendraw
