// The force terms of Sec 2.3-2.6, one file each. Each adds into frame.fx/fy; its Jacobian
// (add_*_jacobian, same file, for the implicit steppers) adds into a ForceJacobian.
#pragma once

#include "forces/force_jacobian.hpp"
#include "forces/web_frame.hpp"

namespace opendraw {

// Bond vectors r_{j+1} - r_j and lengths from the node positions, shared by the bond and bending terms.
void compute_bond_geometry(const WebFrame& f);

// P7, Eq. (5)+(6): Kelvin-Voigt bonds. Needs the frame's bond geometry.
void add_kelvin_voigt(const WebFrame& f, const double* stiffness_N_per_m, const double* damping_N_s_per_m,
                      double rest_length_m);
void add_kelvin_voigt_jacobian(const WebFrame& f, const double* stiffness_N_per_m, const double* damping_N_s_per_m,
                               double rest_length_m, ForceJacobian& J);

// P8 + P9, Eq. (7)-(9): bending moment kappa*theta and viscous moment c_vb*dtheta/dt at every node
// with two neighbours. kappa_c = kappa_num[c] / (l1 + l2), so that it carries the (1 + eps_c) of Eq. 8.
// Needs the frame's bond geometry. Either flag may be off; both off: do not call.
void add_bending(const WebFrame& f, const double* kappa_num, const double* viscous_coeff, bool elastic,
                 bool viscous);
// Also fills frame.moment as add_bending does.
void add_bending_jacobian(const WebFrame& f, const double* kappa_num, const double* viscous_coeff, bool elastic,
                          bool viscous, ForceJacobian& J);

// P10, Eq. (14): m_i g on nodes [first, last).
void add_gravity(const WebFrame& f, const double* mass_kg, double gx, double gy, int first, int last);

// P11, Eq. (15): -|f| e_t on free nodes, e_t along (r_{i+1} - r_{i-1}).
void add_air_friction(const WebFrame& f, double magnitude_N);
void add_air_friction_jacobian(const WebFrame& f, double magnitude_N, ForceJacobian& J);

// P12, Eq. (16): 1/2 rho v^2 c_d a0 W sin(angle to web) along the gust direction, on free nodes.
// amplitude_N = 1/2 rho v^2 c_d a0 W cos(2 pi f t) * envelope(t).
void add_air_gust(const WebFrame& f, double amplitude_N, double dir_x, double dir_y);
void add_air_gust_jacobian(const WebFrame& f, double amplitude_N, double dir_x, double dir_y, ForceJacobian& J);

// P13, Eq. (13): radial repulsion (A/r) e^{-d/r} on free nodes closer than factor*r to a roll centre.
void add_roll_contact(const WebFrame& f, double cx, double cy, double radius_m, double A, double factor);
void add_roll_contact_jacobian(const WebFrame& f, double cx, double cy, double radius_m, double A, double factor,
                               ForceJacobian& J);

}  // namespace opendraw
