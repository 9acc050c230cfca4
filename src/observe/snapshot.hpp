// What observers see of the web at one output instant: positions, per-bond strain and strain
// rate, per-node curvature and arc length, and the scalar observables of P17. Built from the
// system's last evaluation; observers never call into the physics.
#pragma once

#include <vector>

namespace opendraw {

class OpenDrawSystem;

struct Snapshot {
    double t_s = 0;
    int nodes = 0;
    std::vector<double> x_m, y_m;             // all nodes, 0 on roll 1 .. n-1 on roll 2
    std::vector<double> arc_m;                // arc length from node 0 to each node
    std::vector<double> strain;               // per bond (i, i+1): l / a0 - 1
    std::vector<double> strain_rate_per_s;    // per bond: (dl/dt) / a0
    std::vector<double> curvature_per_m;      // per node: 2 cos(gamma/2) / mean(l) (P17), 0 at the ends
    double eps_T = 0, eps_max = 0;
    double phi1_deg = 0, takeoff_deg = 0, web_length_m = 0;
    double node0_polar_deg = 0;
    long releases = 0, attachments = 0;
    double roll1_angle_rad = 0, roll2_angle_rad = 0;  // roll rotation since t = 0 (roll 1 clockwise: negative)
    std::vector<double> vx_m_per_s, vy_m_per_s;        // all nodes' velocities
    double v1_m_per_s = 0, v2_m_per_s = 0;             // the rolls' surface speeds
    // P14 at node 0: the normal force pulling it off roll 1 (with the centrifugal term) and its
    // adhesion limit W_a' W; it releases when the first exceeds the second.
    double roll1_normal_force_N = 0, roll1_adhesion_limit_N = 0;
    template <class Ar>
    void fields(Ar& ar) {
        ar(t_s), ar(nodes), ar(x_m), ar(y_m), ar(arc_m), ar(strain), ar(strain_rate_per_s), ar(curvature_per_m);
        ar(eps_T), ar(eps_max), ar(phi1_deg), ar(takeoff_deg), ar(web_length_m), ar(node0_polar_deg), ar(releases);
        ar(attachments), ar(roll1_angle_rad), ar(roll2_angle_rad), ar(vx_m_per_s), ar(vy_m_per_s), ar(v1_m_per_s);
        ar(v2_m_per_s), ar(roll1_normal_force_N), ar(roll1_adhesion_limit_N);
    }
};

// Requires that sys.derivative() was last called on the state at time t.
void take_snapshot(const OpenDrawSystem& sys, double t, Snapshot& out);

}  // namespace opendraw
