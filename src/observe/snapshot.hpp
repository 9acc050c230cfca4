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
    template <class Ar>
    void fields(Ar& ar) {
        ar(t_s), ar(nodes), ar(x_m), ar(y_m), ar(arc_m), ar(strain), ar(strain_rate_per_s), ar(curvature_per_m);
        ar(eps_T), ar(eps_max), ar(phi1_deg), ar(takeoff_deg), ar(web_length_m), ar(node0_polar_deg), ar(releases);
        ar(attachments), ar(roll1_angle_rad), ar(roll2_angle_rad);
    }
};

// Requires that sys.derivative() was last called on the state at time t.
void take_snapshot(const OpenDrawSystem& sys, double t, Snapshot& out);

}  // namespace opendraw
