#include "cvode_events.hpp"

#include <chrono>
#include <cmath>
#include <algorithm>
#include <memory>
#include <stdexcept>

#include "cvode_session.hpp"
#include "model/model.hpp"
#include "model/open_draw_system.hpp"
#include "scaled_system.hpp"

namespace opendraw::bench {

namespace {

// The three event conditions of OpenDrawSystem::event_margin as separate root functions (CVODE
// locates each sign change on its own; their max has kinks): release from roll 1, release from
// roll 2, attach to roll 2, each in its natural unit.
constexpr int kRoots = 3;
// CVODE's root finder can land exactly on a zero of a margin, where the strict conditions of P14
// and P15 (margin > 0) do not hold yet; near a grazing attach the margin then stays 0 over CVODE's
// look-ahead and it stops with "root found at and very near t". Roots of margin - kBias hold.
// (kBias a0 is 2e-15 m at N = 160, far below the position error of any tolerance run here.)
constexpr double kBias = 1e-12;

void event_functions(OpenDrawSystem& sys, double t, const Eigen::VectorXd& y, Eigen::VectorXd& work, double* g) {
    sys.derivative(t, y, work);
    const Probe& p = sys.probe();
    g[0] = (p.roll1_normal_force_N - p.roll1_threshold_N) / p.roll1_threshold_N - kBias;
    g[1] = (p.roll2_normal_force_N - p.roll2_threshold_N) / p.roll2_threshold_N - kBias;  // -1 without roll-2 adhesion
    g[2] = p.attach_margin_m / sys.model().a0 - kBias;
}

}  // namespace

EventPeerRun run_cvode_with_events(const Scene& scene, const WebState& start, double rtol) {
    EventPeerRun run;
    const auto wall0 = std::chrono::steady_clock::now();
    try {
        if (!scene.perturbations.empty() || scene.forces.air_gust.speed_m_per_s > 0.0)
            throw std::invalid_argument("the CVODE event peer runs scenes without time-dependent inputs only");
        const Model model = make_model(scene);
        WebState state = start;
        OpenDrawSystem sys(model, state);
        const double end_s = scene.time.end_s, sample_s = scene.time.sample_interval_s;
        long next_sample = static_cast<long>(std::ceil(state.t / sample_s - 1e-9));
        double t = state.t;
        Eigen::VectorXd f;
        sys.derivative(t, state.y, f);
        ++run.rhs;

        long session_rhs = 0;  // the scaled system's calls: CVODE's, difference quotients included
        std::unique_ptr<Scaled> scaled;
        std::unique_ptr<CvodeSession> cv;
        auto close_session = [&] {
            if (!cv) return;
            const CvodeCounts c = cv->counts();
            run.jacobians += c.jacobians;
            run.steps += c.steps;
            run.rhs += c.root_evals;  // each root function evaluation is one derivative call
            cv.reset();
            scaled.reset();
        };
        Eigen::VectorXd g_work;
        auto roots = [&](double tr, const Eigen::VectorXd& y, double* g) { event_functions(sys, tr, y, g_work, g); };

        for (;;) {
            // Apply what holds at t (attach before release, cascades as simulate() does them).
            bool changed = false;
            for (int k = 0; k < 8 && sys.probe().any_event(); ++k) {
                const long releases_before = state.releases, attachments_before = state.attachments;
                if (!sys.apply_events(t)) break;
                if (state.attachments != attachments_before) run.attach_t_s.push_back(t);  // as simulate() reports them
                changed = true;
                sys.derivative(t, state.y, f);
                ++run.rhs;
                if (state.releases != releases_before) run.phi1_deg.push_back(state.phi1_rad * 180.0 / M_PI);
            }
            if (changed) {
                ++run.events;
                close_session();
            }
            sys.update_health();
            if (!sys.probe().finite) throw std::runtime_error("non-finite state at t = " + std::to_string(t));
            // A sample instant within rounding of t is taken at t (CVODE refuses a zero-length advance).
            if (t >= next_sample * sample_s - 1e-12) {
                run.eps_T.push_back(sys.probe().eps_T);
                ++next_sample;
            }
            if (t >= end_s) break;
            if (!cv) {
                scaled = std::make_unique<Scaled>(sys, sys.state_scales(state.y), session_rhs);
                cv = std::make_unique<CvodeSession>(*scaled, t, state.y.cwiseQuotient(scaled->scale()), rtol, kRoots, roots);
            }
            const double stop = std::min(end_s, next_sample * sample_s);
            double t_reached = t;
            const bool at_root = cv->advance(stop, t_reached);
            t = at_root ? t_reached : stop;
            state.y = cv->state();
            sys.derivative(t, state.y, f);
            ++run.rhs;
            if (at_root && !sys.probe().any_event())
                throw std::logic_error("CVODE returned a root at t = " + std::to_string(t) + " where no event holds");
            state.t = t;
            if (!at_root && sys.probe().any_event()) ++run.late_events;
        }
        close_session();
        run.rhs += session_rhs;
        run.final_state = state;
    } catch (const std::exception& e) {
        run.error = std::string("cvode_bdf_band with roots: ") + e.what();
    }
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return run;
}

}  // namespace opendraw::bench
