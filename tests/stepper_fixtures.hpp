// Shared fixtures of the stepper tests: a damped oscillator with its closed-form solution, and the
// Prothero-Robinson problem, and the comparison of an adaptive stepper with the reference scheme through attach events.
#pragma once

#include <unistd.h>  // getpid

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "integrate/ode_system.hpp"
#include "integrate/stepper.hpp"
#include "scene/loader.hpp"
#include "sim/simulation.hpp"

namespace opendraw::testing {

// x'' + 2 zeta w x' + w^2 x = 0, y = (x, v), x(0) = 1, v(0) = 0.
struct DampedOscillator : OdeSystem {
    explicit DampedOscillator(double zeta_ = 0.1) : zeta(zeta_) {}
    double w = 2.0 * 3.141592653589793, zeta;
    void derivative(double, const Eigen::VectorXd& y, Eigen::VectorXd& d) override {
        d.resize(2);
        d[0] = y[1];
        d[1] = -w * w * y[0] - 2 * zeta * w * y[1];
    }
    Eigen::Vector2d exact(double t) const {
        const double wd = w * std::sqrt(1 - zeta * zeta), a = zeta * w;
        const double x = std::exp(-a * t) * (std::cos(wd * t) + a / wd * std::sin(wd * t));
        const double v = -std::exp(-a * t) * (w * w / wd) * std::sin(wd * t);
        return {x, v};
    }
};

// Prothero-Robinson: y' = -lambda (y - cos t) - sin t, y(0) = 1, solution cos t for any lambda.
struct ProtheroRobinson : OdeSystem {
    explicit ProtheroRobinson(double lambda_) : lambda(lambda_) {}
    double lambda;
    void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) override {
        d.resize(1);
        d[0] = -lambda * (y[0] - std::cos(t)) - std::sin(t);
    }
    BandStructure band_structure() const override { return {{0}, 0, 0}; }
};

// Steps `sys` from (0, y) to T with steps of at most dt_max, the last one ending at T (a step
// within 1e-14 of it counts as reaching it); y is left at the end state. Returns the steps taken.
inline int integrate_to(Stepper& stepper, OdeSystem& sys, Eigen::VectorXd& y, double T,
                        double dt_max = std::numeric_limits<double>::infinity()) {
    Eigen::VectorXd f;
    double t = 0.0;
    int steps = 0;
    while (t < T) {
        sys.derivative(t, y, f);
        const double dt = stepper.step(sys, t, y, f, std::min(dt_max, T - t)).dt_taken;
        t = T - t - dt < 1e-14 ? T : t + dt;
        ++steps;
    }
    return steps;
}

struct OscillatorRun {
    double error;  // max norm against the closed form at T
    int steps;
    long rhs, rejected;
};

// The damped oscillator from (1, 0) to T with steps of at most dt_max.
inline OscillatorRun integrate_oscillator(Stepper& stepper, DampedOscillator& sys, double T, double dt_max) {
    Eigen::VectorXd y(2);
    y << 1.0, 0.0;
    const int steps = integrate_to(stepper, sys, y, T, dt_max);
    return {(y - Eigen::VectorXd(sys.exact(T))).lpNorm<Eigen::Infinity>(), steps, stepper.rhs_evaluations(),
            stepper.rejected_steps()};
}

// q'' = -q from q = 1: the event margin 0.5 - q crosses zero at t = pi / 3 exactly.
struct OscillatorCrossing final : OdeSystem {
    double q = 1.0;
    void derivative(double, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) override {
        dydt.resize(2);
        dydt << y[1], -y[0];
        q = y[0];
    }
    bool event_pending() const override { return event_margin() > 0.0; }
    double event_margin() const override { return 0.5 - q; }
    BandStructure band_structure() const override { return {{0, 1}, 1, 1}; }
};

// The same in the reduced (q, v) form the web uses, where seulex solves for v only.
struct OscillatorCrossingReduced final : OdeSystem {
    OscillatorCrossing full;
    void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) override { full.derivative(t, y, dydt); }
    bool event_pending() const override { return full.event_pending(); }
    double event_margin() const override { return full.event_margin(); }
    SecondOrderStructure second_order_structure() const override { return {{0}, {1}, {}, 0, 0}; }
};

// Steps OscillatorCrossing (or System) up to its event: the state handed back must be past the
// crossing, and the crossing and the state within `tolerance` of the exact ones.
template <class System = OscillatorCrossing>
void expect_crossing_at_method_accuracy(Stepper& stepper, double rtol, double tolerance) {
    System sys;
    Eigen::VectorXd y(2), f;
    y << 1.0, 0.0;
    double t = 0.0, last_step = 0.0;
    for (int i = 0; i < 100000; ++i) {
        sys.derivative(t, y, f);
        const Stepper::Result r = stepper.step(sys, t, y, f, 10.0);
        t += r.dt_taken;
        last_step = r.dt_taken;
        if (r.cut_at_event) break;
    }
    std::printf("rtol %.0e: event at t = %.15f (error %.2e), q - 0.5 = %.2e, last step %.3f\n", rtol, t,
                t - std::numbers::pi / 3, y[0] - 0.5, last_step);
    EXPECT_LT(y[0], 0.5) << "the state handed back must be past the crossing";
    EXPECT_LT(std::abs(t - std::numbers::pi / 3), tolerance) << rtol;
    EXPECT_LT(std::abs(y[0] - std::cos(t)), tolerance) << rtol;
}

// A tiny dt_max is no collapse: the run loop asks for one when an event lands just before an
// output instant (seen: a movie at nu = 30 ended "step size underflow" at a frame time).
inline void expect_a_tiny_step_is_no_collapse(Stepper& stepper) {
    OscillatorCrossing sys;
    Eigen::VectorXd y(2), f;
    y << 1.0, 0.0;
    sys.derivative(0.0, y, f);
    Stepper::Result r{};
    ASSERT_NO_THROW(r = stepper.step(sys, 0.0, y, f, 1e-16));
    EXPECT_EQ(r.dt_taken, 1e-16);
    EXPECT_FALSE(r.cut_at_event);
    sys.derivative(1e-16, y, f);
    EXPECT_GT(stepper.step(sys, 1e-16, y, f, 10.0).dt_taken, 1e-3) << "the step size recovers at once";
}

struct EpsTRecorder final : Observer {
    std::vector<double> eps;
    void on_sample(const Snapshot& s) override { eps.push_back(s.eps_T); }
};

struct ReferenceComparison {
    RunResult reference, candidate;
    std::size_t reference_samples = 0, candidate_samples = 0;
    double worst_eps_T = 0;  // max |eps_T difference| over the common samples
};

// 2 ms from the initial state with no release (huge roll-1 adhesion): three nodes attach to roll 2.
// The reference is richardson_euler well inside its stability limit; the candidate runs at rtol 1e-8.
inline ReferenceComparison compare_through_attach_events(IntegratorKind candidate) {
    Scene s;
    s.web.viscosity_m2_per_s = 30.0;
    s.adhesion.roll1_N_per_m = 1e6;
    s.time.end_s = 0.002;
    s.time.sample_interval_s = 1e-4;
    s.numerics.integrator = IntegratorKind::richardson_euler;
    s.numerics.macro_step_s = 2e-7;
    EpsTRecorder ref, cand;
    ReferenceComparison c;
    c.reference = simulate(s, {&ref});
    s.numerics.integrator = candidate;
    s.numerics.rtol = 1e-8;
    c.candidate = simulate(s, {&cand});
    c.reference_samples = ref.eps.size();
    c.candidate_samples = cand.eps.size();
    for (std::size_t i = 0; i < std::min(ref.eps.size(), cand.eps.size()); ++i)
        c.worst_eps_T = std::max(c.worst_eps_T, std::abs(ref.eps[i] - cand.eps[i]));
    return c;
}

// The candidate must not diverge, must sample as the reference does, take the same attach events
// and end with the same nodes, and stay within 1e-7 of the reference in eps_T.
inline void expect_agreement_through_attach_events(IntegratorKind candidate, const char* name) {
    const ReferenceComparison c = compare_through_attach_events(candidate);
    ASSERT_EQ(c.candidate.status == "diverged", false) << c.candidate.message;
    ASSERT_EQ(c.reference_samples, c.candidate_samples);
    std::printf("richardson_euler %ld steps, %s %ld steps (%ld rejected); max |eps_T difference| %.2e\n",
                c.reference.steps, name, c.candidate.steps, c.candidate.rejected_steps, c.worst_eps_T);
    EXPECT_EQ(c.reference.final_state.attachments, c.candidate.final_state.attachments);
    EXPECT_EQ(c.reference.final_state.nodes, c.candidate.final_state.nodes);
    EXPECT_LT(c.worst_eps_T, 1e-7);
}

// Five periods of the damped oscillator (zeta 0.05; its state scales are 1, so rtol bounds the
// RMS local error of (x, v) per step) at each of `rtols` (from loose to tight): the global error
// within `factor` rtol (the max over x and v, |v| up to 2 pi), at least ten times smaller per two
// decades of rtol, and over the whole range smaller by the rtols' ratio over 100.
template <class System = DampedOscillator>
void expect_global_error_follows_the_tolerance(const std::vector<double>& rtols, double factor,
                                               const std::function<std::unique_ptr<Stepper>(double)>& make) {
    double previous = 0.0, loosest = 0.0;
    for (double rtol : rtols) {
        System sys(0.05);
        const std::unique_ptr<Stepper> stepper = make(rtol);
        const OscillatorRun r = integrate_oscillator(*stepper, sys, 5.0, 5.0);
        std::printf("rtol %.0e: %d steps, %ld RHS, %ld rejected, error %.2e (%.2f rtol)\n", rtol, r.steps, r.rhs,
                    r.rejected, r.error, r.error / rtol);
        EXPECT_LT(r.error, factor * rtol);
        if (previous > 0) {
            EXPECT_LT(r.error, previous / 10) << "two decades of rtol must buy at least one";
        }
        if (loosest == 0.0) loosest = r.error;
        previous = r.error;
    }
    EXPECT_LT(previous, loosest * 100 * rtols.back() / rtols.front());
}

// Prothero-Robinson at lambda = 1e6 over 2 s, where an explicit method needs 2e6 steps: a stiff
// stepper (make(rtol)) must take steps set by accuracy (fewer than 400) and meet 10 rtol, at
// rtol 1e-4, 1e-6 and 1e-8.
inline void expect_accuracy_sized_steps_on_a_stiff_problem(const std::function<std::unique_ptr<Stepper>(double)>& make) {
    for (double rtol : {1e-4, 1e-6, 1e-8}) {
        ProtheroRobinson sys(1e6);
        const std::unique_ptr<Stepper> stepper = make(rtol);
        Eigen::VectorXd y = Eigen::VectorXd::Ones(1);
        const int steps = integrate_to(*stepper, sys, y, 2.0);
        const double err = std::abs(y[0] - std::cos(2.0));
        std::printf("rtol %.0e: %d steps, %ld rejected, error %.2e\n", rtol, steps, stepper->rejected_steps(), err);
        EXPECT_LT(steps, 400);
        EXPECT_LT(err, 10 * rtol);
    }
}

// `numerics: {integrator: <key>, rtol: 1e-7}` selects `kind` with that rtol, and numerics.stages
// is refused for it, the error naming the key and the integrator.
inline void expect_scene_key_selects_it_and_refuses_stages(const std::string& key, IntegratorKind kind) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("opendraw_" + key + "_" + std::to_string(getpid()) + ".yaml");
    std::ofstream(path) << "numerics: {integrator: " << key << ", rtol: 1e-7}\n";
    const Scene s = load_scene(path.string());
    EXPECT_EQ(s.numerics.integrator, kind);
    EXPECT_EQ(s.numerics.rtol, 1e-7);
    std::ofstream(path) << "numerics: {integrator: " << key << ", stages: 6}\n";
    try {
        load_scene(path.string());
        ADD_FAILURE() << "numerics.stages must be refused for " << key;
    } catch (const std::exception& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("numerics.stages"), std::string::npos) << what;
        EXPECT_NE(what.find(key), std::string::npos) << what;
    }
    std::filesystem::remove(path);
}

}  // namespace opendraw::testing
