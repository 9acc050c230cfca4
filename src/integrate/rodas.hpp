// RODAS4 (Hairer & Wanner II, Sec IV.7, the RODAS code's coefficients): an L-stable, stiffly
// accurate Rosenbrock method of order 4 with 6 stages and an embedded order-3 solution. One
// banded factorization of I - gamma H J per step serves all six stages, against one per line
// for seulex, so a step costs the Jacobian, one factorization and six derivative calls and
// solves. The Jacobian is taken fresh at every step's start (the method's order needs the exact
// one). Events are located on the step's cubic Hermite interpolant by the Illinois method,
// refined by secant steps of the method itself from the step's start (same Jacobian, a new
// factorization), and the step is cut there.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "integrate/banded.hpp"
#include "integrate/banded_jacobian.hpp"
#include "integrate/event_location.hpp"
#include "integrate/stepper.hpp"

namespace opendraw {

class Rodas final : public Stepper {
public:
    static constexpr int kStages = 6;
    struct Options {
        double rtol = 1e-6;  // against the system's state scales, RMS norm
        double first_step_s = 1e-6;
    };
    explicit Rodas(const Options& options);

    Result step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0, double dt_max) override;
    const Eigen::VectorXd* derivative_at_end() const override { return end_derivative_ ? &f1_ : nullptr; }
    long rhs_evaluations() const override { return rhs_; }
    long jacobian_evaluations() const override { return jacobians_; }
    long rejected_steps() const override { return rejected_; }

    void save(ArchiveWriter& ar) const override { ar(*this); }
    void restore(ArchiveReader& ar) override { ar(*this); }
    // The checkpoint's field list (observe/archive.hpp): every member that a resumed run needs.
    template <class Ar>
    void fields(Ar& ar) {
        ar(h_next_), ar(rhs_), ar(jacobians_), ar(rejected_), ar(end_derivative_), ar(time_dependent_), ar(restart_step_s_);
        ar(dim_), ar(jac_), ar(M_), ar(factored_for_), ar(k_), ar(f_t_), ar(stage_y_), ar(stage_f_), ar(rhs_v_), ar(rhs_q_);
        ar(scales_), ar(y_new_), ar(f1_), ar(work_f_), ar(events_);
    }

private:
    // The six stages over H from (t, y, f0) with the Jacobian of (t, y): the solution into y_new_
    // and the embedded difference (stage 6) into k_[5]; false if the matrix is singular or a
    // stage is not finite.
    bool stages(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0, double H);
    // x <- (I - a J)^{-1} x in state order (a = gamma H; the reduced form for second-order systems).
    void solve(double a, Eigen::VectorXd& x);
    bool factor(double a);
    void update_structure(const OdeSystem& sys, const Eigen::VectorXd& y);
    void compute_jacobian(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0);
    double error_norm() const;

    Options opt_;
    double h_next_;
    long rhs_ = 0, jacobians_ = 0, rejected_ = 0;
    bool end_derivative_ = false;  // f1_ is the derivative at the state the last step handed back
    bool time_dependent_ = false;
    // The accepted first step after the state grew [0] or shrank [1] (0: none yet).
    double restart_step_s_[2] = {0.0, 0.0};
    Eigen::Index dim_ = -1;  // the state's size at the last step
    BandedJacobian jac_;
    BandMatrix M_;
    double factored_for_ = 0.0;  // the a of M_'s factors (0: none)
    std::array<Eigen::VectorXd, kStages> k_;
    Eigen::VectorXd f_t_, stage_y_, stage_f_, rhs_v_, rhs_q_, scales_, y_new_, f1_, work_f_;
    EventScratch events_;
};

}  // namespace opendraw
