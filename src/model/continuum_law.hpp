// P18, the continuum steady state of the draw (the paper's Fig 8-9): the strain along the free web
// eps(x) = draw (1 - e^{-kx}) / (1 - e^{-kL}), k = (E/rho - v2^2) / (nu v2), x the arc length from
// the release point, and its material rate v1 d(eps)/dx. What the plots and the tests compare the
// particle model with.
#pragma once

#include "scene/scene.hpp"

namespace opendraw {

struct ContinuumLaw {
    double k_per_m, draw, length_m, v1_m_per_s, v2_m_per_s;

    // On a free web of `length_m` (the profile's own), with the scene's nominal material and speeds.
    static ContinuumLaw of(const Scene& scene, double length_m);
    double strain(double x_m) const;
    double strain_percent(double x_m) const;  // 100 eps(x), as the figures plot it
    double strain_rate_per_s(double x_m) const;
};

}  // namespace opendraw
