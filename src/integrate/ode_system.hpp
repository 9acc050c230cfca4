// The narrow interface between a stepper and the physics (boost::odeint's system role):
// state in, derivative out, events of the state just evaluated, and the band structure of the
// Jacobian for implicit steppers. A stepper knows nothing of rolls or webs.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace opendraw {

class BandMatrix;

// Reordering of the state that makes the Jacobian banded: banded index b holds state index
// order[b]; rows of df/dy depend only on columns within [b - lower, b + upper].
struct BandStructure {
    std::vector<int> order;
    int lower = 0, upper = 0;
    template <class Ar>
    void fields(Ar& ar) {
        ar(order), ar(lower), ar(upper);
    }
};

// A mechanical system's shape: q[i]' = v[i] exactly, the other components' derivatives do not
// depend on the state, and in the given order d(v')/dq and d(v')/dv are banded. Implicit steppers
// then eliminate q and solve for v alone: half the unknowns, half the bandwidth.
struct SecondOrderStructure {
    std::vector<int> q, v, other;
    int lower = 0, upper = 0;
    template <class Ar>
    void fields(Ar& ar) {
        ar(q), ar(v), ar(other), ar(lower), ar(upper);
    }
    bool empty() const { return q.empty(); }
    // True if q and v each interleave two contiguous runs, q[2i + a] = q[a] + i (the web's x and
    // y), the four runs apart: a stepper's gathers and scatters can then run on the runs, without
    // index loads.
    bool interleaved() const {
        if (q.empty() || q.size() != v.size() || q.size() % 2 != 0) return false;
        const int m = static_cast<int>(q.size() / 2);
        for (int i = 0; i < m; ++i)
            for (int a = 0; a < 2; ++a)
                if (q[2 * i + a] != q[a] + i || v[2 * i + a] != v[a] + i) return false;
        const int first[4] = {q[0], q[1], v[0], v[1]};
        for (int r = 0; r < 4; ++r)
            for (int s = r + 1; s < 4; ++s)
                if (first[r] < first[s] + m && first[s] < first[r] + m) return false;
        return true;
    }
};

class OdeSystem {
public:
    virtual ~OdeSystem() = default;
    virtual void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) = 0;
    // True if the state passed to the last derivative() call has crossed an event condition
    // (release or attach): the stepper then cuts its step there.
    virtual bool event_pending() const { return false; }
    // Continuous form of the same test for root finding: > 0 exactly when event_pending().
    virtual double event_margin() const { return -1.0; }
    // event_margin() of the state y at t, for root finding on an interpolant. A system may
    // evaluate only the terms its events depend on: after the call only event_pending() and
    // event_margin() describe (t, y), and the next derivative() call must precede anything else.
    // `work` is derivative space for systems that evaluate it whole.
    virtual double event_margin_at(double t, const Eigen::VectorXd& y, Eigen::VectorXd& work) {
        derivative(t, y, work);
        return event_margin();
    }
    // Longest step that resolves the system's events: over longer ones a margin can rise through
    // zero and fall back between two step ends. The adaptive steppers cap their steps there.
    virtual double max_step_s() const { return std::numeric_limits<double>::infinity(); }
    // An event that holds only between two step ends (a node grazing a roll): the fraction s in
    // (0, 1) of the step from y0 to y1 (H seconds, along the cubic Hermite path of the states'
    // own q' = v) at which the system expects one to hold, or -1. Steppers with long steps ask it
    // when neither end has an event.
    virtual double event_inside_step(double /*H*/, const Eigen::VectorXd& /*y0*/, const Eigen::VectorXd& /*y1*/) const {
        return -1.0;
    }
    // False when the derivative depends on t only through the state (no inputs in time): the
    // linearly implicit stepper then needs no df/dt.
    virtual bool depends_on_time() const { return true; }
    // The structures, like state_scales(), may change only with the state's size (the layout):
    // steppers ask for them again only then.
    virtual BandStructure band_structure() const { return {}; }
    virtual SecondOrderStructure second_order_structure() const { return {}; }
    // The Jacobian of a second-order system at (t, y) in second_order_structure()'s order:
    // K = d(v')/dq, C = d(v')/dv, and a column d(v')/d(other_j) per other component. False when the
    // system has no analytic form; implicit steppers then difference derivative().
    virtual bool second_order_jacobian(double /*t*/, const Eigen::VectorXd& /*y*/, BandMatrix& /*K*/,
                                       BandMatrix& /*C*/, std::vector<Eigen::VectorXd>& /*other_columns*/) {
        return false;
    }
    // Natural size of each state component (the error a relative tolerance is measured against).
    virtual Eigen::VectorXd state_scales(const Eigen::VectorXd& y) const { return Eigen::VectorXd::Ones(y.size()); }
};

}  // namespace opendraw
