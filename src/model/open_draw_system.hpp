// The open-draw web as an ODE system: sums the enabled force terms (P7-P13), keeps the end nodes
// on their rolls (P4) and probes the release / attach conditions (P14, P15) at every evaluation.
#pragma once

#include <vector>

#include "forces/force_jacobian.hpp"
#include "forces/web_frame.hpp"
#include "integrate/ode_system.hpp"
#include "model/force_terms.hpp"
#include "model/model.hpp"
#include "model/web_state.hpp"

namespace opendraw {

// Event and observable quantities of the last evaluated state.
struct Probe {
    double roll1_normal_force_N = 0;  // F_n of P14 on node 0
    double roll1_threshold_N = 0;     // W_a' W of node 0's material
    double roll2_normal_force_N = 0;
    double roll2_threshold_N = 0;
    int attach_node = -1;             // most upstream free node inside roll 2, or -1
    double attach_margin_m = -1;      // r2 - distance of the nearest free node to roll 2's centre
    double eps_T = 0;                 // P17
    double eps_max = 0;
    int eps_max_bond = 0;
    bool finite = true;
    int first_nonfinite_node = -1;
    bool release1() const { return roll1_normal_force_N > roll1_threshold_N; }
    bool release2() const { return roll2_normal_force_N > roll2_threshold_N; }
    bool any_event() const { return release1() || release2() || attach_node >= 0; }
};

class OpenDrawSystem final : public OdeSystem {
public:
    OpenDrawSystem(const Model& model, WebState& state);

    void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) override;
    bool event_pending() const override { return probe_.any_event(); }
    double event_margin() const override;
    // The margins from the forces on the end nodes alone (three-node frames at each end), equal to
    // the bit to those of derivative(), in a tenth of its time at N = 160 (a fifth at N = 40).
    double event_margin_at(double t, const Eigen::VectorXd& y, Eigen::VectorXd& work) override;
    // An eighth of the release interval a0 / v2 (see the definition).
    double max_step_s() const override;
    // P15 between step ends: the deepest point of the first free node's path into roll 2.
    double event_inside_step(double H, const Eigen::VectorXd& y0, const Eigen::VectorXd& y1) const override;
    // Through the roll speeds (speed and draw perturbations) and the gust only.
    bool depends_on_time() const override;
    BandStructure band_structure() const override;
    SecondOrderStructure second_order_structure() const override;
    // Analytic, term by term (forces/*_jacobian); leaves the frame at (t, y) and the probe as it was.
    bool second_order_jacobian(double t, const Eigen::VectorXd& y, BandMatrix& K, BandMatrix& C,
                               std::vector<Eigen::VectorXd>& other_columns) override;
    Eigen::VectorXd state_scales(const Eigen::VectorXd& y) const override;

    // Recompute per-node and per-bond coefficients after the node count or material changed.
    void rebuild();
    // Apply every pending event of the last probe at time t to the state (attach before release).
    // Returns true if the topology changed; the caller re-evaluates the derivative.
    bool apply_events(double t);

    // Largest strain and finiteness of the last evaluated state: for the run loop once per macro
    // step, not for every substep (probe().eps_max and .finite are stale until called).
    void update_health();
    const Probe& probe() const { return probe_; }
    // The t of the last derivative() call (a checkpoint repeats that call on resume, so that the
    // probe and the snapshot arrays are those of the uninterrupted run to the bit).
    double last_derivative_t() const { return last_derivative_t_; }
    // Positions/velocities of all nodes of the last evaluated state, and its bond geometry.
    const WebFrame& frame() const { return frame_; }
    const Model& model() const { return model_; }
    const WebState& state() const { return state_; }

private:
    void unpack(double t, const Eigen::VectorXd& y);
    void probe_events(double t, const Eigen::VectorXd& y);
    // The frame of nodes first .. first + count - 1, over the same buffers.
    WebFrame sub_frame(int first, int count) const;
    // A frame's forces (nodes first .. first + f.n - 1) zeroed, then its bond geometry and the
    // terms that act on the end nodes too: Kelvin-Voigt, bending, gravity (P14's sum).
    void add_chain_forces(const WebFrame& f, int first, double t);
    ForceInputs force_inputs(double t, int first) const;
    // P12's amplitude at t (0 when the gust is off or outside its envelope).
    double gust_amplitude_N(double t) const;

    const Model& model_;
    WebState& state_;
    int n_ = 0;
    // Coefficients of the current topology.
    std::vector<double> mass_, inv_mass_, bond_stiffness_, bond_damping_, kappa_num_, viscous_bend_;
    // Work buffers of one evaluation.
    std::vector<double> x_, y_, vx_, vy_, fx_, fy_, bond_dx_, bond_dy_, bond_len_, moment_;
    WebFrame frame_;
    ForceJacobian jacobian_;
    Probe probe_;
    double last_derivative_t_ = 0.0;
};

}  // namespace opendraw
