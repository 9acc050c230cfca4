// The Gragg-Bulirsch-Stoer extrapolation stepper (numerics.integrator: gbs): tolerance
// proportionality and order 2k on problems with closed-form solutions, stability-bound steps
// on a stiff problem, and the open draw through events.
#include <gtest/gtest.h>
#include <unistd.h>  // getpid

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "integrate/gragg_bulirsch_stoer.hpp"
#include "scene/loader.hpp"
#include "sim/simulation.hpp"
#include "steady_state_analysis.hpp"

using namespace opendraw;

namespace {

// x'' + 2 zeta w x' + w^2 x = 0, y = (x, v), x(0) = 1, v(0) = 0.
struct DampedOscillator : OdeSystem {
    double w = 2.0 * 3.141592653589793, zeta = 0.05;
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

struct Outcome {
    double error;
    int steps;
    long rhs, rejected;
};

// Integrates to T with steps of at most dt_max; returns the max-norm error against the exact solution.
Outcome integrate(GraggBulirschStoer& stepper, DampedOscillator& sys, double T, double dt_max) {
    Eigen::VectorXd y(2), f;
    y << 1.0, 0.0;
    double t = 0.0;
    int steps = 0;
    while (t < T) {
        sys.derivative(t, y, f);
        const double dt = stepper.step(sys, t, y, f, std::min(dt_max, T - t)).dt_taken;
        t = T - t - dt < 1e-14 ? T : t + dt;
        ++steps;
    }
    return {(y - Eigen::VectorXd(sys.exact(T))).lpNorm<Eigen::Infinity>(), steps, stepper.rhs_evaluations(),
            stepper.rejected_steps()};
}

// Prothero-Robinson: y' = -lambda (y - cos t) - sin t, y(0) = 1, solution cos t for any lambda.
struct ProtheroRobinson : OdeSystem {
    double lambda = 1e4;
    void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) override {
        d.resize(1);
        d[0] = -lambda * (y[0] - std::cos(t)) - std::sin(t);
    }
};

struct Recorder final : Observer {
    std::vector<double> eps;
    void on_sample(const Snapshot& s) override { eps.push_back(s.eps_T); }
};

}  // namespace

TEST(Gbs, GlobalErrorFollowsTheTolerance) {
    // Five periods; the state scales are 1, so rtol bounds the RMS local error of (x, v) per step.
    double previous = 0.0, loosest = 0.0;
    for (double rtol : {1e-4, 1e-6, 1e-8}) {
        DampedOscillator sys;
        GraggBulirschStoer stepper({.max_columns = 6, .rtol = rtol, .first_step_s = 0.01});
        const Outcome r = integrate(stepper, sys, 5.0, 5.0);
        std::printf("rtol %.0e: %d steps, %ld RHS, %ld rejected, next line %d, error %.2e (%.2f rtol)\n", rtol, r.steps,
                    r.rhs, r.rejected, stepper.target_columns(), r.error, r.error / rtol);
        // Global error over five periods within 10 rtol (the max over x and v, |v| up to 2 pi).
        EXPECT_LT(r.error, 10 * rtol);
        if (previous > 0) {
            EXPECT_LT(r.error, previous / 10) << "two decades of rtol must buy at least one";
        }
        if (loosest == 0.0) loosest = r.error;
        previous = r.error;
    }
    EXPECT_LT(previous, loosest / 100) << "rtol 1e-4 -> 1e-8 must reduce the error 100x";
}

TEST(Gbs, FixedOrderWithKColumnsHasOrder2k) {
    for (bool smoothing : {true, false}) {
        for (int k = 2; k <= 4; ++k) {
            // Step counts chosen so that both errors sit well above rounding and in the asymptotic range.
            const int steps = k == 2 ? 40 : k == 3 ? 20 : 10;
            auto error = [&](int n) {
                DampedOscillator sys;
                // rtol 1e10: every step is accepted, so every step is exactly dt_max
                GraggBulirschStoer stepper(
                    {.max_columns = k, .rtol = 1e10, .first_step_s = 1.0, .smoothing = smoothing, .fixed_order = true});
                const Outcome r = integrate(stepper, sys, 1.0, 1.0 / n);
                EXPECT_EQ(r.steps, n);
                EXPECT_EQ(r.rejected, 0);
                return r.error;
            };
            const double e1 = error(steps), e2 = error(2 * steps);
            const double p = std::log2(e1 / e2);
            std::printf("smoothing %d, k = %d: errors %.3e %.3e, observed order %.2f (theory %d)\n", smoothing, k, e1,
                        e2, p, 2 * k);
            EXPECT_NEAR(p, 2 * k, 0.35) << "k = " << k << ", smoothing " << smoothing;
        }
    }
}

TEST(Gbs, StabilityIntervalsOnTheNegativeRealAxis) {
    // T_{1,1} without smoothing is two midpoint substeps: 1 + z + z^2 / 2, stable on [-2, 0].
    EXPECT_NEAR(GraggBulirschStoer::real_stability_limit(1, false), 2.0, 2e-3);
    // Gragg's smoothing widens the interval of the low lines (HNW 9.13c).
    for (int k = 1; k <= 3; ++k)
        EXPECT_GT(GraggBulirschStoer::real_stability_limit(k, true), 1.2 * GraggBulirschStoer::real_stability_limit(k, false));
}

TEST(Gbs, CopesWithStabilityBoundStepsOnAStiffProblem) {
    // lambda = 1e4: accuracy alone would allow steps of ~0.1 s, stability only ~5e-4 s.
    double widest = 0.0;
    for (int k = 1; k <= 4; ++k) widest = std::max(widest, GraggBulirschStoer::real_stability_limit(k, true));
    const double line2 = GraggBulirschStoer::real_stability_limit(2, true);
    for (double rtol : {1e-4, 1e-7, 1e-10}) {
        ProtheroRobinson sys;
        GraggBulirschStoer stepper({.max_columns = 4, .rtol = rtol, .first_step_s = 0.1});
        Eigen::VectorXd y(1), f;
        y[0] = 1.0;
        double t = 0.0;
        int steps = 0;
        while (t < 1.0) {
            sys.derivative(t, y, f);
            t += stepper.step(sys, t, y, f, 1.0 - t).dt_taken;
            ++steps;
        }
        const double err = std::abs(y[0] - std::cos(t));
        std::printf("rtol %.0e: %d steps (%.2e s mean, lambda H %.2f), %ld rejected, %ld RHS, error %.2e\n", rtol,
                    steps, t / steps, sys.lambda * t / steps, stepper.rejected_steps(), stepper.rhs_evaluations(), err);
        EXPECT_NEAR(stepper.stiffness(), sys.lambda, 1e-3 * sys.lambda);
        EXPECT_LT(err, 10 * rtol);
        // A stable step never exceeds the widest line's interval: no fewer steps than that allows.
        EXPECT_GT(steps, sys.lambda / widest);
        // Without rejections, and near the bound of line 2, the cheapest per unit step here.
        EXPECT_LE(stepper.rejected_steps(), steps / 100);
        if (rtol >= 1e-7) {
            EXPECT_LT(steps, 1.2 * sys.lambda / line2);
        }
    }
}

TEST(Gbs, AgreesWithTheReferenceSchemeThroughAttachEvents) {
    // As for seulex: 2 ms from the initial state with no release (huge roll-1 adhesion): three nodes attach to roll 2.
    Scene s;
    s.web.viscosity_m2_per_s = 30.0;
    s.adhesion.roll1_N_per_m = 1e6;
    s.time.end_s = 0.002;
    s.time.sample_interval_s = 1e-4;
    s.numerics.macro_step_s = 2e-7;  // well inside the stability limit: the reference
    Recorder ref, gbs;
    const RunResult a = simulate(s, {&ref});
    s.numerics.integrator = IntegratorKind::gbs;
    s.numerics.rtol = 1e-8;
    const RunResult b = simulate(s, {&gbs});
    ASSERT_EQ(b.status == "diverged", false) << b.message;
    ASSERT_EQ(ref.eps.size(), gbs.eps.size());
    double worst = 0;
    for (std::size_t i = 0; i < ref.eps.size(); ++i) worst = std::max(worst, std::abs(ref.eps[i] - gbs.eps[i]));
    std::printf("richardson_euler %ld steps, gbs %ld steps (%ld rejected); max |eps_T difference| %.2e\n", a.steps,
                b.steps, b.rejected_steps, worst);
    EXPECT_EQ(a.final_state.attachments, b.final_state.attachments);
    EXPECT_EQ(a.final_state.nodes, b.final_state.nodes);
    EXPECT_LT(worst, 1e-7);
}

// Fig 8 (top) and Fig 9 at N = 40 through gbs (rtol 1e-6), events located on its interpolant.
TEST(Gbs, SteadyStateFig8_N40) { opendraw::testing::check_fig8_steady_state(40, IntegratorKind::gbs); }

TEST(Gbs, SceneKeySelectsIt) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("opendraw_gbs_" + std::to_string(getpid()) + ".yaml");
    std::ofstream(path) << "numerics: {integrator: gbs, rtol: 1e-7, stages: 6}\n";
    const Scene s = load_scene(path.string());
    std::filesystem::remove(path);
    EXPECT_EQ(s.numerics.integrator, IntegratorKind::gbs);
    EXPECT_EQ(s.numerics.rtol, 1e-7);
    EXPECT_EQ(s.numerics.stages, 6);
}
