#include "integrate/gragg_bulirsch_stoer.hpp"

#include "integrate/event_location.hpp"
#include "integrate/order_selection.hpp"
#include "integrate/spectral_radius.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace opendraw {

namespace {

// ODEX's step-size factors (HNW II.9, step size control): h_j = H * kSafe2 * (kSafe1 / err_j)^(1/(2j-1)),
// with h_j / H between kFacMin^(1/(2j-1)) / kFacMax and kFacMin^(-1/(2j-1)).
constexpr double kSafe1 = 0.65, kSafe2 = 0.94, kFacMin = 0.02, kFacMax = 4.0;
// A step that is still rejected after this many tries has collapsed (a numerical failure).
constexpr int kMaxRejections = 100;
// Fraction of a line's real stability interval used: the power method approaches rho from below.
constexpr double kStabilitySafety = 0.9;
// Power iterations to (re)converge when the state's layout changes; in between, one per step
// follows the slowly changing spectrum.
constexpr int kPowerRestartIterations = 20;

double square(double x) { return x * x; }

}  // namespace

double GraggBulirschStoer::real_stability_limit(int columns, bool smoothing) {
    // The method on y' = z y with H = 1, the same recurrences as line() on scalars.
    auto amplification = [&](double z) {
        std::vector<double> T(columns);
        for (int j = 1; j <= columns; ++j) {
            const int n = 2 * j;
            const double h = 1.0 / n;
            double prev = 1.0, cur = 1.0 + h * z;
            for (int m = 1; m < n; ++m) prev = std::exchange(cur, prev + 2.0 * h * z * cur);
            T[j - 1] = smoothing ? 0.5 * (prev + cur + h * z * cur) : cur;
            for (int i = j - 2; i >= 0; --i)
                T[i] = T[i + 1] + (T[i + 1] - T[i]) / (square(static_cast<double>(n) / (2 * (i + 1))) - 1.0);
        }
        return T[0];
    };
    const double ds = 1e-3;
    double s = 0.0;
    while (s < 100.0 && std::abs(amplification(-(s + ds))) <= 1.0) s += ds;
    return s;
}

GraggBulirschStoer::GraggBulirschStoer(const Options& options)
    : opt_(options),
      h_next_(options.first_step_s),
      n_(options.max_columns + 1),
      work_(options.max_columns + 1),
      hh_(options.max_columns + 1),
      w_(options.max_columns + 1),
      stability_(options.max_columns + 1),
      T_(options.max_columns) {
    if (opt_.max_columns < 2) throw std::invalid_argument("gbs: the error estimate needs at least two columns");
    opt_.fixed_order = opt_.fixed_order || opt_.max_columns == 2;  // two columns leave no order to choose
    // Deuflhard's sequence n_j = 2j; a line costs n_j derivative calls with smoothing, n_j - 1
    // without (f0 is shared), and every step adds f0 and the end point's f1.
    work_[0] = 2.0;
    for (int j = 1; j <= opt_.max_columns; ++j) {
        n_[j] = 2 * j;
        work_[j] = work_[j - 1] + (opt_.smoothing ? n_[j] : n_[j] - 1);
        stability_[j] = real_stability_limit(j, opt_.smoothing);
    }
    k_top_ = opt_.fixed_order ? opt_.max_columns : std::max(2, opt_.max_columns - 1);
    // ODEX's first line from the tolerance: about 0.6 digits per line.
    k_ = opt_.fixed_order ? opt_.max_columns
                          : std::clamp(static_cast<int>(-std::log10(opt_.rtol) * 0.6 + 1.5), 2, k_top_);
}

bool GraggBulirschStoer::line(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                              double H, int j) {
    const int n = n_[j];
    const double h = H / n;
    // Gragg's rule (HNW 9.13): z_1 = z_0 + h f(z_0), z_{m+1} = z_{m-1} + 2 h f(z_m).
    z_prev_ = y;
    z_ = y + h * f0;
    for (int m = 1; m < n; ++m) {
        sys.derivative(t + m * h, z_, f_);
        ++rhs_;
        z_prev_ += (2.0 * h) * f_;
        z_prev_.swap(z_);
    }
    Eigen::VectorXd& out = T_[j - 1];
    if (opt_.smoothing) {
        // (z_{n-1} + 2 z_n + z_{n+1}) / 4 with z_{n+1} = z_{n-1} + 2 h f(z_n) (HNW 9.13c): damps the
        // midpoint rule's parasitic oscillation, which widens the real stability interval.
        sys.derivative(t + H, z_, f_);
        ++rhs_;
        out = 0.5 * (z_prev_ + z_ + h * f_);
    } else {
        out = z_;
    }
    if (!out.allFinite()) return false;
    // Aitken-Neville in h^2 (HNW II.9): T_{j,m+1} = T_{j,m} + (T_{j,m} - T_{j-1,m}) / ((n_j / n_{j-m})^2 - 1).
    // Before, T_[i] holds T_{j-1,j-1-i}; after, T_[i] holds T_{j,j-i}.
    for (int i = j - 2; i >= 0; --i) {
        const double ratio = static_cast<double>(n) / n_[i + 1];
        T_[i] = T_[i + 1] + (T_[i + 1] - T_[i]) / (ratio * ratio - 1.0);
    }
    return true;
}

double GraggBulirschStoer::estimate(int j, double H) {
    // Root-mean-square of the scaled error, as in seulex and ODEX: a local transient after a
    // release is measured against the whole web.
    double sum = 0.0;
    for (Eigen::Index i = 0; i < T_[0].size(); ++i) sum += square((T_[0][i] - T_[1][i]) / (opt_.rtol * scales_[i]));
    const double err = std::sqrt(sum / static_cast<double>(T_[0].size()));
    // T_{j,j-1} has order 2j - 2, so the estimate of its local error scales as H^(2j-1).
    const double expo = 1.0 / (2 * j - 1);
    const double fac_min = std::pow(kFacMin, expo);
    const double shrink = std::min(kFacMax / fac_min, std::max(fac_min, std::pow(err / kSafe1, expo) / kSafe2));
    // The work per unit step then weighs accuracy and stability alike in the order selection.
    hh_[j] = std::min(H / shrink, stable_step(j));
    w_[j] = work_[j] / hh_[j];
    return err;
}

double GraggBulirschStoer::stable_step(int j) const {
    return rho_ > 0.0 ? kStabilitySafety * stability_[j] / rho_ : std::numeric_limits<double>::infinity();
}

Stepper::Result GraggBulirschStoer::step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                                         double dt_max) {
    end_derivative_ = false;
    // The scales are the components' natural sizes (a0 and v2 on the web), which change only
    // with the layout, i.e. the state's size: fetching them only then keeps steps allocation-free.
    const bool new_layout = scales_.size() != y.size();
    if (new_layout) {
        scales_ = sys.state_scales(y);
        // Lines above k are first needed in later steps: size them now.
        for (Eigen::VectorXd& T : T_) T.resize(y.size());
        for (Eigen::VectorXd* v : {&z_prev_, &z_, &f_, &f1_}) v->resize(y.size());
    }
    rho_ = spectral_radius_.update(sys, t, y, f0, scales_, new_layout ? kPowerRestartIterations : 1, rhs_);
    dt_max = std::min(dt_max, sys.max_step_s());  // the system's events' resolution
    double H = std::min({h_next_, dt_max, stable_step(k_)});
    bool rejected = false;
    for (int attempt = 0;; ++attempt) {
        if (attempt > kMaxRejections)
            throw std::runtime_error("gbs: step rejected " + std::to_string(kMaxRejections) + " times at H = " +
                                     std::to_string(H) + " s");
        // Only a step shrunk by rejections has collapsed: dt_max itself can be tiny, after an event
        // located just before an output instant.
        if (rejected && H < 1e-14) throw std::runtime_error("gbs: step size underflow");
        const bool limited = H >= dt_max;
        // The first step and a step cut short by dt_max were not sized for line k: any converged line will do.
        const bool any_line = first_ || limited;
        const int last = opt_.fixed_order ? opt_.max_columns : k_ + 1;
        int accepted = 0, reached = 0;
        bool unstable = false;
        double err_bound = std::numeric_limits<double>::infinity();
        for (int j = 1; j <= last; ++j) {
            if (!line(sys, t, y, f0, H, j)) {
                unstable = true;
                break;
            }
            if (j == 1) continue;
            const double err = estimate(j, H);
            reached = j;
            // An error growing down the tableau, or beyond rounding, means the midpoint rule is unstable (ODEX).
            if (!(err * std::numeric_limits<double>::epsilon() < 1.0) || err >= err_bound) {
                unstable = true;
                break;
            }
            err_bound = std::max(4.0 * err, 1.0);
            const bool converged = err <= 1.0 && H <= stable_step(j) * (1.0 + 1e-12);
            if (opt_.fixed_order) {
                if (j == last && converged) accepted = j;
                continue;
            }
            if (converged && (any_line || j >= k_ - 1)) {
                accepted = j;
                break;
            }
            // Convergence monitor (HNW II.9): stop when even line k + 1 cannot be expected to converge,
            // the error shrinking about like (n_1 / n_{j+1})^2 per line, or would be unstable.
            if (j == k_ - 1 && err > square(static_cast<double>(n_[k_ + 1] * n_[k_]) / (n_[1] * n_[1]))) break;
            if (j == k_ && (err > square(static_cast<double>(n_[k_ + 1]) / n_[1]) || H > stable_step(k_ + 1))) break;
        }
        if (accepted > 0) {
            const int kc = accepted;
            int k_new = k_;
            double h_new = hh_[kc];
            if (!opt_.fixed_order) {
                // Order selection (HNW II.9, ODEX). A line whose stability bound alone costs more
                // per unit step than line kc is not tried, and a raised line's step stays within
                // its stability interval.
                auto may_raise = [&](int j) { return j <= k_top_ && work_[j] / stable_step(j) < w_[kc]; };
                const OrderChoice c = select_order(kc, k_, k_top_, rejected, H, w_, hh_, work_, may_raise,
                                                   [&](int j) { return stable_step(j); });
                k_new = c.line;
                h_new = c.step_s;
            }
            // A step cut short by dt_max says little about the next one: keep the order and the longer step.
            if (limited) {
                h_next_ = std::max(h_next_, h_new);
            } else {
                k_ = k_new;
                h_next_ = h_new;
            }
            first_ = false;
            sys.derivative(t + H, T_[0], f1_);
            const long rhs_at_end = ++rhs_;
            // An event in the step: located on the interpolant, then refined with steps of line kc
            // itself (T_{kc,kc}) from the step's start.
            const auto event = event_in_accepted_step(
                sys, t, H, y, f0, T_[0], f1_,
                [&](double s) -> const Eigen::VectorXd* {
                    for (int j = 1; j <= kc; ++j)
                        if (!line(sys, t, y, f0, s * H, j)) return nullptr;
                    return &T_[0];
                },
                events_, f_, rhs_, y);
            if (event) return {event->s * H, event->holds};
            y = T_[0];
            end_derivative_ = rhs_ == rhs_at_end;  // no derivative call inside the step since f1 (event_in_step)
            return {H, false};
        }
        ++rejected_;
        rejected = true;
        if (unstable) {
            H *= 0.5;  // ODEX's reaction to instability
            continue;
        }
        // Rejected at line `reached` (HNW II.9): retry at the line and step the estimates favour.
        int k_new = std::min({k_, reached, k_top_});
        if (!opt_.fixed_order && k_new > 2 && w_[k_new - 1] < kLowerOrderIf * w_[k_new]) --k_new;
        if (!opt_.fixed_order) k_ = k_new;
        // Every rejected line had err > 1, so its proposal is shorter; the cap guards the lines below the window.
        H = std::min(hh_[k_new], 0.9 * H);
    }
}

}  // namespace opendraw
