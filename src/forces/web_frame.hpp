// One instant of the web as the force terms see it: node positions and velocities of all n nodes
// (ends included), per-bond geometry filled by the Kelvin-Voigt pass, and force accumulators.
// Plain pointers into buffers owned by the system, so a force evaluation allocates nothing.
#pragma once

namespace opendraw {

struct WebFrame {
    int n = 0;
    const double* x = nullptr;
    const double* y = nullptr;
    const double* vx = nullptr;
    const double* vy = nullptr;
    double* bond_dx = nullptr;  // r_{j+1} - r_j
    double* bond_dy = nullptr;
    double* bond_len = nullptr;
    double* fx = nullptr;
    double* fy = nullptr;
    double* moment = nullptr;   // per node, work space of the bending term
};

}  // namespace opendraw
