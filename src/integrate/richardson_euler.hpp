// The paper's integrator (Sec 2.1): explicit Euler (Eq. 3) over a macro step with 1, 2, 4, ...,
// 2^m substeps, then repeated Richardson extrapolation
//   A_{j,n} = A_{j,n-1} + (A_{j,n-1} - A_{j-1,n-1}) / (2^n - 1),
// returning A_{m,m} (order m + 1). The event conditions of the system are tested at every
// substep of the finest sequence; if one is crossed, the macro step is cut back to that substep
// so the caller can apply the event there (P14).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "integrate/stepper.hpp"

namespace opendraw {

class RichardsonEuler final : public Stepper {
public:
    // macro_step_s: the fixed macro step (0 only for use through step() with explicit dt).
    explicit RichardsonEuler(int extrapolations, double macro_step_s = 0.0);

    // Advances y from t over min(macro step, dt). f0 must hold the derivative at (t, y).
    Result step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0, double dt) override;

    int extrapolations() const { return m_; }
    long rhs_evaluations() const override { return rhs_; }
    // Largest x such that the scheme's stability polynomial R satisfies |R(-s)| <= 1 on [0, x]:
    // a macro step is stable on a real decay rate lambda if dt * lambda <= x.
    static double real_stability_limit(int extrapolations);

    void save(ArchiveWriter& ar) const override { ar(*this); }
    void restore(ArchiveReader& ar) override { ar(*this); }
    // The checkpoint's field list (observe/archive.hpp): every member that a resumed run needs.
    template <class Ar>
    void fields(Ar& ar) {
        ar(m_), ar(macro_step_s_), ar(rhs_), ar(table_), ar(f_);
    }

private:
    // Euler with 2^level substeps over [t, t + dt]. On the finest level, stops early at the first
    // substep whose state crosses an event and returns how many substeps it took (else 2^level).
    int euler_sequence(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                       double dt, int level, bool watch_events, Eigen::VectorXd& out);

    int m_;
    double macro_step_s_;
    long rhs_ = 0;
    std::vector<Eigen::VectorXd> table_;
    Eigen::VectorXd f_;
};

}  // namespace opendraw
