// The linearly implicit extrapolation stepper (numerics.integrator: seulex): error control on a
// stiff problem, and agreement with the paper's scheme on the open draw through attach events.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "integrate/linear_implicit_extrapolation.hpp"
#include "sim/simulation.hpp"

using namespace opendraw;

namespace {

// Prothero-Robinson: y' = -lambda (y - cos t) - sin t, y(0) = 1, solution cos t for any lambda.
struct ProtheroRobinson : OdeSystem {
    double lambda = 1e6;
    void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) override {
        d.resize(1);
        d[0] = -lambda * (y[0] - std::cos(t)) - std::sin(t);
    }
    BandStructure band_structure() const override { return {{0}, 0, 0}; }
};

struct Recorder final : Observer {
    std::vector<double> eps;
    void on_sample(const Snapshot& s) override { eps.push_back(s.eps_T); }
};

}  // namespace

TEST(Seulex, TakesAccuracySizedStepsOnAStiffProblemAndMeetsItsTolerance) {
    for (double rtol : {1e-4, 1e-6, 1e-8}) {
        ProtheroRobinson sys;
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
    // 2 ms from the initial state with no release (huge roll-1 adhesion): three nodes attach to roll 2.
    Scene s;
    s.web.viscosity_m2_per_s = 30.0;
    s.adhesion.roll1_N_per_m = 1e6;
    s.time.end_s = 0.002;
    s.time.sample_interval_s = 1e-4;
    s.numerics.macro_step_s = 2e-7;  // well inside the stability limit: the reference
    Recorder ref, se;
    const RunResult a = simulate(s, {&ref});
    s.numerics.integrator = IntegratorKind::seulex;
    s.numerics.rtol = 1e-8;
    const RunResult b = simulate(s, {&se});
    ASSERT_EQ(ref.eps.size(), se.eps.size());
    double worst = 0;
    for (std::size_t i = 0; i < ref.eps.size(); ++i) worst = std::max(worst, std::abs(ref.eps[i] - se.eps[i]));
    std::printf("richardson_euler %ld steps, seulex %ld steps; max |eps_T difference| %.2e\n", a.steps, b.steps, worst);
    EXPECT_EQ(a.final_state.attachments, b.final_state.attachments);
    EXPECT_EQ(a.final_state.nodes, b.final_state.nodes);
    EXPECT_LT(worst, 1e-7);
}
