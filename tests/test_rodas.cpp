// The RODAS4 Rosenbrock stepper (numerics.integrator: rodas): order 4 in both of its linear
// algebra forms and through its df/dt terms, accuracy-sized steps on a stiff problem, tolerance
// proportionality, event location at the method's accuracy, and the open draw through events.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "integrate/rodas.hpp"
#include "sim/simulation.hpp"
#include "steady_state_analysis.hpp"
#include "stepper_fixtures.hpp"

using namespace opendraw;
using namespace opendraw::testing;

namespace {

// The damped oscillator with the band structure the stepper needs: full banded (x, v), or the
// reduced (q, v) form the web uses, where the stages solve for v only.
struct BandedOscillator final : DampedOscillator {
    explicit BandedOscillator(double zeta) : DampedOscillator(zeta) {}
    bool depends_on_time() const override { return false; }
    BandStructure band_structure() const override { return {{0, 1}, 1, 1}; }
};
struct ReducedOscillator final : DampedOscillator {
    explicit ReducedOscillator(double zeta) : DampedOscillator(zeta) {}
    bool depends_on_time() const override { return false; }
    SecondOrderStructure second_order_structure() const override { return {{0}, {1}, {}, 0, 0}; }
};

// Observed order of fixed steps (rtol 1e10 accepts every step) on the oscillator over one period.
template <class System>
double fixed_step_order() {
    auto error = [](int n) {
        System sys(0.05);
        Rodas stepper({.rtol = 1e10, .first_step_s = 1.0});
        const OscillatorRun r = integrate_oscillator(stepper, sys, 1.0, 1.0 / n);
        EXPECT_EQ(r.steps, n);
        EXPECT_EQ(r.rejected, 0);
        // Five new stages, f at the end, and the Jacobian's differences in the banded form (three calls).
        EXPECT_LE(r.rhs, 9L * n);
        return r.error;
    };
    const double e1 = error(20), e2 = error(40);
    const double p = std::log2(e1 / e2);
    std::printf("errors %.3e %.3e, observed order %.2f (theory 4)\n", e1, e2, p);
    return p;
}

}  // namespace

// Every coefficient enters the order conditions: a mistyped one shows as an order of at most 3.
TEST(Rodas, FixedStepsHaveOrder4InTheBandedForm) { EXPECT_NEAR(fixed_step_order<BandedOscillator>(), 4.0, 0.3); }
TEST(Rodas, FixedStepsHaveOrder4InTheReducedForm) { EXPECT_NEAR(fixed_step_order<ReducedOscillator>(), 4.0, 0.3); }

// Prothero-Robinson with a moderate lambda is driven by t alone: the gamma_i H df/dt terms carry
// the inputs, and a wrong gamma_i shows as a lower order.
TEST(Rodas, FixedStepsHaveOrder4WithInputsInTime) {
    auto error = [](int n) {
        ProtheroRobinson sys(10.0);
        Rodas stepper({.rtol = 1e10, .first_step_s = 1.0});
        Eigen::VectorXd y = Eigen::VectorXd::Ones(1);
        const int steps = integrate_to(stepper, sys, y, 1.0, 1.0 / n);
        EXPECT_EQ(steps, n);
        return std::abs(y[0] - std::cos(1.0));
    };
    const double e1 = error(10), e2 = error(20);
    const double p = std::log2(e1 / e2);
    std::printf("errors %.3e %.3e, observed order %.2f (theory 4)\n", e1, e2, p);
    EXPECT_NEAR(p, 4.0, 0.4);
}

TEST(Rodas, TakesAccuracySizedStepsOnAStiffProblemAndMeetsItsTolerance) {
    expect_accuracy_sized_steps_on_a_stiff_problem(
        [](double rtol) { return std::make_unique<Rodas>(Rodas::Options{.rtol = rtol, .first_step_s = 1e-3}); });
}

TEST(Rodas, GlobalErrorFollowsTheTolerance) {
    expect_global_error_follows_the_tolerance<ReducedOscillator>({1e-4, 1e-6, 1e-8, 1e-10}, 10.0, [](double rtol) {
        return std::make_unique<Rodas>(Rodas::Options{.rtol = rtol, .first_step_s = 0.01});
    });
}

// Issue 4, deliverable 3: the event at the method's accuracy, not the cubic Hermite interpolant's.
TEST(Rodas, LocatesAnEventAtTheMethodsAccuracy) {
    for (double rtol : {1e-6, 1e-8, 1e-10}) {
        Rodas stepper({.rtol = rtol, .first_step_s = 0.1});
        expect_crossing_at_method_accuracy(stepper, rtol, 30.0 * rtol);
    }
}

TEST(Rodas, LocatesAnEventAtTheMethodsAccuracyInTheReducedForm) {
    for (double rtol : {1e-6, 1e-8, 1e-10}) {
        Rodas stepper({.rtol = rtol, .first_step_s = 0.1});
        expect_crossing_at_method_accuracy<OscillatorCrossingReduced>(stepper, rtol, 30.0 * rtol);
    }
}

TEST(Rodas, TakesATinyStepWhenOnlyThatIsLeftBeforeAnOutput) {
    Rodas stepper({.rtol = 1e-6, .first_step_s = 0.1});
    expect_a_tiny_step_is_no_collapse(stepper);
}

TEST(Rodas, AgreesWithTheReferenceSchemeThroughAttachEvents) {
    expect_agreement_through_attach_events(IntegratorKind::rodas, "rodas");
}

// Fig 8 (top) and Fig 9 at N = 40 through rodas (rtol 1e-6).
TEST(Rodas, SteadyStateFig8_N40) { opendraw::testing::check_fig8_steady_state(40, IntegratorKind::rodas); }

TEST(Rodas, SceneKeySelectsItAndRefusesStages) { expect_scene_key_selects_it_and_refuses_stages("rodas", IntegratorKind::rodas); }
