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

Stepper::Result LinearImplicitExtrapolation::step(OdeSystem& sys, double t, Eigen::VectorXd& y,
                                                  const Eigen::VectorXd& f0, double dt_max) {
    scales_ = sys.state_scales(y);
    jacobians_ += 1;
    second_ = sys.second_order_structure();
    if (!second_.empty()) {
        rhs_banded_.resize(static_cast<int>(second_.v.size()));
        rhs_v_.resize(static_cast<int>(second_.v.size()));
        rhs_ += second_order_fd_jacobian(sys, t, y, f0, second_, scales_, K_, C_, other_columns_, work_y_, work_f_);
    } else {
        band_ = sys.band_structure();
        if (band_.order.empty()) throw std::logic_error("linear implicit extrapolation needs a banded system");
        rhs_banded_.resize(static_cast<int>(band_.order.size()));
        rhs_ += banded_fd_jacobian(sys, t, y, f0, band_, scales_, J_, work_y_, work_f_);
    }
    // df/dt by a forward difference over a step-relative interval.
    const double dt_probe = 1e-7 * std::max(h_next_, 1e-12) + 1e-15;
    sys.derivative(t + dt_probe, y, f_t_);
    ++rhs_;
    f_t_ = (f_t_ - f0) / dt_probe;

    double H = std::min(h_next_, dt_max);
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
            err = 0.0;
            for (int i = 0; i < y.size(); ++i) {
                const double e = (T_[k_ - 1][i] - T_[k_ - 2][i]) / (rtol_ * scales_[i]);
                err += e * e;
            }
            err = std::sqrt(err / static_cast<double>(y.size()));
        }
        if (ok && err <= 1.0) {
            const double grow = err > 0 ? 0.9 * std::pow(err, -1.0 / k_) : 4.0;
            const bool limited = H >= dt_max;
            h_next_ = limited ? std::max(h_next_, H * std::min(4.0, std::max(0.2, grow))) : H * std::min(4.0, std::max(0.2, grow));
            sys.derivative(t + H, T_[k_ - 1], f1_);
            ++rhs_;
            if (sys.event_pending()) {
                const double s = locate_event_on_hermite(sys, t, H, y, f0, T_[k_ - 1], f1_, interp_, work_f_, rhs_);
                y = interp_;
                return {s * H, true};
            }
            y = T_[k_ - 1];
            return {H, false};
        }
        ++rejected_;
        H *= ok ? std::max(0.2, 0.9 * std::pow(err, -1.0 / k_)) : 0.25;
        if (H < 1e-14) throw std::runtime_error("linear implicit extrapolation: step size underflow");
    }
}

}  // namespace opendraw
