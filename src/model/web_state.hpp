// The evolving state of the web (MuJoCo's mjData role): the packed ODE vector plus the
// Lagrangian material each node and bond carries (P6) and the event counters.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/formation_noise.hpp"

namespace opendraw {

// Packed ODE state for n nodes (k = n - 2 free ones, P4):
//   [phi0, psi_end, x_1..x_k, y_1..y_k, vx_1..vx_k, vy_1..vy_k]
// phi0 = polar angle of node 0 about roll 1's centre, psi_end = polar angle of node n-1 about
// roll 2's centre; the end nodes' positions and velocities follow from the rolls.
struct PackedLayout {
    int free_nodes;
    int dim() const { return 2 + 4 * free_nodes; }
    int x() const { return 2; }
    int y() const { return 2 + free_nodes; }
    int vx() const { return 2 + 2 * free_nodes; }
    int vy() const { return 2 + 3 * free_nodes; }
};
inline constexpr int kPhi0 = 0;
inline constexpr int kPsiEnd = 1;

struct WebState {
    double t = 0.0;
    Eigen::VectorXd y;
    std::vector<double> node_density;   // rho_i [kg/m^3], grammage / T (P6)
    std::vector<double> node_adhesion;  // roll-1 adhesion the node brought onto roll 1 [N/m]
    std::vector<double> bond_modulus;   // E of bond (i, i+1) [Pa]
    std::vector<double> bond_viscosity; // nu of bond (i, i+1) [m^2/s]
    long releases = 0;                  // from roll 1
    long attachments = 0;               // to roll 2
    long roll2_releases = 0;
    double phi1_rad = 0.0;              // polar angle of node 0 at the last release (P5)
    double roll1_angle_rad = 0.0;       // rotation of the roll surfaces since t = 0 (for pictures)
    double roll2_angle_rad = 0.0;
    FormationState formation;           // the entering web's noise (P20), when the model has any

    int nodes() const { return static_cast<int>(node_density.size()); }
    template <class Ar>
    void fields(Ar& ar) {
        ar(t), ar(y), ar(node_density), ar(node_adhesion), ar(bond_modulus), ar(bond_viscosity), ar(releases);
        ar(attachments), ar(roll2_releases), ar(phi1_rad), ar(roll1_angle_rad), ar(roll2_angle_rad), ar(formation);
    }
    PackedLayout layout() const { return PackedLayout{nodes() - 2}; }
};

}  // namespace opendraw
