// RKC: the second-order Runge-Kutta-Chebyshev method of Sommeijer, Shampine & Verwer (J. Comput.
// Appl. Math. 88, 1997; the damped form with eps = 2/13, van der Houwen & Sommeijer 1980).
// It is explicit, but its s stages follow shifted Chebyshev polynomials, so its real stability
// interval grows as 0.65 s^2: the step is chosen by accuracy and s by the spectral radius
// (power method), s ~ sqrt(h rho). On the web the stiff modes, the overdamped grid-scale ones of
// P7's bond damping, lie near the negative real axis, which is where RKC is stable.
// Events: located on the cubic Hermite interpolant (third order, above the method's own) and
// refined with RKC steps, as in gbs.
#pragma once

#include <Eigen/Core>

#include "integrate/event_location.hpp"
#include "integrate/spectral_radius.hpp"
#include "integrate/stepper.hpp"

namespace opendraw {

class RungeKuttaChebyshev final : public Stepper {
public:
    struct Options {
        double rtol = 1e-6;  // against the system's state scales, RMS norm
        double first_step_s = 1e-6;
    };
    explicit RungeKuttaChebyshev(const Options& options);

    Result step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0, double dt_max) override;
    long rhs_evaluations() const override { return rhs_; }
    long rejected_steps() const override { return rejected_; }
    int last_stages() const { return s_; }
    double stiffness() const { return spectral_radius_.rho(); }
    // Stages needed for a step h on the spectral radius rho: 1 + sqrt(1 + 1.54 h rho) (rkc.f).
    static int stages_for(double h, double rho);
    // The real stability interval of s stages: largest x with |P_s(-x)| <= 1 (P_s: the stability polynomial).
    static double real_stability_limit(int s);

    void save(ArchiveWriter& ar) const override { ar(*this); }
    void restore(ArchiveReader& ar) override { ar(*this); }
    // The checkpoint's field list (observe/archive.hpp): every member that a resumed run needs.
    template <class Ar>
    void fields(Ar& ar) {
        ar(h_next_), ar(h_old_), ar(err_old_), ar(s_), ar(rhs_), ar(rejected_), ar(spectral_radius_), ar(scales_), ar(y_new_);
        ar(f1_), ar(yjm1_), ar(yjm2_), ar(work_), ar(events_);
    }

private:
    // One step of H with s stages from (t, y, f0) into y_new_ (no error test).
    void advance(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0, double H, int s);

    Options opt_;
    double h_next_;
    double h_old_ = 0.0, err_old_ = 0.0;
    int s_ = 2;
    long rhs_ = 0, rejected_ = 0;
    SpectralRadius spectral_radius_;
    Eigen::VectorXd scales_, y_new_, f1_, yjm1_, yjm2_, work_;
    EventScratch events_;
};

}  // namespace opendraw
