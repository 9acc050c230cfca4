#include "integrate/linear_implicit_extrapolation.hpp"

#include "integrate/event_location.hpp"
#include "integrate/order_selection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace opendraw {

namespace {

// Step-size factors: h_j = H * kSafe2 * (kSafe1 / err_j)^(1/j), within [0.2, 4] H (SEULEX's bounds).
constexpr double kSafe1 = 0.8, kSafe2 = 0.93, kFacMin = 0.2, kFacMax = 4.0;
// Cost of one line's banded factorization and of one substep's solve (with the K product), in
// derivative calls, as measured on the web (docs/results/integrators-record.md).
constexpr double kFactorCost = 1.5, kSolveCost = 1.2;
// A Jacobian, in derivative calls (the web's analytic one is about 5; the differenced one 24):
// a fixed cost per step, which favours the higher lines a little.
constexpr double kJacobianCost = 5.0;
// An event's crossing is sought until the margin past it is within this share of rtol: the
// margins are relative and the state is accurate to rtol, so resolving it further buys nothing
// (docs/results/integrators-record.md has the measurement).
constexpr double kEventMarginShare = 0.1;
// A refinement step within this share of the length that the lines from its start were last
// factored for keeps their factors: a W-method with W = (1 +- 0.01) J, whose lines keep the
// extrapolation's expansion (one W for all lines) and are near L-stable. A wider share moved the
// attach times (docs/results/integrators-record.md).
constexpr double kMatrixReuse = 0.01;

}  // namespace

LinearImplicitExtrapolation::LinearImplicitExtrapolation(const Options& options)
    : opt_(options),
      h_next_(options.first_step_s),
      work_(options.max_lines + 1),
      hh_(options.max_lines + 1),
      w_(options.max_lines + 1),
      err_(options.max_lines + 1),
      fresh_error_(options.max_lines + 1, 0.0),
      lines_lu_(options.max_lines + 1),
      lu_h_(options.max_lines + 1, 0.0),
      lu_jacobian_(options.max_lines + 1, -1),
      T_(options.max_lines) {
    if (opt_.max_lines < 2) throw std::invalid_argument("seulex: the error estimate needs at least two lines");
    opt_.fixed_order = opt_.fixed_order || opt_.max_lines == 2;  // two lines leave no order to choose
    // Line j: n_j = j substeps, j - 1 derivative calls (f0 is shared), one factorization and j
    // solves; every step adds the Jacobian, df/dt and the end point's f1.
    work_[0] = kJacobianCost + 2.0;
    for (int j = 1; j <= opt_.max_lines; ++j) work_[j] = work_[j - 1] + (j - 1) + kFactorCost + j * kSolveCost;
    k_top_ = opt_.fixed_order ? opt_.max_lines : std::max(2, opt_.max_lines - 1);
    // First line from the tolerance, about 0.6 digits per line as ODEX (orders here are half ODEX's).
    k_ = opt_.fixed_order ? opt_.max_lines : std::clamp(static_cast<int>(-std::log10(opt_.rtol) * 0.6 + 1.5), 2, k_top_);
}

void LinearImplicitExtrapolation::prepare_first_coupling(const Eigen::VectorXd& f0) {
    if (!jac_.reduced() || (coupling_start_ == &f0 && coupling_jacobian_ == jacobians_)) return;
    const SecondOrderStructure& second = jac_.second();
    const int n = static_cast<int>(second.v.size());
    auto coupling = [&](const Eigen::VectorXd& g, Eigen::VectorXd& out) {
        for (int b = 0; b < n; ++b) rhs_banded_[b] = g[second.q[b]];
        out.setZero(n);
        jac_.K().multiply_add(1.0, rhs_banded_.data(), out.data());
        for (std::size_t o = 0; o < second.other.size(); ++o) out += g[second.other[o]] * jac_.other_columns()[o];
    };
    coupling(f0, coupling_f0_);
    if (time_dependent_) coupling(f_t_, coupling_ft_);
    coupling_start_ = &f0;
    coupling_jacobian_ = jacobians_;
}

// The web's layout (SecondOrderStructure::interleaved): the same operations as the indexed loops
// of substep(), in the same order per entry, over the two runs; restrict-qualified, so they
// vectorise. r = h f (+ h2 f_t when f_t is given).
void LinearImplicitExtrapolation::gather_interleaved(double h, const Eigen::VectorXd& f, double h2,
                                                     const Eigen::VectorXd* f_t, double* __restrict rv,
                                                     double* __restrict rq) const {
    const SecondOrderStructure& second = jac_.second();
    const int m = static_cast<int>(second.v.size()) / 2;
    const int vx = second.v[0], vy = second.v[1], qx = second.q[0], qy = second.q[1];
    const double* __restrict g = f.data();
    if (f_t) {
        const double* __restrict gt = f_t->data();
        for (int i = 0; i < m; ++i) {
            rv[2 * i] = h * g[vx + i] + h2 * gt[vx + i], rv[2 * i + 1] = h * g[vy + i] + h2 * gt[vy + i];
            rq[2 * i] = h * g[qx + i] + h2 * gt[qx + i], rq[2 * i + 1] = h * g[qy + i] + h2 * gt[qy + i];
        }
    } else
        for (int i = 0; i < m; ++i) {
            rv[2 * i] = h * g[vx + i], rv[2 * i + 1] = h * g[vy + i];
            rq[2 * i] = h * g[qx + i], rq[2 * i + 1] = h * g[qy + i];
        }
}

void LinearImplicitExtrapolation::scatter_interleaved(double hm, const double* __restrict rv,
                                                      const double* __restrict rq, Eigen::VectorXd& out) const {
    const SecondOrderStructure& second = jac_.second();
    const int m = static_cast<int>(second.v.size()) / 2;
    double* __restrict ovx = out.data() + second.v[0];
    double* __restrict ovy = out.data() + second.v[1];
    double* __restrict oqx = out.data() + second.q[0];
    double* __restrict oqy = out.data() + second.q[1];
    for (int i = 0; i < m; ++i) {
        ovx[i] += rv[2 * i], ovy[i] += rv[2 * i + 1];
        oqx[i] += rq[2 * i] + hm * rv[2 * i], oqy[i] += rq[2 * i + 1] + hm * rv[2 * i + 1];
    }
}

void LinearImplicitExtrapolation::substep(double h, double hm, const Eigen::VectorXd& f, bool first_substep,
                                          Eigen::VectorXd& out) {
    // (I - h J) delta = r with r = h f(t_m, y_m) + h^2 df/dt: the linearly implicit Euler of the
    // system with time as a state, which keeps the extrapolation's error expansion for
    // time-dependent inputs. With matrices made for hm != h (the refinement's W-method,
    // W = (hm / h) J, hm within kMatrixReuse of h) the time column scales alike: h hm df/dt.
    if (!jac_.reduced()) {
        if (time_dependent_) delta_ = h * f + (h * hm) * f_t_;
        else delta_ = h * f;
        const std::vector<int>& order = jac_.band().order;
        const int dim = static_cast<int>(order.size());
        for (int b = 0; b < dim; ++b) rhs_banded_[b] = delta_[order[b]];
        M_->solve(rhs_banded_.data());
        for (int b = 0; b < dim; ++b) out[order[b]] += rhs_banded_[b];
        return;
    }
    // With J = [[0, I, 0], [K, C, D], [0, 0, 0]] for (q, v, other):
    //   d_other = r_other,  (I - h C - h^2 K) d_v = r_v + h K r_q + h D r_other,  d_q = r_q + h d_v
    // (h the matrix's hm throughout). r is gathered from f (and f_t) straight into the reduced
    // order, and d added into out.
    const SecondOrderStructure& second = jac_.second();
    const int n = static_cast<int>(second.v.size());
    const int* v = second.v.data();
    const int* q = second.q.data();
    double* rv = rhs_v_.data();
    double* rq = rhs_banded_.data();
    const double h2 = h * hm;
    if (interleaved_) {
        gather_interleaved(h, f, h2, time_dependent_ ? &f_t_ : nullptr, rv, rq);
    } else if (time_dependent_) {
        for (int b = 0; b < n; ++b) {
            rv[b] = h * f[v[b]] + h2 * f_t_[v[b]];
            rq[b] = h * f[q[b]] + h2 * f_t_[q[b]];
        }
    } else {
        for (int b = 0; b < n; ++b) {
            rv[b] = h * f[v[b]];
            rq[b] = h * f[q[b]];
        }
    }
    auto r_other = [&](std::size_t o) {
        const int i = second.other[o];
        return time_dependent_ ? h * f[i] + h2 * f_t_[i] : h * f[i];
    };
    if (first_substep) {
        // r_q = h f0_q + h hm f_t_q (and so r_other): hm K r_q + hm D r_other from the start's products.
        rhs_v_ += (hm * h) * coupling_f0_;
        if (time_dependent_) rhs_v_ += (hm * h2) * coupling_ft_;
    } else {
        jac_.K().multiply_add(hm, rq, rv);
        for (std::size_t o = 0; o < second.other.size(); ++o) rhs_v_ += (hm * r_other(o)) * jac_.other_columns()[o];
    }
    M_->solve(rv);
    if (interleaved_) scatter_interleaved(hm, rv, rq, out);
    else
        for (int b = 0; b < n; ++b) {
            out[v[b]] += rv[b];
            out[q[b]] += rq[b] + hm * rv[b];
        }
    for (std::size_t o = 0; o < second.other.size(); ++o) out[second.other[o]] += r_other(o);
}

bool LinearImplicitExtrapolation::line(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                                       double H, int j, double H_matrix) {
    const int n = j;
    const double h = H / n;
    const double hm = H_matrix > 0.0 ? H_matrix / n : h;
    // Line j's factors are kept while neither its h nor the Jacobian changes: steps of one length
    // under a reused Jacobian (dt_max-bound runs) factor nothing.
    M_ = &lines_lu_[j];
    if (lu_h_[j] != hm || lu_jacobian_[j] != jacobians_) {
        jac_.assemble(hm, *M_);
        lu_h_[j] = hm;
        lu_jacobian_[j] = jacobians_;
        if (!M_->factor()) {
            lu_h_[j] = 0.0;
            return false;
        }
    }
    // The tableau holds increments y_n - y: the extrapolation's weights grow fast with the line
    // (the harmonic sequence's), and on absolute positions (metres from roll 1's centre) their
    // rounding put a floor of ~1e-9 a0 under 10 lines; increments are ~H v, 300x smaller.
    Eigen::VectorXd& out = T_[j - 1];
    out.setZero(y.size());
    prepare_first_coupling(f0);
    for (int m = 0; m < n; ++m) {
        const Eigen::VectorXd* f = &f0;
        if (m > 0) {
            work_y_ = y + out;
            sys.derivative(t + m * h, work_y_, f_);
            ++rhs_;
            f = &f_;
        }
        substep(h, hm, *f, m == 0, out);
    }
    if (!out.allFinite()) return false;
    // Aitken-Neville for an error expansion in powers of h (HNW IV.9):
    // T_{j,m+1} = T_{j,m} + (T_{j,m} - T_{j-1,m}) / (n_j / n_{j-m} - 1).
    // Before, T_[i] holds T_{j-1,j-1-i}; after, T_[i] holds T_{j,j-i}.
    for (int i = j - 2; i >= 0; --i) T_[i] = T_[i + 1] + (T_[i + 1] - T_[i]) / (static_cast<double>(n) / (i + 1) - 1.0);
    return true;
}

double LinearImplicitExtrapolation::fresh_part(int j, double H) const {
    // Line j's own fit, or the nearest line's below it that was fitted.
    for (int i = j; i >= 2; --i)
        if (fresh_error_[i] > 0.0) return fresh_error_[i] * std::pow(H, i);
    return 0.0;
}

double LinearImplicitExtrapolation::scaled_difference() const {
    // Root-mean-square of the scaled error, as in Hairer's and SUNDIALS' codes: a transient at one
    // node after a release is measured against the whole web, not alone.
    double sum = 0.0;
    for (Eigen::Index i = 0; i < T_[0].size(); ++i) {
        const double e = (T_[0][i] - T_[1][i]) / (opt_.rtol * scales_[i]);
        sum += e * e;
    }
    return std::sqrt(sum / static_cast<double>(T_[0].size()));
}

double LinearImplicitExtrapolation::estimate(int j, double H) {
    const double err = scaled_difference();
    // T_{j,j-1} has order j - 1, so the estimate of its local error scales as H^j.
    const double expo = 1.0 / j;
    const double shrink = std::clamp(std::pow(err / kSafe1, expo) / kSafe2, 1.0 / kFacMax, 1.0 / kFacMin);
    hh_[j] = H / shrink;
    w_[j] = work_[j] / hh_[j];
    err_[j] = err;
    return err;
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
// The fresh part of the model varies along the solution (and with the line the step ends on):
// only an error beyond this multiple of it is put down to the Jacobian's age.
constexpr double kFreshSpread = 2.0;
// A bound on the age in accepted steps, as CVODE's 51 steps between Jacobians.
constexpr int kMaxJacobianAge = 50;
// An analytic Jacobian's bound, kept only over steps of one length. On (b) at N = 160 (steps at
// dt_max, an event every 5 steps) a bound of 2 made the run 8 % faster, 3 10 %, 4 7 % (15
// rejections against 3) and 6 3 % slower (224 rejections): the stale Jacobian's extra lines.
constexpr int kMaxRepeatAge = 3;

}  // namespace

bool LinearImplicitExtrapolation::update_structure(const OdeSystem& sys, const Eigen::VectorXd& y) {
    if (!jac_.update_structure(sys, y, "linear implicit extrapolation")) return false;
    interleaved_ = jac_.second().interleaved();
    const int n = jac_.unknowns();
    rhs_banded_.resize(n);
    if (jac_.reduced()) rhs_v_.resize(n);
    return true;
}

void LinearImplicitExtrapolation::compute_jacobian(OdeSystem& sys, double t, const Eigen::VectorXd& y,
                                                   const Eigen::VectorXd& f0) {
    ++jacobians_;
    rhs_ += jac_.compute(sys, t, y, f0, scales_, differences_only_);
    jacobian_age_ = 0;
}

Stepper::Result LinearImplicitExtrapolation::step(OdeSystem& sys, double t, Eigen::VectorXd& y,
                                                  const Eigen::VectorXd& f0, double dt_max) {
    end_derivative_ = false;
    // The scales change only with the layout (the state's size), as in the other steppers.
    if (scales_.size() != y.size()) scales_ = sys.state_scales(y);
    coupling_start_ = nullptr;  // a new f0 and f_t
    dt_max = std::min(dt_max, sys.max_step_s());  // the system's events' resolution
    double H = std::min(h_next_, dt_max);
    // An analytic Jacobian (about 5 derivative calls on the web, against about 60 for a step of 7
    // lines) is renewed every step: the smaller steps a stale one forces cost more (on (a) at
    // N = 160 and rtol 1e-10: 2937 steps with reuse against 973 without). Except when this step
    // repeats the last one's length, as dt_max-bound runs do: then reuse keeps every line's
    // factors too, for up to kMaxRepeatAge steps while the error model allows it.
    const bool repeats = H == last_step_s_;
    bool fresh = update_structure(sys, y) || jacobian_age_ < 0 || jacobian_age_ >= kMaxJacobianAge ||
                 (jac_.analytic() && (!repeats || jacobian_age_ >= kMaxRepeatAge));
    // The step control aims line k's error at kSafe1 kSafe2^k; the model's fit, made at another
    // step and perhaps another line, is held to that.
    const double fresh_expected = std::min(fresh_part(k_, H), kSafe1 * std::pow(kSafe2, k_));
    if (!fresh && fresh_expected + stale_error_ * jacobian_age_ > kRenewAt) {
        fresh = true;
        stale_error_ *= kForget;
    }
    if (fresh) compute_jacobian(sys, t, y, f0);
    // df/dt by a forward difference over a step-relative interval, every step of a system with
    // inputs in time (one call): the time column of the augmented system's Jacobian, exact at
    // (t, y) even when J is reused, so the h^2 f_t term follows fast inputs as before.
    time_dependent_ = sys.depends_on_time();
    if (time_dependent_) {
        const double dt_probe = 1e-7 * std::max(h_next_, 1e-12) + 1e-15;
        sys.derivative(t + dt_probe, y, f_t_);
        ++rhs_;
        f_t_ = (f_t_ - f0) / dt_probe;
    }

    bool rejected = false;
    for (;;) {
        const bool limited = H >= dt_max;
        // The first step and a step cut short by dt_max were not sized for line k: any converged line will do.
        const bool any_line = first_ || limited;
        const int last = opt_.fixed_order ? opt_.max_lines : std::min(k_ + 1, opt_.max_lines);
        int accepted = 0, reached = 0;
        bool failed = false;
        double err = 1e300;
        for (int j = 1; j <= last; ++j) {
            if (!line(sys, t, y, f0, H, j)) {
                failed = true;
                break;
            }
            if (j == 1) continue;
            err = estimate(j, H);
            reached = j;
            if (opt_.fixed_order) {
                if (j == last && err <= 1.0) accepted = j;
                continue;
            }
            if (err <= 1.0 && (any_line || j >= k_ - 1)) {
                accepted = j;
                break;
            }
            // Convergence monitor (HNW II.9, in powers of h): stop when even line k + 1 cannot be
            // expected to converge, the error shrinking about like n_1 / n_{j+1} per line.
            if (j == k_ - 1 && err > static_cast<double>((k_ + 1) * k_)) break;
            if (j == k_ && err > static_cast<double>(k_ + 1)) break;
        }
        // Fit of the Jacobian's error model, on rejected attempts too.
        if (!failed && reached > 0) {
            if (jacobian_age_ == 0) {
                for (int j = 2; j <= reached; ++j) fresh_error_[j] = err_[j] / std::pow(H, j);
            } else if (fresh_error_[reached] > 0.0) {
                stale_error_ = std::min(1.0, std::max(0.0, err - kFreshSpread * fresh_part(reached, H)) / jacobian_age_);
            }
        }
        if (accepted > 0) {
            ++jacobian_age_;
            last_step_s_ = H;
            const int kc = accepted;
            int k_new = k_;
            double h_new = hh_[kc];
            if (!opt_.fixed_order) {
                const OrderChoice c = select_order(
                    kc, k_, k_top_, rejected, H, w_, hh_, work_, [&](int j) { return j <= k_top_; },
                    [](int) { return std::numeric_limits<double>::infinity(); });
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
            end_ = y + T_[0];
            sys.derivative(t + H, end_, f1_);
            const long rhs_at_end = ++rhs_;
            // An event may also hold inside a long step only (a node grazing roll 2 and leaving
            // it before the step's end): the system checks the step's path for one.
            const double s_end = event_in_step(sys, t, H, y, f0, end_, f1_, inside_, work_f_, rhs_);
            if (s_end > 0.0) {
                // Located on the interpolant, then refined with steps of line kc itself: the cubic
                // Hermite interpolant misses the stiff components' relaxation over a long step
                // (at 100 us steps it put an attach's state 1e-4 off in eps_T).
                double slope = 0.0;
                const double s_h =
                    locate_event_on_hermite(sys, t, H, y, f0, end_, f1_, interp_, work_f_, &slope, s_end);
                interp_ = s_end < 1.0 ? inside_ : end_;  // where the event holds, should no refined state be kept
                // Each state that the refinement finds short of the crossing becomes the start of
                // its next step (the anchor): after the first iterate the steps left are short,
                // and the lines they need (as many as the step control's estimate asks, at least
                // two, at most kc) are few.
                event_y_ = y;
                anchor_f_ = f0;
                double anchor_s = 0.0;
                // Length (in s) of the step whose matrices the lines from this anchor last made:
                // the main step's at first, -1 once the anchor moves (none from it yet). A step
                // within kMatrixReuse of it uses them.
                double matrix_len = 1.0;
                auto margin_after_step = [&](double s) {
                    const double len = s - anchor_s;
                    if (!(std::abs(len / matrix_len - 1.0) <= kMatrixReuse)) matrix_len = len;
                    for (int j = 1; j <= kc; ++j) {
                        if (!line(sys, t + anchor_s * H, event_y_, anchor_f_, len * H, j, matrix_len * H))
                            return std::numeric_limits<double>::quiet_NaN();
                        if (j >= 2 && scaled_difference() <= 1.0) break;
                    }
                    end_ = event_y_ + T_[0];
                    sys.derivative(t + s * H, end_, work_f_);
                    ++rhs_;
                    const double g = sys.event_margin();
                    if (!(g > 0.0)) {
                        event_y_ = end_, anchor_f_ = work_f_, anchor_s = s, matrix_len = -1.0;
                        if (coupling_start_ == &anchor_f_) coupling_start_ = nullptr;
                    }
                    return g;
                };
                const auto [s, holds] =
                    refine_event_by_steps(H, s_h, slope, margin_after_step, [&] { interp_ = end_; }, s_end,
                                          kEventMarginShare * opt_.rtol);
                y = interp_;
                // The caller applies the event here: contacts and the node count change.
                if (holds) jacobian_age_ = -1;
                return {s * H, holds};
            }
            y = end_;
            end_derivative_ = rhs_ == rhs_at_end;  // no derivative call inside the step since f1 (event_in_step)
            return {H, false};
        }
        ++rejected_;
        rejected = true;
        // As in SEULEX, a rejected step is retried with a Jacobian at its start, unless its error
        // is that of the step size alone.
        if (jacobian_age_ > 0 && (failed || stale_error_ * jacobian_age_ > kStaleShare * err)) compute_jacobian(sys, t, y, f0);
        if (failed || reached == 0) {
            H *= 0.25;
        } else {
            int k_new = std::min({k_, reached, k_top_});
            if (!opt_.fixed_order && k_new > 2 && w_[k_new - 1] < kLowerOrderIf * w_[k_new]) --k_new;
            if (!opt_.fixed_order) k_ = k_new;
            H = std::min(hh_[k_new], 0.9 * H);
        }
        if (H < 1e-14) throw std::runtime_error("seulex: step size underflow");
    }
}

}  // namespace opendraw
