#include "integrate/runge_kutta_chebyshev.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "integrate/event_location.hpp"

namespace opendraw {

namespace {

constexpr double kDamping = 2.0 / 13.0;  // eps of w0 = 1 + eps / s^2: keeps |P_s| <= 1 - eps/3 inside the interval
// The power method approaches rho from below; rkc.f's safety factor.
constexpr double kRhoSafety = 1.2;
constexpr int kMaxStages = 1000;  // rounding grows with s; rkc.f's bound at rtol 1e-6 is about 500
constexpr int kPowerRestartIterations = 20;
constexpr int kMaxRejections = 100;

}  // namespace

RungeKuttaChebyshev::RungeKuttaChebyshev(const Options& options) : opt_(options), h_next_(options.first_step_s) {}

int RungeKuttaChebyshev::stages_for(double h, double rho) {
    return std::clamp(1 + static_cast<int>(std::sqrt(1.0 + 1.54 * h * rho)), 2, kMaxStages);
}

double RungeKuttaChebyshev::real_stability_limit(int s) {
    // P_s(z) = a_s + b_s T_s(w0 + w1 z), with b_s = T_s''(w0) / T_s'(w0)^2 and a_s = 1 - b_s T_s(w0).
    const double w0 = 1.0 + kDamping / (s * s);
    double t0 = 1.0, t1 = w0, d0 = 0.0, d1 = 1.0, dd0 = 0.0, dd1 = 0.0;
    for (int j = 2; j <= s; ++j) {
        const double t2 = 2 * w0 * t1 - t0, d2 = 2 * w0 * d1 - d0 + 2 * t1, dd2 = 2 * w0 * dd1 - dd0 + 4 * d1;
        t0 = t1, t1 = t2, d0 = d1, d1 = d2, dd0 = dd1, dd1 = dd2;
    }
    const double w1 = d1 / dd1, b = dd1 / (d1 * d1), a = 1.0 - b * t1;
    auto P = [&](double z) {
        const double x = w0 + w1 * z;
        double p0 = 1.0, p1 = x;
        for (int j = 2; j <= s; ++j) p0 = std::exchange(p1, 2 * x * p1 - p0);
        return a + b * p1;
    };
    double x = 0.0;
    const double dx = 1e-3 * s;
    while (x < 2.0 * s * s && std::abs(P(-(x + dx))) <= 1.0) x += dx;
    return x;
}

void RungeKuttaChebyshev::advance(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                                  double H, int s) {
    // rkc.f's recurrence (SSV 1997, eq. 2.5): T_j, T_j' and T_j'' at w0 give the stage coefficients.
    const double w0 = 1.0 + kDamping / (s * s);
    const double temp1 = w0 * w0 - 1.0, temp2 = std::sqrt(temp1);
    const double arg = s * std::log(w0 + temp2);
    const double w1 = std::sinh(arg) * temp1 / (std::cosh(arg) * s * temp2 - w0 * std::sinh(arg));
    double bjm1 = 1.0 / ((2.0 * w0) * (2.0 * w0)), bjm2 = bjm1;
    // Stage 1: Y_1 = y + mu~_1 H f0.
    double mus = w1 * bjm1;
    yjm2_ = y;
    yjm1_ = y + (H * mus) * f0;
    double thjm2 = 0.0, thjm1 = mus;
    double zjm1 = w0, zjm2 = 1.0, dzjm1 = 1.0, dzjm2 = 0.0, d2zjm1 = 0.0, d2zjm2 = 0.0;
    for (int j = 2; j <= s; ++j) {
        const double zj = 2.0 * w0 * zjm1 - zjm2;
        const double dzj = 2.0 * w0 * dzjm1 - dzjm2 + 2.0 * zjm1;
        const double d2zj = 2.0 * w0 * d2zjm1 - d2zjm2 + 4.0 * dzjm1;
        const double bj = d2zj / (dzj * dzj);
        const double ajm1 = 1.0 - zjm1 * bjm1;
        const double mu = 2.0 * w0 * bj / bjm1, nu = -bj / bjm2;
        mus = mu * w1 / w0;
        sys.derivative(t + H * thjm1, yjm1_, work_);
        ++rhs_;
        // Y_j = (1 - mu - nu) y + mu Y_{j-1} + nu Y_{j-2} + mu~ H f(Y_{j-1}) + gamma~ H f0, gamma~ = -a_{j-1} mu~.
        y_new_ = mu * yjm1_ + nu * yjm2_ + (1.0 - mu - nu) * y + (H * mus) * (work_ - ajm1 * f0);
        const double thj = mu * thjm1 + nu * thjm2 + mus * (1.0 - ajm1);
        yjm2_.swap(yjm1_);
        yjm1_.swap(y_new_);
        thjm2 = thjm1, thjm1 = thj;
        bjm2 = bjm1, bjm1 = bj;
        zjm2 = zjm1, zjm1 = zj;
        dzjm2 = dzjm1, dzjm1 = dzj;
        d2zjm2 = d2zjm1, d2zjm1 = d2zj;
    }
    y_new_.swap(yjm1_);  // Y_s
}

Stepper::Result RungeKuttaChebyshev::step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                                          double dt_max) {
    const bool new_layout = scales_.size() != y.size();
    if (new_layout) {
        scales_ = sys.state_scales(y);
        for (Eigen::VectorXd* v : {&y_new_, &f1_, &yjm1_, &yjm2_, &work_}) v->resize(y.size());
    }
    const double rho = kRhoSafety * spectral_radius_.update(sys, t, y, f0, scales_,
                                                           new_layout ? kPowerRestartIterations : 1, rhs_);
    dt_max = std::min(dt_max, sys.max_step_s());  // the system's events' resolution
    double H = std::min(h_next_, dt_max);
    // At the stage bound the step is what s stages keep stable.
    const double h_stage_cap = (static_cast<double>(kMaxStages) * kMaxStages - 1.0) / (1.54 * rho);
    H = std::min(H, h_stage_cap);
    bool rejected = false;
    for (int attempt = 0;; ++attempt) {
        if (attempt > kMaxRejections)
            throw std::runtime_error("rkc: step rejected " + std::to_string(kMaxRejections) + " times at H = " +
                                     std::to_string(H) + " s");
        if (rejected && H < 1e-14) throw std::runtime_error("rkc: step size underflow");
        s_ = stages_for(H, rho);
        advance(sys, t, y, f0, H, s_);
        sys.derivative(t + H, y_new_, f1_);
        ++rhs_;
        // rkc.f's local error estimate: (12 (y_n - y_n+1) + 6 H (f_n + f_n+1)) / 15, RMS against rtol scales.
        double sum = 0.0;
        bool finite = true;
        for (Eigen::Index i = 0; i < y.size(); ++i) {
            const double est = 0.8 * (y[i] - y_new_[i]) + 0.4 * H * (f0[i] + f1_[i]);
            const double e = est / (opt_.rtol * scales_[i]);
            sum += e * e;
            finite = finite && std::isfinite(y_new_[i]);
        }
        const double err = finite ? std::sqrt(sum / static_cast<double>(y.size())) : 1e300;
        if (err > 1.0) {
            ++rejected_;
            rejected = true;
            H *= finite ? std::max(0.1, 0.8 / std::cbrt(err)) : 0.25;
            continue;
        }
        // Step proposal: rkc.f's PI-like rule, from the first step on the plain one; no growth after a rejection.
        double fac = 10.0;
        if (err > 0.0) {
            if (h_old_ > 0.0 && err_old_ > 0.0)
                fac = std::min(fac, 0.8 * H * std::cbrt(err_old_) / (h_old_ * std::cbrt(err * err)));
            else
                fac = std::min(fac, 0.8 / std::cbrt(err));
        }
        if (rejected) fac = std::min(fac, 1.0);
        const double h_new = std::max(0.1, fac) * H;
        const bool limited = H >= dt_max;
        h_next_ = limited ? std::max(h_next_, h_new) : h_new;
        h_old_ = H;
        err_old_ = std::max(err, 1e-10);
        const int stages = s_;
        const auto event = event_in_accepted_step(
            sys, t, H, y, f0, y_new_, f1_,
            [&](double frac) -> const Eigen::VectorXd* {
                advance(sys, t, y, f0, frac * H, stages);
                return y_new_.allFinite() ? &y_new_ : nullptr;
            },
            events_, work_, rhs_, y);
        if (event) return {event->s * H, event->holds};
        y = y_new_;
        return {H, false};
    }
}

}  // namespace opendraw
