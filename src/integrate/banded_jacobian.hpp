// The Jacobian as the linearly implicit steppers (seulex, rodas) hold it: the full band J in the
// system's banded order or, for a second-order system (q' = v), the blocks K = dv'/dq and
// C = dv'/dv and a column dv'/d(other) per other component, whose reduced matrix I - aC - a^2 K is
// what their solves factor (OdeSystem's SecondOrderStructure).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "integrate/banded.hpp"
#include "integrate/ode_system.hpp"

namespace opendraw {

class BandedJacobian {
public:
    // Takes the system's structure when the state's layout (its size) has changed: true then.
    // `stepper` names the caller in the error for a system without a band.
    bool update_structure(const OdeSystem& sys, const Eigen::VectorXd& y, const char* stepper);
    // The Jacobian at (t, y, f0): the system's analytic one unless differences_only or the system
    // has none, else forward differences. Returns the derivative calls the differences took.
    int compute(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                const Eigen::VectorXd& scales, bool differences_only = false);
    bool analytic() const { return analytic_; }  // the last compute() took the system's own
    // M = I - a J, or in the reduced form I - a C - a^2 K.
    void assemble(double a, BandMatrix& M) const;

    bool reduced() const { return !second_.empty(); }
    // Unknowns of the banded solves: v's count in the reduced form, else the whole state.
    int unknowns() const { return static_cast<int>(reduced() ? second_.v.size() : band_.order.size()); }
    const SecondOrderStructure& second() const { return second_; }
    const BandStructure& band() const { return band_; }
    const BandMatrix& K() const { return K_; }
    const std::vector<Eigen::VectorXd>& other_columns() const { return other_columns_; }

    // The checkpoint's field list (observe/archive.hpp): every member that a resumed run needs.
    template <class Ar>
    void fields(Ar& ar) {
        ar(dim_), ar(band_), ar(second_), ar(J_), ar(K_), ar(C_), ar(other_columns_), ar(analytic_), ar(work_y_), ar(work_f_);
    }

private:
    Eigen::Index dim_ = -1;
    BandStructure band_;
    SecondOrderStructure second_;
    BandMatrix J_, K_, C_;
    std::vector<Eigen::VectorXd> other_columns_;
    bool analytic_ = false;
    Eigen::VectorXd work_y_, work_f_;
};

}  // namespace opendraw
