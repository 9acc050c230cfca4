#include "peers.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/ublas/matrix.hpp>
#include <boost/numeric/ublas/vector.hpp>

#include "cvode_session.hpp"
#include "integrate/banded.hpp"
#include "scaled_system.hpp"

namespace opendraw::bench {

namespace {

namespace odeint = boost::numeric::odeint;
namespace ublas = boost::numeric::ublas;
using Clock = std::chrono::steady_clock;

// Output times as odeint wants them: the start time first, then the outputs after it.
// Outputs at t0 itself are answered with y0 before the integration (n_at_start of them).
struct Times {
    std::vector<double> odeint;
    std::size_t n_at_start = 0;
};

Times odeint_times(double t0, const std::vector<double>& t_out) {
    Times tt;
    tt.odeint.push_back(t0);
    for (double t : t_out) {
        if (t <= t0) ++tt.n_at_start;
        else tt.odeint.push_back(t);
    }
    return tt;
}

// First trial step: ~0.01 of the time for a component to move rtol^(1/(p+1)) of its scale
// (the controllers correct it within a few steps either way).
double initial_dt(Scaled& sc, double t0, const Eigen::VectorXd& z0, double span, double rtol, int order) {
    Eigen::VectorXd f(z0.size());
    sc.eval_or_throw(t0, z0.data(), f.data());
    const double rate = f.lpNorm<Eigen::Infinity>();
    const double dt = 0.01 * std::pow(rtol, 1.0 / (order + 1)) / std::max(rate, 1e-300);
    return std::min(dt, span);
}

// odeint's StepOverflowChecker role: called before every step, reset at every output. Limits the
// steps between two outputs like CVODE's mxstep (odeint would otherwise loop forever once the
// step size stops making progress) and counts steps where integrate_times' count is lost to an
// exception (then the interrupted step is included).
struct StepLimit {
    long* steps;
    long since_output = 0;
    void operator()() {
        if (since_output >= 10'000'000) throw std::runtime_error("more than 1e7 steps between two outputs");
        ++since_output;
        ++*steps;
    }
    void reset() { since_output = 0; }
};

// Shared by the odeint methods: copies observed z (its first dim() entries: not rosenbrock4's
// time) back to y and skips the start-time call.
template <class Vec>
struct Collector {
    const Scaled& sc;
    PeerRun& run;
    bool started = false;
    void operator()(const Vec& z, double) {
        if (!started) {  // integrate_times observes the start state at t0 first
            started = true;
            return;
        }
        run.at_outputs.push_back(Eigen::Map<const Eigen::VectorXd>(&z[0], sc.dim()).cwiseProduct(sc.scale()));
    }
};

void run_dopri5(Scaled& sc, double t0, const Eigen::VectorXd& z0, const Times& tt, double rtol, PeerRun& run) {
    using State = std::vector<double>;
    State z(z0.data(), z0.data() + z0.size());
    auto stepper = odeint::make_dense_output(rtol, 0.0, odeint::runge_kutta_dopri5<State>());
    auto rhs = [&sc](const State& x, State& dxdt, double t) { sc.eval_or_throw(t, x.data(), dxdt.data()); };
    const double dt0 = initial_dt(sc, t0, z0, tt.odeint.back() - t0, rtol, 4);
    odeint::integrate_times(stepper, rhs, z, tt.odeint.begin(), tt.odeint.end(), dt0, Collector<State>{sc, run},
                            StepLimit{&run.steps});
}

void run_bulirsch_stoer(Scaled& sc, double t0, const Eigen::VectorXd& z0, const Times& tt, double rtol, PeerRun& run) {
    using State = std::vector<double>;
    State z(z0.data(), z0.data() + z0.size());
    // factor_dxdt is irrelevant with eps_rel = 0; the interpolation error is not controlled
    // (odeint's default), as in the library's own examples.
    odeint::bulirsch_stoer_dense_out<State> stepper(rtol, 0.0, 1.0, 0.0);
    auto rhs = [&sc](const State& x, State& dxdt, double t) { sc.eval_or_throw(t, x.data(), dxdt.data()); };
    const double dt0 = initial_dt(sc, t0, z0, tt.odeint.back() - t0, rtol, 4);
    odeint::integrate_times(stepper, rhs, z, tt.odeint.begin(), tt.odeint.end(), dt0, Collector<State>{sc, run},
                            StepLimit{&run.steps});
}

// Boost 1.74's rosenbrock4 coefficients carry d4 = +0.0362 where Hairer's RODAS has -0.0362: its
// df/dt term is wrong and the method loses its order on time-dependent inputs (on a
// Prothero-Robinson toy, 1e-8 took 1e6 steps instead of 2e4). Time as an extra state, tau' = 1,
// never uses that term: the library runs unmodified and keeps its order. (tau's error estimate is
// 0, so the controller's RMS norm over n + 1 entries is sqrt(n / (n + 1)) of that over n.)
void run_rosenbrock4(Scaled& sc, double t0, const Eigen::VectorXd& z0, const Times& tt, double rtol, PeerRun& run) {
    using State = ublas::vector<double>;
    using Matrix = ublas::matrix<double>;
    const int n = sc.dim();  // the state; index n of State is tau
    State z(n + 1);
    std::copy(z0.data(), z0.data() + n, z.begin());
    z[n] = t0;
    const BandStructure band = sc.band_structure();
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
    // Forward-difference step in time for the df/dtau column: sqrt(eps) of the time scale.
    const double dt_probe = 1.5e-8 * std::max(std::abs(t0), tt.odeint.back() - t0);

    // rosenbrock4 evaluates f(x) right before the Jacobian at the same x: keep that derivative
    // so the Jacobian's base point costs no extra call.
    Eigen::VectorXd last_x(n + 1), last_f(n);
    bool have_last = false;
    auto rhs = [&](const State& x, State& dxdt, double) {
        sc.eval_or_throw(x[n], &x[0], &dxdt[0]);
        dxdt[n] = 1.0;
        std::copy(x.begin(), x.end(), last_x.data());
        std::copy(dxdt.begin(), dxdt.begin() + n, last_f.data());
        have_last = true;
    };

    BandMatrix Jb;
    Eigen::VectorXd xj(n + 1), zj(n), f0(n), ft(n), work_y(n), work_f(n);
    auto jacobian = [&](const State& x, Matrix& J, double, State& dfdt) {
        ++run.jacobians;
        std::copy(x.begin(), x.end(), xj.data());
        const double tau = x[n];
        zj = xj.head(n);
        if (have_last && xj == last_x) f0 = last_f;
        else sc.derivative(tau, zj, f0);
        // Colored forward differences: lower + upper + 1 calls, then the band into the dense matrix.
        banded_fd_jacobian(sc, tau, zj, f0, band, ones, Jb, work_y, work_f);
        J.clear();  // also the row of tau' = 1, which depends on nothing
        for (int b = 0; b < n; ++b)
            for (int r = std::max(0, b - band.upper); r <= std::min(n - 1, b + band.lower); ++r)
                J(band.order[r], band.order[b]) = Jb.at(r, b);
        // Column of tau: one more call (for autonomous systems it is exactly 0).
        sc.derivative(tau + dt_probe, zj, ft);
        for (int i = 0; i < n; ++i) J(i, n) = (ft[i] - f0[i]) / dt_probe;
        for (int i = 0; i <= n; ++i) dfdt[i] = 0.0;  // autonomous in (z, tau)
    };

    auto stepper = odeint::make_dense_output(rtol, 0.0, odeint::rosenbrock4<double>());
    const double dt0 = initial_dt(sc, t0, z0, tt.odeint.back() - t0, rtol, 3);
    odeint::integrate_times(stepper, std::make_pair(rhs, jacobian), z, tt.odeint.begin(), tt.odeint.end(), dt0,
                            Collector<State>{sc, run}, StepLimit{&run.steps});
}

// ---- CVODE ----

void run_cvode(Scaled& sc, double t0, const Eigen::VectorXd& z0, const std::vector<double>& t_out,
               std::size_t n_at_start, double rtol, PeerRun& run) {
    CvodeSession cv(sc, t0, z0, rtol);
    // CVODE's own counters (the same calls sc counts: CVODE is its only caller here).
    auto collect_counts = [&] {
        const CvodeCounts c = cv.counts();
        run.rhs = c.rhs;
        run.jacobians = c.jacobians;
        run.steps = c.steps;
    };
    try {
        for (std::size_t k = n_at_start; k < t_out.size(); ++k) {
            double t_reached = t0;
            cv.advance(t_out[k], t_reached);
            run.at_outputs.push_back(cv.state());
        }
    } catch (...) {
        collect_counts();
        throw;
    }
    collect_counts();
}

}  // namespace

std::vector<std::string> peer_methods() {
    return {"odeint_dopri5", "odeint_bulirsch_stoer", "odeint_rosenbrock4", "cvode_bdf_band"};
}

PeerRun run_peer(const std::string& method, OdeSystem& sys, double t0, const Eigen::VectorXd& y0,
                 const std::vector<double>& t_out, double rtol) {
    PeerRun run;
    const auto start = Clock::now();
    try {
        const std::vector<std::string> known = peer_methods();
        if (std::find(known.begin(), known.end(), method) == known.end())
            throw std::invalid_argument("unknown peer method");
        if (!(rtol > 0.0)) throw std::invalid_argument("rtol must be positive");
        for (std::size_t k = 0; k < t_out.size(); ++k)
            if (t_out[k] < t0 || (k > 0 && !(t_out[k] > t_out[k - 1])))
                throw std::invalid_argument("t_out must be increasing and not before t0");
        const Eigen::VectorXd scale = sys.state_scales(y0);
        if (!(scale.array() > 0.0).all() || !scale.allFinite()) throw std::invalid_argument("state scales must be positive");
        Scaled sc(sys, scale, run.rhs);
        const Eigen::VectorXd z0 = y0.cwiseQuotient(scale);
        const Times tt = odeint_times(t0, t_out);
        run.at_outputs.reserve(t_out.size());
        for (std::size_t k = 0; k < tt.n_at_start; ++k) run.at_outputs.push_back(y0);
        if (tt.odeint.size() > 1) {
            if (method == "odeint_dopri5") run_dopri5(sc, t0, z0, tt, rtol, run);
            else if (method == "odeint_bulirsch_stoer") run_bulirsch_stoer(sc, t0, z0, tt, rtol, run);
            else if (method == "odeint_rosenbrock4") run_rosenbrock4(sc, t0, z0, tt, rtol, run);
            else run_cvode(sc, t0, z0, t_out, tt.n_at_start, rtol, run);
        }
        if (run.at_outputs.size() != t_out.size()) throw std::runtime_error("integration stopped before the last output");
        for (const Eigen::VectorXd& y : run.at_outputs)
            if (!y.allFinite()) throw std::runtime_error("non-finite state at an output");
    } catch (const std::exception& e) {
        run.error = method + ": " + e.what();
    }
    run.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    return run;
}

}  // namespace opendraw::bench
