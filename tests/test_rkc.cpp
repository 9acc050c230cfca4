// The Runge-Kutta-Chebyshev stepper (numerics.integrator: rkc): its stability polynomial, second
// order and tolerance proportionality on closed-form problems, steps far past the explicit
// Euler bound on a stiff one, event location, and the open draw through events.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "integrate/runge_kutta_chebyshev.hpp"
#include "sim/simulation.hpp"
#include "steady_state_analysis.hpp"
#include "stepper_fixtures.hpp"

using namespace opendraw;
using namespace opendraw::testing;

namespace {

struct Outcome {
    double error;
    int steps;
    long rhs;
};

// Integrates the damped oscillator, or Prothero-Robinson, to T; max-norm error at T.
template <class System, class Exact>
Outcome integrate(RungeKuttaChebyshev& stepper, System& sys, Eigen::VectorXd y, double T, Exact exact) {
    const int steps = integrate_to(stepper, sys, y, T);
    return {(y - exact(T)).template lpNorm<Eigen::Infinity>(), steps, stepper.rhs_evaluations()};
}

}  // namespace

// SSV 1997: with eps = 2/13 the interval is about 0.653 s^2 (2/3 (s^2 - 1)(1 - 2 eps / 15)); the
// stage rule 1 + sqrt(1 + 1.54 h rho) must stay inside it.
TEST(Rkc, StabilityIntervalGrowsAsSSquared) {
    for (int s : {2, 5, 10, 40}) {
        const double beta = RungeKuttaChebyshev::real_stability_limit(s);
        std::printf("s = %d: real stability interval %.3f (%.4f s^2)\n", s, beta, beta / (s * s));
        EXPECT_NEAR(beta, 2.0 / 3.0 * (s * s - 1) * (1.0 - 4.0 / 195.0), 0.05 * s * s);
        // The largest h rho that picks s stages: 1.54 h rho = (s - 1)^2 - 1.
        const double h_rho = ((s - 1.0) * (s - 1.0) - 1.0) / 1.54;
        EXPECT_EQ(RungeKuttaChebyshev::stages_for(h_rho / 1.0001, 1.0), s - 1 < 2 ? 2 : s - 1);
        EXPECT_LT(h_rho, RungeKuttaChebyshev::real_stability_limit(s - 1 < 2 ? 2 : s - 1) + 1e-9);
    }
}

// Local error per step held at rtol with a second-order method: h ~ rtol^(1/3), so the global
// error goes as rtol^(2/3) (measured: 6.3-6.5 rtol^(2/3)), not as rtol. Two decades of rtol must
// give at least 10x (theory 21.5x), and the error stay within 20 rtol^(2/3).
TEST(Rkc, GlobalErrorFollowsTheTolerance) {
    double previous = 0.0;
    for (double rtol : {1e-4, 1e-6, 1e-8}) {
        RungeKuttaChebyshev stepper({.rtol = rtol, .first_step_s = 1e-3});
        DampedOscillator sys(0.1);
        Eigen::VectorXd y0(2);
        y0 << 1.0, 0.0;
        const Outcome o = integrate(stepper, sys, y0, 3.0, [&](double T) { return Eigen::VectorXd(sys.exact(T)); });
        std::printf("rtol %.0e: %d steps, %ld RHS, error %.2e (%.2f rtol)\n", rtol, o.steps, o.rhs, o.error,
                    o.error / rtol);
        EXPECT_LT(o.error, 20.0 * std::pow(rtol, 2.0 / 3.0));
        if (previous > 0.0) {
            EXPECT_LT(o.error, previous / 10.0);
        }
        previous = o.error;
    }
}

// Prothero-Robinson with lambda = 1e5: explicit Euler needs h < 2e-5; rkc takes steps set by the
// slow solution cos t, many times longer, with s ~ sqrt(h lambda) stages, and stays accurate.
TEST(Rkc, StepsFarPastTheExplicitBoundOnAStiffProblem) {
    for (double rtol : {1e-4, 1e-7}) {
        RungeKuttaChebyshev stepper({.rtol = rtol, .first_step_s = 1e-6});
        ProtheroRobinson sys(1e5);
        Eigen::VectorXd y0(1);
        y0 << 1.0;
        const Outcome o = integrate(stepper, sys, y0, 2.0, [](double T) { return Eigen::VectorXd::Constant(1, std::cos(T)); });
        const double mean_step = 2.0 / o.steps;
        std::printf("rtol %.0e: %d steps (mean %.2e s, %.0fx the Euler bound), %ld rejected, last s = %d, %ld RHS, error %.2e\n",
                    rtol, o.steps, mean_step, mean_step / 2e-5, stepper.rejected_steps(), stepper.last_stages(), o.rhs, o.error);
        EXPECT_GT(mean_step, 20.0 * 2e-5);
        EXPECT_LT(o.error, 10.0 * rtol);
        // Rejections are few; their count moves with rounding (at rtol 1e-7, 16 of 430 steps with
        // generic x86-64 code, 24 of 429 with -march=native's fused multiply-adds).
        EXPECT_LE(stepper.rejected_steps(), 0.1 * o.steps);
    }
}

// Issue 4, deliverable 3: the crossing refined with rkc steps has the method's accuracy, its
// global error of about 6 rtol^(2/3) (above).
TEST(Rkc, LocatesAnEventAtTheMethodsAccuracy) {
    for (double rtol : {1e-6, 1e-8}) {
        RungeKuttaChebyshev stepper({.rtol = rtol, .first_step_s = 0.01});
        expect_crossing_at_method_accuracy(stepper, rtol, 20.0 * std::pow(rtol, 2.0 / 3.0));
    }
}

TEST(Rkc, AgreesWithTheReferenceSchemeThroughAttachEvents) {
    expect_agreement_through_attach_events(IntegratorKind::rkc, "rkc");
}

// Fig 8 (top) and Fig 9 at N = 40 through rkc (rtol 1e-6).
TEST(Rkc, SteadyStateFig8_N40) { opendraw::testing::check_fig8_steady_state(40, IntegratorKind::rkc); }
