// The Gragg-Bulirsch-Stoer extrapolation stepper (numerics.integrator: gbs): tolerance
// proportionality and order 2k on problems with closed-form solutions, stability-bound steps
// on a stiff problem, and the open draw through events.
#include <gtest/gtest.h>
#include <unistd.h>  // getpid

#include <cmath>
#include <cstdio>
#include <memory>
#include <filesystem>
#include <fstream>
#include <string>

#include "integrate/gragg_bulirsch_stoer.hpp"
#include "scene/loader.hpp"
#include "sim/simulation.hpp"
#include "steady_state_analysis.hpp"
#include "stepper_fixtures.hpp"

using namespace opendraw;
using namespace opendraw::testing;

TEST(Gbs, GlobalErrorFollowsTheTolerance) {
    expect_global_error_follows_the_tolerance({1e-4, 1e-6, 1e-8}, 10.0, [](double rtol) {
        return std::make_unique<GraggBulirschStoer>(
            GraggBulirschStoer::Options{.max_columns = 6, .rtol = rtol, .first_step_s = 0.01});
    });
}

TEST(Gbs, FixedOrderWithKColumnsHasOrder2k) {
    for (bool smoothing : {true, false}) {
        for (int k = 2; k <= 4; ++k) {
            // Step counts chosen so that both errors sit well above rounding and in the asymptotic range.
            const int steps = k == 2 ? 40 : k == 3 ? 20 : 10;
            auto error = [&](int n) {
                DampedOscillator sys(0.05);
                // rtol 1e10: every step is accepted, so every step is exactly dt_max
                GraggBulirschStoer stepper(
                    {.max_columns = k, .rtol = 1e10, .first_step_s = 1.0, .smoothing = smoothing, .fixed_order = true});
                const OscillatorRun r = integrate_oscillator(stepper, sys, 1.0, 1.0 / n);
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
        ProtheroRobinson sys(1e4);
        GraggBulirschStoer stepper({.max_columns = 4, .rtol = rtol, .first_step_s = 0.1});
        Eigen::VectorXd y = Eigen::VectorXd::Ones(1);
        const double t = 1.0;
        const int steps = integrate_to(stepper, sys, y, t);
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
    expect_agreement_through_attach_events(IntegratorKind::gbs, "gbs");
}

// Issue 4, deliverable 3: the event is placed at the method's accuracy, not the interpolant's.
// gbs takes steps of 0.3-0.6 here, over which the cubic Hermite interpolant alone puts the
// crossing 7e-5 to 8e-4 early (measured); refined, it must be within 30 rtol of pi / 3.
TEST(Gbs, LocatesAnEventAtTheMethodsAccuracy) {
    for (double rtol : {1e-6, 1e-8, 1e-10}) {
        GraggBulirschStoer stepper({.max_columns = 6, .rtol = rtol, .first_step_s = 0.1});
        expect_crossing_at_method_accuracy(stepper, rtol, 30.0 * rtol);
    }
}

// A tiny dt_max is no collapse: the run loop asks for one when an event lands just before an
// output instant (seen: a movie at nu = 30 ended "step size underflow" at a frame time).
TEST(Gbs, TakesATinyStepWhenOnlyThatIsLeftBeforeAnOutput) {
    GraggBulirschStoer stepper({.max_columns = 4, .rtol = 1e-6, .first_step_s = 0.1});
    expect_a_tiny_step_is_no_collapse(stepper);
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
