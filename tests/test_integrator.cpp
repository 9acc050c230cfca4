// Richardson-extrapolated Euler (Sec 2.1) shows its theoretical order m + 1 on a damped linear
// oscillator, and its stability limits are those of its polynomials.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "integrate/richardson_euler.hpp"
#include "stepper_fixtures.hpp"

using namespace opendraw;
using namespace opendraw::testing;

namespace {

double error_at_end(int m, int steps) {
    DampedOscillator sys;
    RichardsonEuler stepper(m);
    Eigen::VectorXd y(2), f;
    y << 1.0, 0.0;
    const double T = 1.0, dt = T / steps;
    double t = 0;
    for (int i = 0; i < steps; ++i) {
        sys.derivative(t, y, f);
        stepper.step(sys, t, y, f, dt);
        t += dt;
    }
    return (y - Eigen::VectorXd(sys.exact(T))).norm();
}

}  // namespace

TEST(RichardsonEuler, ShowsOrderMPlusOne) {
    for (int m = 0; m <= 3; ++m) {
        const int base = m == 0 ? 2000 : 100;
        const double e1 = error_at_end(m, base), e2 = error_at_end(m, 2 * base), e3 = error_at_end(m, 4 * base);
        const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
        std::printf("extrapolations %d: errors %.3e %.3e %.3e, observed order %.3f %.3f (theory %d)\n", m, e1, e2,
                    e3, p1, p2, m + 1);
        // The observed order tends to m + 1 as dt -> 0; 0.1 allows the next term of the error expansion.
        EXPECT_NEAR(p2, m + 1, 0.1) << "m = " << m;
    }
}

TEST(RichardsonEuler, StabilityLimitsOnTheNegativeRealAxis) {
    // m = 0 is Euler (|1 + z| <= 1 on [-2, 0]); m = 1 is the Taylor polynomial 1 + z + z^2/2, also [-2, 0].
    EXPECT_NEAR(RichardsonEuler::real_stability_limit(0), 2.0, 1e-3);
    EXPECT_NEAR(RichardsonEuler::real_stability_limit(1), 2.0, 1e-3);
    EXPECT_GT(RichardsonEuler::real_stability_limit(2), 2.0);
}

namespace {
// Event at t = 0.37: the stepper must stop at the first finest substep past it.
struct Clock : OdeSystem {
    double last_t = 0;
    void derivative(double t, const Eigen::VectorXd&, Eigen::VectorXd& d) override {
        d.setOnes(1);
        last_t = t;
    }
    bool event_pending() const override { return last_t >= 0.37; }
};
}  // namespace

TEST(RichardsonEuler, CutsTheStepAtTheFirstSubstepPastAnEvent) {
    Clock sys;
    RichardsonEuler stepper(2);  // 4 substeps of 0.25 over [0, 1]
    Eigen::VectorXd y = Eigen::VectorXd::Zero(1), f = Eigen::VectorXd::Ones(1);
    const auto r = stepper.step(sys, 0.0, y, f, 1.0);
    EXPECT_TRUE(r.cut_at_event);
    EXPECT_DOUBLE_EQ(r.dt_taken, 0.5);
    EXPECT_NEAR(y[0], 0.5, 1e-14);
}
