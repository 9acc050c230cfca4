// The linearly implicit extrapolation stepper (numerics.integrator: seulex): error control on a
// stiff problem, and agreement with the paper's scheme on the open draw through attach events.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>

#include "integrate/linear_implicit_extrapolation.hpp"
#include "sim/simulation.hpp"
#include "stepper_fixtures.hpp"

using namespace opendraw;
using namespace opendraw::testing;


TEST(Seulex, TakesAccuracySizedStepsOnAStiffProblemAndMeetsItsTolerance) {
    expect_accuracy_sized_steps_on_a_stiff_problem([](double rtol) {
        return std::make_unique<LinearImplicitExtrapolation>(
            LinearImplicitExtrapolation::Options{.rtol = rtol, .first_step_s = 1e-3});
    });
}

TEST(Seulex, AgreesWithTheReferenceSchemeThroughAttachEvents) {
    const ReferenceComparison c = compare_through_attach_events(IntegratorKind::seulex);
    ASSERT_EQ(c.reference_samples, c.candidate_samples);
    std::printf("richardson_euler %ld steps, seulex %ld steps; max |eps_T difference| %.2e\n", c.reference.steps,
                c.candidate.steps, c.worst_eps_T);
    EXPECT_EQ(c.reference.final_state.attachments, c.candidate.final_state.attachments);
    EXPECT_EQ(c.reference.final_state.nodes, c.candidate.final_state.nodes);
    EXPECT_LT(c.worst_eps_T, 1e-7);
}

namespace {

// The damped oscillator in the reduced (q, v) form the web uses.
struct SecondOrderOscillator final : DampedOscillator {
    SecondOrderStructure second_order_structure() const override { return {{0}, {1}, {}, 0, 0}; }
};

struct ReuseRun {
    int steps = 0;
    long jacobians = 0;
    double error = 0;
};

ReuseRun run_to(OdeSystem& sys, double rtol, double t_end, Eigen::VectorXd y,
                const std::function<Eigen::VectorXd(double)>& exact) {
    LinearImplicitExtrapolation stepper({.rtol = rtol, .first_step_s = 1e-3});
    ReuseRun r;
    r.steps = integrate_to(stepper, sys, y, t_end);
    r.jacobians = stepper.jacobian_evaluations();
    r.error = (y - exact(t_end)).cwiseAbs().maxCoeff();
    return r;
}

}  // namespace

// Issue 4, deliverable 3, as for gbs: the crossing at the method's accuracy. The refinement steps
// on from the last accurate state short of the crossing with as few lines as its estimate allows
// (two, mostly), so this also checks that those short steps keep the accuracy.
TEST(Seulex, LocatesAnEventAtTheMethodsAccuracy) {
    for (double rtol : {1e-6, 1e-8, 1e-10}) {
        LinearImplicitExtrapolation stepper({.max_lines = 10, .rtol = rtol, .first_step_s = 0.1});
        expect_crossing_at_method_accuracy(stepper, rtol, 30.0 * rtol);
    }
}

// The same in the reduced (q, v) form the web uses, where the lines solve for v only and every
// line's first substep takes its coupling term from products formed once per start.
TEST(Seulex, LocatesAnEventAtTheMethodsAccuracyInTheReducedForm) {
    for (double rtol : {1e-6, 1e-8, 1e-10}) {
        LinearImplicitExtrapolation stepper({.max_lines = 10, .rtol = rtol, .first_step_s = 0.1});
        expect_crossing_at_method_accuracy<OscillatorCrossingReduced>(stepper, rtol, 30.0 * rtol);
    }
}

// The Jacobians of these problems do not change along the solution, so a reused one is exact. At
// rtol 1e-6 and below the stepper must keep it for several steps (at 1e-4 the steps run near the
// renewal threshold of the error model and it need not), and at every tolerance the error must
// still meet it, in the full banded form and in the reduced second-order form.
TEST(Seulex, ReusesItsJacobianAcrossStepsAndStillMeetsItsTolerance) {
    for (double rtol : {1e-4, 1e-6, 1e-8}) {
        ProtheroRobinson pr(1e6);
        const ReuseRun a = run_to(pr, rtol, 2.0, Eigen::VectorXd::Ones(1),
                                  [](double t) { return Eigen::VectorXd::Constant(1, std::cos(t)); });
        SecondOrderOscillator osc;
        const ReuseRun b = run_to(osc, rtol, 2.0, Eigen::Vector2d(1.0, 0.0),
                                  [&](double t) { return Eigen::VectorXd(osc.exact(t)); });
        std::printf("rtol %.0e: Prothero-Robinson %d steps, %ld Jacobians, error %.2e; oscillator %d steps, %ld "
                    "Jacobians, error %.2e\n", rtol, a.steps, a.jacobians, a.error, b.steps, b.jacobians, b.error);
        for (const ReuseRun& r : {a, b}) {
            EXPECT_LE(r.jacobians, r.steps);
            if (rtol <= 1e-6) {
                EXPECT_LE(4 * r.jacobians, r.steps);
            }
            EXPECT_LT(r.error, 10 * rtol);
        }
    }
}
