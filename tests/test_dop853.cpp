// The Dormand-Prince 8(5,3) stepper (numerics.integrator: dop853): order 8 and tolerance
// proportionality on a problem with a closed-form solution, stability-bound steps on a stiff
// one, event location at the method's accuracy, and the open draw through events.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "integrate/dormand_prince_853.hpp"
#include "sim/simulation.hpp"
#include "steady_state_analysis.hpp"
#include "stepper_fixtures.hpp"

using namespace opendraw;
using namespace opendraw::testing;

// Every coefficient of the tableau enters the 8th-order conditions: one mistyped digit shows as
// an order of at most 7 here.
TEST(Dop853, FixedStepsHaveOrder8) {
    auto error = [](int n) {
        DampedOscillator sys(0.05);
        // rtol 1e10: every step is accepted, so every step is exactly dt_max.
        DormandPrince853 stepper({.rtol = 1e10, .first_step_s = 1.0});
        const OscillatorRun r = integrate_oscillator(stepper, sys, 1.0, 1.0 / n);
        EXPECT_EQ(r.steps, n);
        EXPECT_EQ(r.rejected, 0);
        EXPECT_LE(r.rhs, 13L * n + 20) << "11 stages, f at the end, one power iteration (20 at the start)";
        return r.error;
    };
    // Step counts with both errors well above rounding and in the asymptotic range.
    const double e1 = error(6), e2 = error(12);
    const double p = std::log2(e1 / e2);
    std::printf("errors %.3e %.3e, observed order %.2f (theory 8)\n", e1, e2, p);
    EXPECT_NEAR(p, 8.0, 0.35);
}

TEST(Dop853, GlobalErrorFollowsTheTolerance) {
    expect_global_error_follows_the_tolerance({1e-4, 1e-6, 1e-8, 1e-10}, 10.0, [](double rtol) {
        return std::make_unique<DormandPrince853>(DormandPrince853::Options{.rtol = rtol, .first_step_s = 0.01});
    });
}

TEST(Dop853, CopesWithStabilityBoundStepsOnAStiffProblem) {
    // lambda = 1e4: accuracy alone would allow steps of ~0.1 s, stability only ~6e-4 s.
    const double limit = DormandPrince853::real_stability_limit();
    std::printf("real stability interval [-%.3f, 0]\n", limit);
    // Wider than dopri5's 3.3 and, for 12 stages of order 8, far below the 2 s^2 = 288 of a
    // first-order Chebyshev method with as many.
    EXPECT_GT(limit, 3.3);
    EXPECT_LT(limit, 12.0);
    for (double rtol : {1e-4, 1e-7, 1e-10}) {
        ProtheroRobinson sys(1e4);
        DormandPrince853 stepper({.rtol = rtol, .first_step_s = 0.1});
        Eigen::VectorXd y = Eigen::VectorXd::Ones(1);
        const double t = 1.0;
        const int steps = integrate_to(stepper, sys, y, t);
        const double err = std::abs(y[0] - std::cos(t));
        std::printf("rtol %.0e: %d steps (lambda H %.2f), %ld rejected, %ld RHS, error %.2e\n", rtol, steps,
                    sys.lambda * t / steps, stepper.rejected_steps(), stepper.rhs_evaluations(), err);
        EXPECT_NEAR(stepper.stiffness(), sys.lambda, 1e-3 * sys.lambda);
        EXPECT_LT(err, 10 * rtol);
        // A stable step never exceeds the interval, and the cap keeps the error control from
        // probing past it: few rejections, and (where accuracy allows longer ones) steps near the bound.
        EXPECT_GT(steps, sys.lambda / limit);
        EXPECT_LE(stepper.rejected_steps(), steps / 100);
        if (rtol >= 1e-7) {
            EXPECT_LT(steps, 1.2 * sys.lambda / limit);
        }
    }
}

TEST(Dop853, AgreesWithTheReferenceSchemeThroughAttachEvents) {
    expect_agreement_through_attach_events(IntegratorKind::dop853, "dop853");
}

// Issue 4, deliverable 3: the event is placed at the method's accuracy, not the cubic Hermite
// interpolant's (over steps of ~0.5 here).
TEST(Dop853, LocatesAnEventAtTheMethodsAccuracy) {
    for (double rtol : {1e-6, 1e-8, 1e-10}) {
        DormandPrince853 stepper({.rtol = rtol, .first_step_s = 0.1});
        expect_crossing_at_method_accuracy(stepper, rtol, 30.0 * rtol);
    }
}

// A tiny dt_max is no collapse: the run loop asks for one when an event lands just before an output instant.
TEST(Dop853, TakesATinyStepWhenOnlyThatIsLeftBeforeAnOutput) {
    DormandPrince853 stepper({.rtol = 1e-6, .first_step_s = 0.1});
    expect_a_tiny_step_is_no_collapse(stepper);
}

// Fig 8 (top) and Fig 9 at N = 40 through dop853 (rtol 1e-6), events located on its interpolant.
TEST(Dop853, SteadyStateFig8_N40) { opendraw::testing::check_fig8_steady_state(40, IntegratorKind::dop853); }

TEST(Dop853, SceneKeySelectsItAndRefusesStages) {
    expect_scene_key_selects_it_and_refuses_stages("dop853", IntegratorKind::dop853);
}
