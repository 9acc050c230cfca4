// Linearly implicit Euler with extrapolation (Deuflhard; Hairer & Wanner's SEULEX, with its order
// and step control): stiff damping and bond forces are treated through the banded Jacobian, so the
// step is set by accuracy (rtol) instead of the explicit stability limit a0^2 / (2 nu). Events are
// located on the step's cubic Hermite interpolant by the Illinois method, refined by secant steps
// of the accepted line, and the step is cut there.
// The Jacobian is kept across steps while it stays a good approximation (see step()).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "integrate/banded.hpp"
#include "integrate/banded_jacobian.hpp"
#include "integrate/stepper.hpp"

namespace opendraw {

class LinearImplicitExtrapolation final : public Stepper {
public:
    struct Options {
        // k_max: lines of the tableau, n_j = 1, 2, ..., k_max substeps; T_{k,k} has order k. The
        // order control aims at k <= k_max - 1, so that its window k - 1, k, k + 1 fits.
        int max_lines = 6;
        double rtol = 1e-6;  // against the system's state scales, RMS norm
        double first_step_s = 1e-6;
        bool fixed_order = false;  // always all k_max lines (order k_max), step control only
    };
    explicit LinearImplicitExtrapolation(const Options& options);

    Result step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0, double dt_max) override;
    const Eigen::VectorXd* derivative_at_end() const override { return end_derivative_ ? &f1_ : nullptr; }
    long rhs_evaluations() const override { return rhs_; }
    long jacobian_evaluations() const override { return jacobians_; }
    long rejected_steps() const override { return rejected_; }
    // Difference the derivative even when the system has an analytic Jacobian (the benchmark's
    // comparison of the two).
    void use_differenced_jacobian(bool on) { differences_only_ = on; }

    void save(ArchiveWriter& ar) const override { ar(*this); }
    void restore(ArchiveReader& ar) override { ar(*this); }
    // The checkpoint's field list (observe/archive.hpp): every member that a resumed run needs.
    template <class Ar>
    void fields(Ar& ar) {
        ar(k_), ar(k_top_), ar(h_next_), ar(last_step_s_), ar(first_), ar(time_dependent_), ar(rhs_), ar(jacobians_);
        ar(rejected_), ar(end_derivative_), ar(work_), ar(hh_), ar(w_), ar(err_), ar(jacobian_age_), ar(fresh_error_);
        ar(stale_error_), ar(jac_), ar(lines_lu_), ar(lu_h_), ar(lu_jacobian_), ar(interleaved_), ar(rhs_v_);
        ar(coupling_f0_), ar(coupling_ft_), ar(coupling_jacobian_), ar(T_), ar(f_), ar(f_t_), ar(delta_), ar(rhs_banded_);
        ar(work_y_), ar(work_f_), ar(f1_), ar(scales_), ar(interp_), ar(end_), ar(event_y_), ar(anchor_f_), ar(inside_);
        // The pointers: the matrix the solves use, by its line; the coupling products are formed
        // again from the next step's f0 (step() drops them at every start).
        long line_of_matrix = M_ ? static_cast<long>(M_ - lines_lu_.data()) : -1;
        ar(line_of_matrix);
        if constexpr (std::is_same_v<Ar, ArchiveReader>) {
            if (line_of_matrix < -1 || line_of_matrix >= static_cast<long>(lines_lu_.size()))
                ar.fail("corrupted (seulex's matrix index)");
            M_ = line_of_matrix >= 0 ? &lines_lu_[static_cast<std::size_t>(line_of_matrix)] : nullptr;
            coupling_start_ = nullptr;
        }
    }

private:
    // Line j (1-based) over H from (t, y): the linearly implicit Euler with n_j = j substeps into
    // T_[j-1], then Aitken-Neville, so that T_[0] = T_{j,j} and T_[1] = T_{j,j-1}. False if its
    // matrix is singular or the line is not finite. H_matrix > 0: the matrices are those of a
    // step of that length, I - (H_matrix / j) J (a W-method, W = (H_matrix / H) J).
    bool line(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0, double H, int j,
              double H_matrix = 0.0);
    // One substep's linear solve (I - hm J) delta = h f + h hm f_t, delta added into out (state
    // order). first_substep: f is the line's f0, whose coupling term comes from the products
    // prepare_first_coupling formed.
    void substep(double h, double hm, const Eigen::VectorXd& f, bool first_substep, Eigen::VectorXd& out);
    void gather_interleaved(double h, const Eigen::VectorXd& f, double h2, const Eigen::VectorXd* f_t, double* rv,
                            double* rq) const;
    void scatter_interleaved(double hm, const double* rv, const double* rq, Eigen::VectorXd& out) const;
    // K f0_q + D f0_other and the same of f_t (reduced form): every line's first substep starts
    // from f0, so its coupling term h K r_q + h D r_other is a multiple of these, formed once per
    // start and Jacobian instead of one banded product per line.
    void prepare_first_coupling(const Eigen::VectorXd& f0);
    // Takes the system's band structure (jac_) and sizes the solves' buffers; true if it differs
    // from the one the Jacobian was made for.
    bool update_structure(const OdeSystem& sys, const Eigen::VectorXd& y);
    void compute_jacobian(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0);
    // Scaled RMS of T_[0] - T_[1] (of T_{j,j} - T_{j,j-1} after line j), against rtol.
    double scaled_difference() const;
    // Scaled RMS of T_{j,j} - T_{j,j-1}; also sets the step proposal hh_[j] and work per unit step w_[j].
    double estimate(int j, double H);
    // The error model's part of line j at step H with a fresh Jacobian.
    double fresh_part(int j, double H) const;

    Options opt_;
    bool differences_only_ = false;
    int k_;      // target line of the convergence window k-1, k, k+1
    int k_top_;  // largest target line
    double h_next_;
    double last_step_s_ = 0.0;  // H of the last accepted step (before any cut at an event)
    bool first_ = true;
    bool time_dependent_ = true;  // the system's, this step: f_t_ holds df/dt (else it is not used)
    long rhs_ = 0, jacobians_ = 0, rejected_ = 0;
    bool end_derivative_ = false;  // f1_ is the derivative at the state the last step handed back
    std::vector<double> work_;  // A_j: cost of lines 1..j in derivative calls (linear algebra included)
    std::vector<double> hh_, w_;
    std::vector<double> err_;  // each line's estimate in the last attempt
    // Jacobian reuse: accepted steps since it was computed (-1: none valid for the system as it
    // is); line j's error modelled as fresh_error[j] H^j + stale_error age, fresh_error fitted on
    // the attempt with the fresh Jacobian, stale_error on the later ones.
    int jacobian_age_ = -1;
    std::vector<double> fresh_error_;
    double stale_error_ = 0.0;
    // Full banded form, or the reduced form of a second-order system (solve for v only).
    BandedJacobian jac_;
    // I - h J (or its reduced form) of each line, factored, with the h and the Jacobian (its
    // serial number, jacobians_) it was made for; M_ is the one the solves use.
    std::vector<BandMatrix> lines_lu_;
    std::vector<double> lu_h_;
    std::vector<long> lu_jacobian_;
    BandMatrix* M_ = nullptr;
    bool interleaved_ = false;  // jac_.second().interleaved(), kept with it
    Eigen::VectorXd rhs_v_;
    Eigen::VectorXd coupling_f0_, coupling_ft_;
    const Eigen::VectorXd* coupling_start_ = nullptr;  // the f0 they were formed from (nullptr: none)
    long coupling_jacobian_ = -1;
    std::vector<Eigen::VectorXd> T_;
    Eigen::VectorXd f_, f_t_, delta_, rhs_banded_, work_y_, work_f_, f1_, scales_, interp_, end_, event_y_, anchor_f_, inside_;
};

}  // namespace opendraw
