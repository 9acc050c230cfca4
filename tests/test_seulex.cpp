// The linearly implicit extrapolation stepper (numerics.integrator: seulex): error control on a
// stiff problem, and agreement with the paper's scheme on the open draw through attach events.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "integrate/linear_implicit_extrapolation.hpp"
#include "sim/simulation.hpp"
#include "stepper_fixtures.hpp"

using namespace opendraw;
using namespace opendraw::testing;


TEST(Seulex, TakesAccuracySizedStepsOnAStiffProblemAndMeetsItsTolerance) {
    for (double rtol : {1e-4, 1e-6, 1e-8}) {
        ProtheroRobinson sys(1e6);
        LinearImplicitExtrapolation stepper(4, rtol, 1e-3);
        Eigen::VectorXd y(1), f;
        y[0] = 1.0;
        double t = 0.0;
        int steps = 0;
        while (t < 2.0) {
            sys.derivative(t, y, f);
            t += stepper.step(sys, t, y, f, 2.0 - t).dt_taken;
            ++steps;
        }
        const double err = std::abs(y[0] - std::cos(2.0));
        std::printf("rtol %.0e: %d steps, error %.2e\n", rtol, steps, err);
        // An explicit method would need 2 / 1e6 s steps (a million of them) here.
        EXPECT_LT(steps, 400);
        EXPECT_LT(err, 10 * rtol);
    }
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
