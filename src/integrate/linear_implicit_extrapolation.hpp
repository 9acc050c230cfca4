// Linearly implicit Euler with extrapolation (Deuflhard; Hairer & Wanner's SEULEX, fixed order):
// stiff damping and bond forces are treated through the banded Jacobian, so the step is set by
// accuracy (rtol) instead of the explicit stability limit a0^2 / (2 nu). Events are located on
// the step's cubic Hermite interpolant by the Illinois method and the step is cut there.
// The Jacobian is kept across steps while it stays a good approximation (see step()).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "integrate/banded.hpp"
#include "integrate/stepper.hpp"

namespace opendraw {

class LinearImplicitExtrapolation final : public Stepper {
public:
    // stages k: sequence n_j = 1, 2, ..., k (order k); rtol against the system's state scales.
    LinearImplicitExtrapolation(int stages, double rtol, double first_step_s);

    Result step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0, double dt_max) override;
    long rhs_evaluations() const override { return rhs_; }
    long jacobian_evaluations() const override { return jacobians_; }
    long rejected_steps() const override { return rejected_; }
    // Difference the derivative even when the system has an analytic Jacobian (the benchmark's
    // comparison of the two).
    void use_differenced_jacobian(bool on) { differences_only_ = on; }

private:
    // Linearly implicit Euler with n substeps over H from (t, y), result in out.
    bool sequence(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0, double H, int n,
                  Eigen::VectorXd& out);
    // One linear solve (I - h J) delta = r, in place on r (state order).
    void solve_step(double h, Eigen::VectorXd& r);
    // Takes the system's band structure; true if it differs from the one the Jacobian was made for.
    bool update_structure(const OdeSystem& sys, const Eigen::VectorXd& y);
    void compute_jacobian(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0);
    // Root-mean-square of v against rtol times the state scales.
    double scaled_norm(const Eigen::VectorXd& v) const;

    int k_;
    double rtol_;
    bool differences_only_ = false;
    double h_next_;
    long rhs_ = 0, jacobians_ = 0, rejected_ = 0;
    // Jacobian reuse: accepted steps since it was computed (-1: none valid for the system as it
    // is); the error model err = fresh_error H^k + stale_error age, fitted on the last attempts.
    int jacobian_age_ = -1;
    double fresh_error_ = 0.0, stale_error_ = 0.0;
    Eigen::Index dim_ = -1;
    // Full banded form, or the reduced form of a second-order system (solve for v only).
    BandStructure band_;
    BandMatrix J_, M_;
    SecondOrderStructure second_;
    BandMatrix K_, C_;
    std::vector<Eigen::VectorXd> other_columns_;
    Eigen::VectorXd rhs_v_;
    std::vector<Eigen::VectorXd> T_;
    Eigen::VectorXd f_, f_t_, delta_, rhs_banded_, work_y_, work_f_, f1_, scales_, interp_;
};

}  // namespace opendraw
