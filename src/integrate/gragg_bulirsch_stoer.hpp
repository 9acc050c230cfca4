// Gragg-Bulirsch-Stoer extrapolation (Hairer, Norsett & Wanner I, Sec II.9, the ODEX scheme):
// Gragg's modified midpoint rule with n_j = 2, 4, 6, ... substeps, extrapolated in h^2 by
// Aitken-Neville, with adaptive order (columns) and step size. It is explicit, so on the web its
// step is bound by stability (about a0^2 / (2 nu)). Beyond that bound the error estimate
// T_{k,k} - T_{k,k-1} can stay small while T_{k,k} amplifies the stiff modes (T_{4,4} at
// h lambda = -11: 900x, estimate 0.5x), so a power-method estimate of the spectral radius caps
// each line's step at its real stability interval. Events are located on the step's cubic
// Hermite interpolant by the Illinois method, refined by secant steps of the accepted line (so
// that through events the error keeps the method's order), and the step is cut there.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "integrate/event_location.hpp"
#include "integrate/spectral_radius.hpp"
#include "integrate/stepper.hpp"

namespace opendraw {

class GraggBulirschStoer final : public Stepper {
public:
    struct Options {
        // k_max: lines of the tableau; T_{k,k} has order 2k. The order control aims at k <= k_max - 1,
        // so that its window k - 1, k, k + 1 fits.
        int max_columns = 4;
        double rtol = 1e-6;   // against the system's state scales, RMS norm
        double first_step_s = 1e-6;
        bool smoothing = true;     // Gragg's smoothing step (HNW 9.13c)
        bool fixed_order = false;  // always all k_max lines (order 2 k_max), step control only
    };
    explicit GraggBulirschStoer(const Options& options);

    Result step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0, double dt_max) override;
    const Eigen::VectorXd* derivative_at_end() const override { return end_derivative_ ? &f1_ : nullptr; }
    long rhs_evaluations() const override { return rhs_; }
    long rejected_steps() const override { return rejected_; }
    // Line the order control aims at for the next step (its T_{k,k} has order 2k).
    int target_columns() const { return k_; }
    // Spectral radius of df/dy last estimated (1/s).
    double stiffness() const { return rho_; }
    // Largest x with |R(-s)| <= 1 on [0, x] for T_{k,k}'s stability function R (y' = lambda y, H = 1).
    static double real_stability_limit(int columns, bool smoothing);

    void save(ArchiveWriter& ar) const override { ar(*this); }
    void restore(ArchiveReader& ar) override { ar(*this); }
    // The checkpoint's field list (observe/archive.hpp): every member that a resumed run needs.
    template <class Ar>
    void fields(Ar& ar) {
        ar(k_), ar(k_top_), ar(h_next_), ar(rho_), ar(first_), ar(rhs_), ar(rejected_), ar(end_derivative_), ar(n_), ar(work_);
        ar(hh_), ar(w_), ar(stability_), ar(T_), ar(scales_), ar(z_prev_), ar(z_), ar(f_), ar(f1_), ar(events_), ar(spectral_radius_);
    }

private:
    // Line j (1-based) of the tableau over H from (t, y): modified midpoint with n_j substeps into
    // T_[j-1], then Aitken-Neville, so that T_[0] = T_{j,j} and T_[1] = T_{j,j-1}. False if the
    // line is not finite.
    bool line(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0, double H, int j);
    // Longest step at which line j is stable on the estimated spectrum.
    double stable_step(int j) const;
    // Scaled RMS of T_{j,j} - T_{j,j-1}; also sets the step proposal hh_[j] and work per unit step w_[j].
    double estimate(int j, double H);

    Options opt_;
    int k_;  // target line of the convergence window k-1, k, k+1
    int k_top_;  // largest target line: k_max - 1, so that line k + 1 exists (or k_max if fixed)
    double h_next_;
    double rho_ = 0.0;
    bool first_ = true;
    long rhs_ = 0, rejected_ = 0;
    bool end_derivative_ = false;  // f1_ is the derivative at the state the last step handed back
    std::vector<int> n_;        // n_j, 1-based (n_[0] unused)
    std::vector<double> work_;  // A_j: derivative calls for lines 1..j, f0 and f1 included
    std::vector<double> hh_, w_;
    std::vector<double> stability_;  // real_stability_limit of each line, 1-based
    std::vector<Eigen::VectorXd> T_;
    Eigen::VectorXd scales_, z_prev_, z_, f_, f1_;
    EventScratch events_;
    SpectralRadius spectral_radius_;
};

}  // namespace opendraw
