// Scenario (a) of the work-precision benchmark: a settled web integrated with its node count
// frozen (no release, no attach), so that library integrators without event support compete on
// the same ODE.
#pragma once

#include <memory>

#include "integrate/ode_system.hpp"
#include "model/model.hpp"
#include "model/open_draw_system.hpp"
#include "model/web_state.hpp"
#include "sim/simulation.hpp"

namespace opendraw::bench {

// The open-draw system with its events switched off.
class NoEvents final : public OdeSystem {
public:
    explicit NoEvents(OpenDrawSystem& s) : s_(s) {}
    void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) override { s_.derivative(t, y, d); }
    BandStructure band_structure() const override { return s_.band_structure(); }
    // Events off leave the mechanics as they are: seulex solves the reduced (v only) form here as
    // in every simulation run.
    SecondOrderStructure second_order_structure() const override { return s_.second_order_structure(); }
    bool second_order_jacobian(double t, const Eigen::VectorXd& y, BandMatrix& K, BandMatrix& C,
                               std::vector<Eigen::VectorXd>& other) override {
        return s_.second_order_jacobian(t, y, K, C, other);
    }
    Eigen::VectorXd state_scales(const Eigen::VectorXd& y) const override { return s_.state_scales(y); }
    bool depends_on_time() const override { return s_.depends_on_time(); }
    OpenDrawSystem& inner() { return s_; }

private:
    OpenDrawSystem& s_;
};

struct FrozenWeb {
    Scene scene;
    Model model;
    WebState state;  // at the start of the frozen interval
    std::unique_ptr<OpenDrawSystem> system;
    std::unique_ptr<NoEvents> frozen;
};

// Settles the default web (Sec 3 parameters) for settle_s with the paper's scheme, then freezes it.
// Roll contact is off in the frozen interval: with attach switched off, nodes reaching roll 2
// would otherwise meet its stiff repulsion and the test ODE would stop being the web's.
inline std::unique_ptr<FrozenWeb> make_frozen_web(int nodes, double settle_s = 0.05) {
    auto w = std::make_unique<FrozenWeb>();
    w->scene.name = "frozen";
    w->scene.numerics.nodes = nodes;
    w->scene.time.end_s = settle_s;
    w->scene.time.sample_interval_s = settle_s;
    RunOptions opts;
    opts.final_state = &w->state;
    simulate(w->scene, {}, opts);
    w->scene.forces.contact = false;
    w->model = make_model(w->scene);
    w->state.t = 0.0;  // the frozen interval starts at 0 (inputs are constant)
    w->system = std::make_unique<OpenDrawSystem>(w->model, w->state);
    w->frozen = std::make_unique<NoEvents>(*w->system);
    return w;
}

// eps_T of state y (evaluates the derivative once).
inline double eps_T_of(OpenDrawSystem& sys, double t, const Eigen::VectorXd& y) {
    Eigen::VectorXd d;
    sys.derivative(t, y, d);
    return sys.probe().eps_T;
}

}  // namespace opendraw::bench
