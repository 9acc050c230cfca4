// The Appendix buckling experiment (P19): N nodes on the x axis compressed to (1 - eps) a0,
// ends fixed, only bonds and bending acting; solved for the static buckled equilibrium.
#pragma once

#include "scene/scene.hpp"

namespace opendraw {

struct BucklingResult {
    double Fx_N = 0;          // axial load: minus the x force the beam exerts on node 0 (positive in compression)
    double yR_m2 = 0;            // centre offset y times R = a0 / (2 cos(gamma/2)) (Table 2)
    double yR_actual_arm_m2 = 0; // the same with R from the actual arm length
    double centre_offset_m = 0;
    double residual_N = 0;    // largest force left on a free node
    int newton_iterations = 0;
    long force_evaluations = 0;
    bool converged = false;
};

BucklingResult solve_buckling(const Scene& scene);

}  // namespace opendraw
