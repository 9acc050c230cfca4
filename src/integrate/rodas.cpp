#include "integrate/rodas.hpp"

#include "integrate/event_location.hpp"
#include "integrate/step_control.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace opendraw {

namespace {

constexpr int S = Rodas::kStages;

// RODAS4's coefficients in the transformed form of Hairer's RODAS code (HNW II, Sec IV.7): stage i
// solves (I / (gamma H) - J) k_i = f(t + alpha_i H, y + sum_j a_ij k_j)
// + sum_j (c_ij / H) k_j + gamma_i H df/dt; the solution is y + sum_j m_j k_j, the embedded
// (order 3) one differs from it by k_6.
constexpr double kGamma = 0.25;
constexpr double kAlpha[S] = {0.0, 0.386, 0.21, 0.63, 1.0, 1.0};
constexpr double kGammaSum[S] = {0.25, -0.1043, 0.1035, -0.0362, 0.0, 0.0};
constexpr double kA[S][S] = {
    {},
    {1.544},
    {0.9466785280815826, 0.2557011698983284},
    {3.314825187068521, 2.896124015972201, 0.9986419139977817},
    {1.221224509226641, 6.019134481288629, 12.53708332932087, -0.6878860361058950},
    {1.221224509226641, 6.019134481288629, 12.53708332932087, -0.6878860361058950, 1.0},
};
constexpr double kC[S][S] = {
    {},
    {-5.6688},
    {-2.430093356833875, -0.2063599157091915},
    {-0.1073529058151375, -9.594562251023355, -20.47028614809616},
    {7.496443313967647, -10.24680431464352, -33.99990352819905, 11.70890893206160},
    {8.083246795921522, -7.981132988064893, -31.52159432874371, 16.31930543123136, -6.058818238834054},
};
// The solution's weights: stiffly accurate, y_1 = (stage 6's state) + k_6.
constexpr double kM[S] = {1.221224509226641, 6.019134481288629, 12.53708332932087, -0.6878860361058950, 1.0, 1.0};

// Step control as in RODAS: h_new = H / clamp(err^(1/4) / 0.9, 1/6, 5).
constexpr StepControl kControl{.exponent = 0.25, .safe = 0.9, .fac_min = 0.2, .fac_max = 6.0};
constexpr int kMaxRejections = 60;
// The first step after a restart tries this multiple of the last accepted one after a restart of
// the same kind. On the web a release's first step needs about 2 us where the steps before it
// took 30 us (the released node's transient): from the step before, RODAS's control took four
// rejections to get there. On (b), 0.1 s at rtol 1e-6, N = 40 / 160: 2251 / 7483 rejections and
// 0.158 / 2.33 s without the memory; 311 / 931 and 0.144 / 1.62 s with 1.1 (1.0: 36 / 12
// rejections, 0.142 / 1.75 s, the steps never growing back; 1.2: 507 / 1253, 0.137 / 1.66 s).
constexpr double kRestartGrowth = 1.1;
// An event's crossing is sought until the margin past it is within this share of rtol, as seulex.
constexpr double kEventMarginShare = 0.1;

}  // namespace

Rodas::Rodas(const Options& options) : opt_(options), h_next_(options.first_step_s) {}

void Rodas::update_structure(const OdeSystem& sys, const Eigen::VectorXd& y) {
    if (!jac_.update_structure(sys, y, "rodas")) return;
    const int n = jac_.unknowns();
    rhs_v_.resize(n);
    if (jac_.reduced()) rhs_q_.resize(n);
}

void Rodas::compute_jacobian(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0) {
    ++jacobians_;
    factored_for_ = 0.0;
    rhs_ += jac_.compute(sys, t, y, f0, scales_);
}

bool Rodas::factor(double a) {
    if (factored_for_ == a) return true;
    jac_.assemble(a, M_);
    factored_for_ = M_.factor() ? a : 0.0;
    return factored_for_ != 0.0;
}

void Rodas::solve(double a, Eigen::VectorXd& x) {
    if (!jac_.reduced()) {
        const std::vector<int>& order = jac_.band().order;
        const int dim = static_cast<int>(order.size());
        for (int b = 0; b < dim; ++b) rhs_v_[b] = x[order[b]];
        M_.solve(rhs_v_.data());
        for (int b = 0; b < dim; ++b) x[order[b]] = rhs_v_[b];
        return;
    }
    // With J = [[0, I, 0], [K, C, D], [0, 0, 0]] for (q, v, other), (I - a J) x = r is
    //   x_other = r_other,  (I - a C - a^2 K) x_v = r_v + a K r_q + a D r_other,  x_q = r_q + a x_v.
    const SecondOrderStructure& second = jac_.second();
    const int n = static_cast<int>(second.v.size());
    const int* v = second.v.data();
    const int* q = second.q.data();
    double* rv = rhs_v_.data();
    double* rq = rhs_q_.data();
    for (int b = 0; b < n; ++b) rv[b] = x[v[b]], rq[b] = x[q[b]];
    jac_.K().multiply_add(a, rq, rv);
    for (std::size_t o = 0; o < second.other.size(); ++o) rhs_v_ += (a * x[second.other[o]]) * jac_.other_columns()[o];
    M_.solve(rv);
    for (int b = 0; b < n; ++b) {
        x[v[b]] = rv[b];
        x[q[b]] = rq[b] + a * rv[b];
    }
}

bool Rodas::stages(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0, double H) {
    const double a = kGamma * H;
    if (!factor(a)) return false;
    const Eigen::Index n = y.size();
    stage_y_.resize(n);
    for (int i = 0; i < S; ++i) {
        const Eigen::VectorXd* f = &f0;
        if (i > 0) {
            double* out = stage_y_.data();
            const double* yp = y.data();
            for (Eigen::Index c = 0; c < n; ++c) {
                double acc = yp[c];
                for (int j = 0; j < i; ++j) acc += kA[i][j] * k_[j][c];
                out[c] = acc;
            }
            sys.derivative(t + kAlpha[i] * H, stage_y_, stage_f_);
            ++rhs_;
            f = &stage_f_;
        }
        // k_i = gamma H (I - gamma H J)^{-1} (f_i + sum_j (c_ij / H) k_j + gamma_i H f_t).
        Eigen::VectorXd& k = k_[i];
        k.resize(n);
        const double* fp = f->data();
        const double ft_w = a * kGammaSum[i] * H;
        for (Eigen::Index c = 0; c < n; ++c) {
            double acc = a * fp[c];
            for (int j = 0; j < i; ++j) acc += kGamma * kC[i][j] * k_[j][c];
            if (time_dependent_) acc += ft_w * f_t_[c];
            k[c] = acc;
        }
        solve(a, k);
    }
    y_new_.resize(n);
    for (Eigen::Index c = 0; c < n; ++c) {
        double acc = y[c];
        for (int j = 0; j < S; ++j) acc += kM[j] * k_[j][c];
        y_new_[c] = acc;
    }
    return y_new_.allFinite() && k_[S - 1].allFinite();
}

double Rodas::error_norm() const {
    const Eigen::VectorXd& e = k_[S - 1];
    double sum = 0.0;
    for (Eigen::Index i = 0; i < e.size(); ++i) {
        const double x = e[i] / (opt_.rtol * scales_[i]);
        sum += x * x;
    }
    return std::sqrt(sum / static_cast<double>(e.size()));
}

Stepper::Result Rodas::step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0, double dt_max) {
    end_derivative_ = false;
    // The scales change only with the layout (the state's size), as in gbs and dop853.
    if (scales_.size() != y.size()) scales_ = sys.state_scales(y);
    // A change of the state's size is an event's restart (a node released or attached): its
    // transient wants a step of its own, not the one before the event.
    const int restart = dim_ < 0 || y.size() == dim_ ? -1 : (y.size() > dim_ ? 0 : 1);
    dim_ = y.size();
    update_structure(sys, y);
    dt_max = std::min(dt_max, sys.max_step_s());  // the system's events' resolution
    double H = std::min(h_next_, dt_max);
    if (restart >= 0 && restart_step_s_[restart] > 0.0) H = std::min(H, kRestartGrowth * restart_step_s_[restart]);
    compute_jacobian(sys, t, y, f0);
    time_dependent_ = sys.depends_on_time();
    if (time_dependent_) {
        const double dt_probe = 1e-7 * std::max(H, 1e-12) + 1e-15;
        sys.derivative(t + dt_probe, y, f_t_);
        ++rhs_;
        f_t_ = (f_t_ - f0) / dt_probe;
    }
    bool rejected = false;
    for (int attempt = 0;; ++attempt) {
        if (attempt > kMaxRejections)
            throw std::runtime_error("rodas: step rejected " + std::to_string(kMaxRejections) + " times at H = " +
                                     std::to_string(H) + " s");
        if (rejected && H < 1e-14) throw std::runtime_error("rodas: step size underflow");
        const bool finite = stages(sys, t, y, f0, H);
        const double err = finite ? error_norm() : std::numeric_limits<double>::infinity();
        if (!(err <= 1.0)) {
            ++rejected_;
            rejected = true;
            H = finite ? kControl.after_rejection(H, err) : 0.25 * H;
            continue;
        }
        if (restart >= 0) restart_step_s_[restart] = H;
        h_next_ = kControl.after_acceptance(H, err, rejected, H >= dt_max, h_next_);
        sys.derivative(t + H, y_new_, f1_);
        const long rhs_at_end = ++rhs_;
        // An event in the step: located on the interpolant, then refined with steps of the method
        // itself from the step's start (the start's Jacobian, only the factorization is new).
        const auto event = event_in_accepted_step(
            sys, t, H, y, f0, y_new_, f1_, [&](double s) { return stages(sys, t, y, f0, s * H) ? &y_new_ : nullptr; },
            events_, work_f_, rhs_, y, kEventMarginShare * opt_.rtol);
        if (event) return {event->s * H, event->holds};
        y = y_new_;
        end_derivative_ = rhs_ == rhs_at_end;  // no derivative call inside the step since f1 (event_in_step)
        return {H, false};
    }
}

}  // namespace opendraw
