#include "integrate/linear_implicit_extrapolation.hpp"

#include "integrate/event_location.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace opendraw {

LinearImplicitExtrapolation::LinearImplicitExtrapolation(int stages, double rtol, double first_step_s)
    : k_(stages), rtol_(rtol), h_next_(first_step_s), T_(stages) {}

void LinearImplicitExtrapolation::solve_step(double h, Eigen::VectorXd& r) {
    if (second_.empty()) {
        const int dim = static_cast<int>(band_.order.size());
        for (int b = 0; b < dim; ++b) rhs_banded_[b] = r[band_.order[b]];
        M_.solve(rhs_banded_.data());
        for (int b = 0; b < dim; ++b) r[band_.order[b]] = rhs_banded_[b];
        return;
    }
    // With J = [[0, I, 0], [K, C, D], [0, 0, 0]] for (q, v, other):
    //   d_other = r_other,  (I - h C - h^2 K) d_v = r_v + h K r_q + h D r_other,  d_q = r_q + h d_v.
    const int n = static_cast<int>(second_.v.size());
    for (int b = 0; b < n; ++b) {
        rhs_v_[b] = r[second_.v[b]];
        rhs_banded_[b] = r[second_.q[b]];
    }
    K_.multiply_add(h, rhs_banded_.data(), rhs_v_.data());
    for (std::size_t o = 0; o < second_.other.size(); ++o) rhs_v_ += (h * r[second_.other[o]]) * other_columns_[o];
    M_.solve(rhs_v_.data());
    for (int b = 0; b < n; ++b) {
        r[second_.v[b]] = rhs_v_[b];
        r[second_.q[b]] = rhs_banded_[b] + h * rhs_v_[b];
    }
}

bool LinearImplicitExtrapolation::sequence(OdeSystem& sys, double t, const Eigen::VectorXd& y,
                                           const Eigen::VectorXd& f0, double H, int n, Eigen::VectorXd& out) {
    const double h = H / n;
    if (second_.empty()) M_.assign_identity_minus(h, J_);
    else M_.assign_identity_minus(h, C_, h * h, K_);
    if (!M_.factor()) return false;
    out = y;
    for (int m = 0; m < n; ++m) {
        const Eigen::VectorXd* f = &f0;
        if (m > 0) {
            sys.derivative(t + m * h, out, f_);
            ++rhs_;
            f = &f_;
        }
        // (I - h J) (y_{m+1} - y_m) = h f(t_m, y_m) + h^2 df/dt: the linearly implicit Euler of
        // the system with time as a state, which keeps the extrapolation's error expansion
        // for time-dependent inputs (a W-method would lose it on stiff components).
        delta_ = h * (*f) + (h * h) * f_t_;
        solve_step(h, delta_);
        out += delta_;
    }
    return out.allFinite();
}

namespace {

// Jacobian reuse. With any fixed W in place of df/dy the linearly implicit Euler is a W-method of
// order 1 with an h-expansion of its error, so the extrapolation stays valid; but on the web's
// stiff modes the W - J mismatch shows in the error estimate at the tolerance's scale (hence
// SEULEX's theta test at min(1e-4, rtol)). So the error is modelled as err = a H^k + b age (a fitted
// on the last attempt with a fresh Jacobian, b the growth per accepted step of age seen since), and
// the Jacobian is renewed when the model expects the next step near rejection.
constexpr double kRenewAt = 0.8;
// b is forgotten gradually while Jacobians are renewed on its account, so that reuse is tried again.
constexpr double kForget = 0.9;
// A rejected step is put down to its Jacobian's age when b age makes this share of its error.
constexpr double kStaleShare = 0.25;
// A bound on the age in accepted steps, as CVODE's 51 steps between Jacobians.
constexpr int kMaxJacobianAge = 50;

}  // namespace

bool LinearImplicitExtrapolation::update_structure(const OdeSystem& sys, const Eigen::VectorXd& y) {
    const bool resized = y.size() != dim_;
    dim_ = y.size();
    SecondOrderStructure s = sys.second_order_structure();
    if (!s.empty()) {
        if (!resized && s.q == second_.q && s.v == second_.v && s.other == second_.other && s.lower == second_.lower &&
            s.upper == second_.upper)
            return false;
        second_ = std::move(s);
        rhs_banded_.resize(static_cast<int>(second_.v.size()));
        rhs_v_.resize(static_cast<int>(second_.v.size()));
        return true;
    }
    BandStructure b = sys.band_structure();
    if (b.order.empty()) throw std::logic_error("linear implicit extrapolation needs a banded system");
    const bool same = !resized && second_.empty() && b.order == band_.order && b.lower == band_.lower &&
                      b.upper == band_.upper;
    second_ = {};
    if (same) return false;
    band_ = std::move(b);
    rhs_banded_.resize(static_cast<int>(band_.order.size()));
    return true;
}

void LinearImplicitExtrapolation::compute_jacobian(OdeSystem& sys, double t, const Eigen::VectorXd& y,
                                                   const Eigen::VectorXd& f0) {
    ++jacobians_;
    if (!second_.empty()) {
        if (differences_only_ || !sys.second_order_jacobian(t, y, K_, C_, other_columns_))
            rhs_ += second_order_fd_jacobian(sys, t, y, f0, second_, scales_, K_, C_, other_columns_, work_y_, work_f_);
    } else
        rhs_ += banded_fd_jacobian(sys, t, y, f0, band_, scales_, J_, work_y_, work_f_);
    jacobian_age_ = 0;
}

double LinearImplicitExtrapolation::scaled_norm(const Eigen::VectorXd& v) const {
    return std::sqrt((v.array() / (rtol_ * scales_.array())).square().mean());
}

Stepper::Result LinearImplicitExtrapolation::step(OdeSystem& sys, double t, Eigen::VectorXd& y,
                                                  const Eigen::VectorXd& f0, double dt_max) {
    scales_ = sys.state_scales(y);
    double H = std::min(h_next_, dt_max);
    bool fresh = update_structure(sys, y) || jacobian_age_ < 0 || jacobian_age_ >= kMaxJacobianAge;
    if (!fresh && fresh_error_ * std::pow(H, k_) + stale_error_ * jacobian_age_ > kRenewAt) {
        fresh = true;
        stale_error_ *= kForget;
    }
    if (fresh) compute_jacobian(sys, t, y, f0);
    // df/dt by a forward difference over a step-relative interval, every step (one call): the
    // time column of the augmented system's Jacobian, exact at (t, y) even when J is reused, so
    // the h^2 f_t term follows fast inputs as before.
    const double dt_probe = 1e-7 * std::max(h_next_, 1e-12) + 1e-15;
    sys.derivative(t + dt_probe, y, f_t_);
    ++rhs_;
    f_t_ = (f_t_ - f0) / dt_probe;

    for (;;) {
        bool ok = true;
        for (int j = 0; j < k_ && ok; ++j) ok = sequence(sys, t, y, f0, H, j + 1, T_[j]);
        double err = 1e300;
        if (ok) {
            // Aitken-Neville for an error expansion in powers of h: T_{j,l+1} = T_{j,l} + (T_{j,l} - T_{j-1,l}) / (n_j / n_{j-l} - 1)
            for (int l = 1; l < k_; ++l)
                for (int j = k_ - 1; j >= l; --j)
                    T_[j] += (T_[j] - T_[j - 1]) / (static_cast<double>(j + 1) / (j + 1 - l) - 1.0);
            // T_[k-1] is now T_{k,k}; T_[k-2] holds T_{k-1,k-1}, the lower-order companion.
            // Root-mean-square of the scaled error, as in Hairer's and SUNDIALS' codes: a transient
            // at one node after a release is measured against the whole web, not alone.
            err = scaled_norm(T_[k_ - 1] - T_[k_ - 2]);
        }
        // Fit of the error model, on rejected attempts too.
        if (jacobian_age_ == 0) fresh_error_ = err / std::pow(H, k_);
        else stale_error_ = std::min(1.0, std::max(0.0, err - fresh_error_ * std::pow(H, k_)) / jacobian_age_);
        if (ok && err <= 1.0) {
            ++jacobian_age_;
            const double grow = err > 0 ? 0.9 * std::pow(err, -1.0 / k_) : 4.0;
            const bool limited = H >= dt_max;
            h_next_ = limited ? std::max(h_next_, H * std::min(4.0, std::max(0.2, grow))) : H * std::min(4.0, std::max(0.2, grow));
            sys.derivative(t + H, T_[k_ - 1], f1_);
            ++rhs_;
            if (sys.event_pending()) {
                const double s = locate_event_on_hermite(sys, t, H, y, f0, T_[k_ - 1], f1_, interp_, work_f_, rhs_);
                y = interp_;
                // The caller applies the event here: contacts and the node count change.
                jacobian_age_ = -1;
                return {s * H, true};
            }
            y = T_[k_ - 1];
            return {H, false};
        }
        ++rejected_;
        // As in SEULEX, a rejected step is retried with a Jacobian at its start, unless its error
        // is that of the step size alone.
        if (jacobian_age_ > 0 && (!ok || stale_error_ * jacobian_age_ > kStaleShare * err)) compute_jacobian(sys, t, y, f0);
        H *= ok ? std::max(0.2, 0.9 * std::pow(err, -1.0 / k_)) : 0.25;
        if (H < 1e-14) throw std::runtime_error("linear implicit extrapolation: step size underflow");
    }
}

}  // namespace opendraw
