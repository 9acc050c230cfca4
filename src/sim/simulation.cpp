#include "sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <memory>
#include <optional>

#include "integrate/dormand_prince_853.hpp"
#include "integrate/gragg_bulirsch_stoer.hpp"
#include "integrate/linear_implicit_extrapolation.hpp"
#include "integrate/richardson_euler.hpp"
#include "integrate/rodas.hpp"
#include "integrate/runge_kutta_chebyshev.hpp"
#include "model/initial_state.hpp"
#include "model/model.hpp"
#include "model/open_draw_system.hpp"
#include "scene/loader.hpp"
#include "scene/movie_timing.hpp"
#include "sim/verdict.hpp"

namespace opendraw {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr double kSanityStrain = 1.0;  // a bond stretched to twice its rest length is not physics
constexpr int kMaxNodes = 100000;

// A line on a terminal, rewritten in place, or (log_every_s > 0) a line per interval for a batch log.
class ProgressLine {
public:
    ProgressLine(bool tty, double log_every_s, std::string label, double start_s, double end_s)
        : tty_(tty), log_every_s_(log_every_s), label_(std::move(label)), start_s_(start_s), end_s_(end_s),
          start_(Clock::now()), last_(start_) {}
    void update(double t) {
        if (!tty_ && log_every_s_ <= 0) return;
        const auto now = Clock::now();
        if (std::chrono::duration<double>(now - last_).count() < (tty_ ? 0.25 : log_every_s_)) return;
        last_ = now;
        const double elapsed = seconds_since(start_);
        const double frac = t / end_s_;
        // The rate of this process (a resumed run's earlier part ran elsewhere).
        const double done_here = (t - start_s_) / (end_s_ - start_s_);
        const double eta = done_here > 0 ? elapsed * (1.0 - done_here) / done_here : 0.0;
        if (tty_) {
            std::fprintf(stderr, "\r  t = %.4f / %.4f s  %5.1f%%  elapsed %.0f s  ETA %.0f s   ", t, end_s_,
                         100.0 * frac, elapsed, eta);
            printed_ = true;
        } else {
            std::fprintf(stderr, "progress %s: t = %.6g / %.6g s (%.1f%%), elapsed %.0f s, ETA %.0f s\n", label_.c_str(),
                         t, end_s_, 100.0 * frac, elapsed, eta);
            std::fflush(stderr);
        }
    }
    ~ProgressLine() {
        if (printed_) std::fprintf(stderr, "\r%*s\r", 72, "");
    }

private:
    bool tty_;
    double log_every_s_;
    std::string label_;
    double start_s_, end_s_;
    Clock::time_point start_, last_;
    bool printed_ = false;
};

// Instants where an input changes abruptly: starts and ends of perturbations and their ramps.
std::vector<double> input_breakpoints(const Scene& scene) {
    std::vector<double> b;
    auto add = [&](double start, double duration, double ramp) {
        for (double x : {start, start + ramp, start + duration, start + duration + ramp})
            if (std::isfinite(x) && x > 0.0 && x < scene.time.end_s) b.push_back(x);
    };
    for (const Perturbation& p : scene.perturbations) add(p.start_s, p.duration_s, p.shape == RampShape::step ? 0.0 : p.ramp_s);
    const AirGust& g = scene.forces.air_gust;
    if (g.speed_m_per_s > 0.0) add(g.start_s, g.duration_s, g.shape == RampShape::step ? 0.0 : g.ramp_s);
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());
    return b;
}

}  // namespace

double auto_macro_step(const Scene& scene) {
    const Model m = make_model(scene);
    const PerturbationSet& p = m.perturbations;
    const double nu = m.viscosity_m2_per_s * p.max_multiplier(PerturbedQuantity::viscosity);
    const double e_star = m.youngs_modulus_Pa * p.max_multiplier(PerturbedQuantity::youngs_modulus) /
                          m.density_kg_per_m3;
    const double fastest_rate = 4.0 * nu / (m.a0 * m.a0) + 2.0 * std::sqrt(e_star) / m.a0;
    return scene.numerics.step_safety * RichardsonEuler::real_stability_limit(scene.numerics.extrapolations) /
           fastest_rate;
}

RunResult simulate(const Scene& scene, const std::vector<Observer*>& observers, const RunOptions& opts) {
    const auto wall0 = Clock::now();
    const Model model = make_model(scene);
    // A resumed run reads the checkpoint's fields in the order write_checkpoint() below writes them.
    std::optional<ArchiveReader> resume;
    WebState state;
    if (opts.resume) {
        resume.emplace(*opts.resume, "checkpoint");
        (*resume)(state);
        const std::size_t n = state.node_density.size();
        if (n < 3 || state.node_adhesion.size() != n || state.bond_modulus.size() != n - 1 ||
            state.bond_viscosity.size() != n - 1 || state.y.size() != state.layout().dim())
            resume->fail("corrupted (the web's arrays do not fit together)");
    } else {
        state = opts.initial_state ? *opts.initial_state : make_initial_state(model);
    }
    OpenDrawSystem sys(model, state);
    RunResult result;
    std::unique_ptr<Stepper> stepper;
    // Adaptive steppers' first step: a tenth of the release interval a0 / v1; error control takes over from there.
    const double first_step_s = 0.1 * model.a0 / model.v1_at(0.0);
    switch (scene.numerics.integrator) {
        case IntegratorKind::richardson_euler:
            result.macro_step_s = scene.numerics.macro_step_s > 0 ? scene.numerics.macro_step_s : auto_macro_step(scene);
            stepper = std::make_unique<RichardsonEuler>(scene.numerics.extrapolations, result.macro_step_s);
            break;
        case IntegratorKind::seulex: {
            auto seulex = std::make_unique<LinearImplicitExtrapolation>(LinearImplicitExtrapolation::Options{
                .max_lines = scene.numerics.effective_stages(), .rtol = scene.numerics.rtol, .first_step_s = first_step_s});
            seulex->use_differenced_jacobian(opts.differenced_jacobian);
            stepper = std::move(seulex);
            break;
        }
        case IntegratorKind::gbs:
            stepper = std::make_unique<GraggBulirschStoer>(GraggBulirschStoer::Options{
                .max_columns = scene.numerics.effective_stages(), .rtol = scene.numerics.rtol, .first_step_s = first_step_s});
            break;
        case IntegratorKind::rkc:
            stepper = std::make_unique<RungeKuttaChebyshev>(
                RungeKuttaChebyshev::Options{.rtol = scene.numerics.rtol, .first_step_s = first_step_s});
            break;
        case IntegratorKind::dop853:
            stepper = std::make_unique<DormandPrince853>(
                DormandPrince853::Options{.rtol = scene.numerics.rtol, .first_step_s = first_step_s});
            break;
        case IntegratorKind::rodas:
            stepper = std::make_unique<Rodas>(Rodas::Options{.rtol = scene.numerics.rtol, .first_step_s = first_step_s});
            break;
    }
    const std::vector<double> breakpoints = input_breakpoints(scene);
    std::size_t next_breakpoint = 0;
    const double end_s = scene.time.end_s;
    const double sample_s = scene.time.sample_interval_s;
    std::vector<double> profile_times = scene.outputs.profile_times_s;
    std::sort(profile_times.begin(), profile_times.end());
    std::size_t next_profile = 0;
    long next_sample = static_cast<long>(std::ceil(state.t / scene.time.sample_interval_s - 1e-9));
    // Movie frames at the schedule's exact instants (scene/movie_timing), and snapshot pictures.
    const MovieOutput& movie = scene.outputs.movie;
    const bool frames = opts.images && movie.enabled;
    const std::vector<double> frame_times = frames ? movie_frame_times(scene, kMaxMovieFrames) : std::vector<double>{};
    const double frame_slack = 1e-9 * movie.sim_seconds_per_video_second / movie.fps;
    long next_frame = static_cast<long>(std::lower_bound(frame_times.begin(), frame_times.end(), state.t - frame_slack) -
                                        frame_times.begin());
    auto frame_time = [&](long k) {
        return k < static_cast<long>(frame_times.size()) ? frame_times[k] : std::numeric_limits<double>::infinity();
    };
    std::vector<double> snapshot_times = opts.images ? scene.outputs.snapshot_times_s : std::vector<double>{};
    std::size_t next_snapshot = 0;
    // A run continued from a given state skips the instants before its start.
    while (next_profile < profile_times.size() && profile_times[next_profile] < state.t) ++next_profile;
    while (next_snapshot < snapshot_times.size() && snapshot_times[next_snapshot] < state.t) ++next_snapshot;
    long rhs_outside = 0;

    double t = state.t;
    Eigen::VectorXd f0;
    VerdictTracker verdict(scene, breakpoints.empty() ? 0.0 : breakpoints.back());
    bool settled = false;
    Snapshot snap;
    ProgressLine progress(opts.progress, opts.progress_log_every_s, scene.name, state.t, end_s);
    bool broke = false, diverged = false, interrupted = false, checkpointed = false;
    double wall_before_s = 0.0;  // of the runs this one resumes
    const int integrator_kind = static_cast<int>(scene.numerics.integrator);

    // What the loop carries from one step to the next: at the top of the loop, nothing else.
    const auto loop_fields = [&](auto& ar) {
        expect_field(ar, integrator_kind, "numerics.integrator");
        ar(f0), ar(next_sample), ar(next_profile), ar(next_frame), ar(next_snapshot), ar(next_breakpoint);
        ar(rhs_outside), ar(broke), ar(result.break_time_s), ar(result.steps), ar(wall_before_s), ar(verdict);
    };
    if (resume) {
        ArchiveReader& ar = *resume;
        double last_derivative_t = 0;
        ar(last_derivative_t);
        loop_fields(ar);
        if (f0.size() != state.y.size()) ar.fail("corrupted (the derivative does not fit the state)");
        stepper->restore(ar);
        for (Observer* o : observers) o->restore(ar);
        if (!ar.at_end()) ar.fail("corrupted (bytes after the last field)");
        // The system as the last evaluation left it (probe, snapshot arrays); f0 is the stored one.
        Eigen::VectorXd scratch;
        sys.derivative(last_derivative_t, state.y, scratch);
    } else {
        sys.derivative(t, state.y, f0);
        ++rhs_outside;
    }
    const auto write_checkpoint = [&] {
        ArchiveWriter ar;
        ar(state);
        ar(sys.last_derivative_t());
        const double wall_saved = wall_before_s;
        wall_before_s += seconds_since(wall0);
        loop_fields(ar);
        wall_before_s = wall_saved;
        stepper->save(ar);
        for (Observer* o : observers) o->save(ar);
        opts.checkpoint->write(ar.bytes(), t);
    };

    for (;;) {
        if (opts.checkpoint) {
            const CheckpointAction action = opts.checkpoint->due();
            if (action != CheckpointAction::none) write_checkpoint();
            if (action == CheckpointAction::write_and_stop) {
                checkpointed = true;
                break;
            }
        }
        // Events found at the end of the last step (or inside it, where the stepper cut it short).
        // A take-up removes nodes, so take-ups at one instant end by themselves; a release adds one,
        // so more than kMaxReleasesAtOnce of them at one instant (alone or alternating with
        // take-ups) is a cascade that would hold time still.
        constexpr int kMaxReleasesAtOnce = 8;
        int events_now = 0, releases_now = 0, roll2_releases_now = 0;
        for (; releases_now < kMaxReleasesAtOnce && events_now < state.nodes() + kMaxReleasesAtOnce &&
               sys.probe().any_event();
             ++events_now) {
            const long releases_before = state.releases, roll2_releases_before = state.roll2_releases,
                       attachments_before = state.attachments;
            if (!sys.apply_events(t)) break;
            sys.derivative(t, state.y, f0);
            ++rhs_outside;
            if (state.attachments != attachments_before)
                for (Observer* o : observers) o->on_attach(t);
            if (state.releases != releases_before)
                for (Observer* o : observers) o->on_release(t, state.phi1_rad);
            releases_now += (state.releases != releases_before) + (state.roll2_releases != roll2_releases_before);
            roll2_releases_now += state.roll2_releases != roll2_releases_before;
        }
        sys.update_health();
        const Probe& probe = sys.probe();
        if (probe.any_event() && (releases_now == kMaxReleasesAtOnce || events_now >= state.nodes() + kMaxReleasesAtOnce)) {
            // Each new boundary node leaves at once (its centrifugal force, or the tension, beats
            // the adhesion), so time would stand still.
            char buf[320];
            if (probe.release1())
                std::snprintf(buf, sizeof buf,
                              "release cascade at t = %.9g s: a new node on roll 1 is released at once (normal force "
                              "%.4g N over the adhesion %.4g N); the web cannot adhere at this speed with nodes of %.3g m",
                              t, probe.roll1_normal_force_N, probe.roll1_threshold_N, model.a0);
            else if (probe.release2())
                std::snprintf(buf, sizeof buf,
                              "release cascade at t = %.9g s: the node on roll 2 is released at once (normal force "
                              "%.4g N over the adhesion %.4g N); the web cannot stay on roll 2 at this speed: raise "
                              "adhesion.roll2_J_per_m2",
                              t, probe.roll2_normal_force_N, probe.roll2_threshold_N);
            else if (roll2_releases_now > 0)
                // A node released from roll 2 lies on its surface and is taken up again, then released.
                std::snprintf(buf, sizeof buf,
                              "release cascade at t = %.9g s: the node on roll 2 was released and taken up again %d "
                              "times at this instant; the web cannot stay on roll 2 (adhesion %.4g N): raise "
                              "adhesion.roll2_J_per_m2",
                              t, roll2_releases_now, probe.roll2_threshold_N);
            else
                std::snprintf(buf, sizeof buf,
                              "attach cascade at t = %.9g s: a free node lies inside roll 2 after %d events at this "
                              "instant",
                              t, events_now);
            result.message = buf;
            diverged = true;
            break;
        }
        if (!probe.finite || probe.eps_max > kSanityStrain || state.nodes() > kMaxNodes || state.nodes() < 3) {
            char buf[256];
            if (!probe.finite)
                std::snprintf(buf, sizeof buf, "numerical divergence at t = %.9g s: node %d has a non-finite state",
                              t, probe.first_nonfinite_node);
            else if (probe.eps_max > kSanityStrain && broke)
                // A web that broke and ran on may be torn further (one that never releases from
                // roll 1), or the integrator may have failed: both end the model's range.
                std::snprintf(buf, sizeof buf,
                              "numerical divergence at t = %.9g s: bond %d (nodes %d-%d) reached strain %.3g, after "
                              "the web broke at t = %.6g s and ran on (time.stop_at_break: false): an unstable step or "
                              "the torn web",
                              t, probe.eps_max_bond, probe.eps_max_bond, probe.eps_max_bond + 1, probe.eps_max,
                              result.break_time_s);
            else if (probe.eps_max > kSanityStrain)
                std::snprintf(buf, sizeof buf,
                              "numerical divergence at t = %.9g s: bond %d (nodes %d-%d) reached strain %.3g",
                              t, probe.eps_max_bond, probe.eps_max_bond, probe.eps_max_bond + 1, probe.eps_max);
            else
                std::snprintf(buf, sizeof buf, "numerical divergence at t = %.9g s: node count %d out of range",
                              t, state.nodes());
            result.message = buf;
            diverged = true;
            break;
        }
        // The break test leaves out the start-up from the straight web (verdict.startup_s).
        if (!broke && t >= scene.verdict.startup_s && probe.eps_max > model.break_strain) {
            broke = true;
            result.break_time_s = t;
        }

        const double sample_t = next_sample * sample_s;
        if (t >= sample_t) {
            take_snapshot(sys, t, snap);
            for (Observer* o : observers) o->on_sample(snap);
            ++next_sample;
            settled = verdict.on_sample(t, snap.eps_T, snap.phi1_deg, snap.web_length_m, model.draw_at(t), broke);
        }
        while (next_profile < profile_times.size() && t >= profile_times[next_profile]) {
            take_snapshot(sys, t, snap);
            for (Observer* o : observers) o->on_profile_time(snap);
            ++next_profile;
        }
        while (frames && frame_time(next_frame) <= end_s && t >= frame_time(next_frame)) {
            take_snapshot(sys, t, snap);
            for (Observer* o : observers) o->on_frame(snap);
            ++next_frame;
        }
        while (next_snapshot < snapshot_times.size() && t >= snapshot_times[next_snapshot]) {
            take_snapshot(sys, t, snap);
            for (Observer* o : observers) o->on_snapshot_time(snap);
            ++next_snapshot;
        }
        if (t >= end_s || (broke && scene.time.stop_at_break)) break;
        if (settled) {
            result.stopped_at_verdict = true;
            break;
        }
        if (opts.cancel && *opts.cancel) {
            interrupted = true;
            break;
        }

        double stop = std::min(end_s, next_sample * sample_s);
        if (next_profile < profile_times.size()) stop = std::min(stop, profile_times[next_profile]);
        if (frames && frame_time(next_frame) <= end_s) stop = std::min(stop, frame_time(next_frame));
        if (next_snapshot < snapshot_times.size()) stop = std::min(stop, snapshot_times[next_snapshot]);
        // Steps never straddle a kink of the inputs (a perturbation switching on, off, or ending a ramp).
        while (next_breakpoint < breakpoints.size() && breakpoints[next_breakpoint] <= t) ++next_breakpoint;
        if (next_breakpoint < breakpoints.size()) stop = std::min(stop, breakpoints[next_breakpoint]);
        Stepper::Result r{};
        try {
            r = stepper->step(sys, t, state.y, f0, stop - t);
        } catch (const std::runtime_error& e) {  // e.g. an adaptive step collapsing: a numerical failure
            result.message = std::string("numerical failure at t = ") + std::to_string(t) + " s: " + e.what();
            diverged = true;
            break;
        }
        const double t_next = (!r.cut_at_event && r.dt_taken >= stop - t) ? stop : t + r.dt_taken;
        const double t_mid = 0.5 * (t + t_next);  // roll rotation by the midpoint rule
        state.roll1_angle_rad -= model.v1_at(t_mid) / model.r1 * (t_next - t);
        state.roll2_angle_rad += model.v2_at(t_mid) / model.r2 * (t_next - t);
        t = t_next;
        state.t = t;
        if (const Eigen::VectorXd* f_end = r.cut_at_event ? nullptr : stepper->derivative_at_end()) {
            f0 = *f_end;
        } else {
            sys.derivative(t, state.y, f0);
            ++rhs_outside;
        }
        ++result.steps;
        if ((result.steps & 1023) == 0) progress.update(t);
    }

    // After a divergence snap keeps the last sampled state, the last one known to be finite.
    if (!diverged) take_snapshot(sys, t, snap);
    if (checkpointed) {
        result.status = "checkpointed";
    } else if (interrupted) {
        result.status = "interrupted";
    } else if (diverged) {
        result.status = "diverged";
    } else if (broke) {
        result.status = "break";
    } else {
        result.status = verdict.status(model.draw_at(t));
    }
    result.verdict = verdict.verdict(result.status);
    result.runaway_time_s = verdict.runaway_time_s();
    result.formation_clipped = state.formation.clipped;
    result.t_end_s = t;
    result.final_state = snap;
    if (opts.final_state) *opts.final_state = state;
    result.rhs_evaluations = stepper->rhs_evaluations() + rhs_outside;
    result.jacobian_evaluations = stepper->jacobian_evaluations();
    result.rejected_steps = stepper->rejected_steps();
    result.wall_s = wall_before_s + seconds_since(wall0);
    return result;
}

}  // namespace opendraw
