// Dormand-Prince 8(5,3) (Hairer, Norsett & Wanner I, Sec II.10, the DOP853 code): an explicit
// Runge-Kutta pair of order 8 with 12 stages, whose error estimate blends its 5th- and 3rd-order
// embedded solutions, and its step control. On the web its step is bound by stability at loose
// tolerances, as gbs's is, so a power-method estimate of the spectral radius caps the step at its
// real stability interval; at tight ones order 8 makes it the cheapest explicit method where
// the web is small (N <= 40). Events are located on the step's cubic Hermite interpolant by the
// Illinois method, refined by secant steps of the method itself, and the step is cut there.
#pragma once

#include <Eigen/Core>
#include <array>

#include "integrate/event_location.hpp"
#include "integrate/spectral_radius.hpp"
#include "integrate/stepper.hpp"

namespace opendraw {

class DormandPrince853 final : public Stepper {
public:
    static constexpr int kStages = 12;
    struct Options {
        double rtol = 1e-6;  // against the system's state scales, RMS norm
        double first_step_s = 1e-6;
    };
    explicit DormandPrince853(const Options& options);

    Result step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0, double dt_max) override;
    const Eigen::VectorXd* derivative_at_end() const override { return end_derivative_ ? &f1_ : nullptr; }
    long rhs_evaluations() const override { return rhs_; }
    long rejected_steps() const override { return rejected_; }
    // Spectral radius of df/dy last estimated (1/s).
    double stiffness() const { return rho_; }
    // Largest x with |R(-s)| <= 1 on [0, x] for the method's stability polynomial R (y' = lambda y, h = 1).
    static double real_stability_limit();

    void save(ArchiveWriter& ar) const override { ar(*this); }
    void restore(ArchiveReader& ar) override { ar(*this); }
    // The checkpoint's field list (observe/archive.hpp): every member that a resumed run needs.
    template <class Ar>
    void fields(Ar& ar) {
        ar(h_next_), ar(rho_), ar(stability_limit_), ar(rhs_), ar(rejected_), ar(end_derivative_), ar(stage_f_), ar(scales_);
        ar(stage_y_), ar(y_new_), ar(err5_), ar(err3_), ar(f1_), ar(work_f_), ar(events_), ar(spectral_radius_);
    }

private:
    // The stages over h from (t, y, f0) and the 8th-order solution into y_new_; false if it is not finite.
    bool stages(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0, double h);
    // DOP853's error norm of the stages just taken (scaled as the other adaptive steppers, RMS).
    double error_norm(double h) const;
    // Longest step within the stability interval on the estimated spectrum.
    double stable_step() const;

    Options opt_;
    double h_next_;
    double rho_ = 0.0;
    double stability_limit_;
    long rhs_ = 0, rejected_ = 0;
    bool end_derivative_ = false;  // f1_ is the derivative at the state the last step handed back
    std::array<Eigen::VectorXd, kStages> stage_f_;  // the stages' derivatives (stage 0's is f0)
    Eigen::VectorXd scales_, stage_y_, y_new_, err5_, err3_, f1_, work_f_;
    EventScratch events_;
    SpectralRadius spectral_radius_;
};

}  // namespace opendraw
