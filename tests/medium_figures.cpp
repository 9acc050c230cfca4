// The paper's Section 3 figures that take about a minute each (Fig 11, 12 and 17) under the one
// material calibration, run from the shipped sweep files in scenes/ (docs/figures.md, "Gallery" and
// "Calibration"). Label "medium": the default suite runs them, the quick loop (-L fast) does not;
// the longer transients are in long_figures.cpp. The claims checked are the paper's qualitative
// ones; the numbers they rest on are printed and quoted in docs/figures.md.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "figure_runs.hpp"

using namespace opendraw::testing;

// Fig 11-12: eps_T stays at 3 % at low speed and grows beyond the onset; phi1 falls and the
// take-off angle grows with speed (t = 0.32 s, means over the last 32 ms, as the sweep plots).
TEST(Figures, Fig11_12_SpeedDependence) {
    const std::vector<int> runs = {0, 4, 6, 8};  // 1000, 1400, 1600, 1800 m/min
    std::vector<double> eps, phi1, takeoff;
    for (int i : runs) {
        const Outcome o = run_sweep_case("fig11_speed_sweep", i);
        eps.push_back(o.trace.mean(o.trace.eps_T, 0.288, 0.32));
        phi1.push_back(o.trace.mean(o.trace.phi1, 0.288, 0.32));
        takeoff.push_back(o.result.final_state.takeoff_deg);
        std::printf("run %d: eps_T %.5f, phi1 %.2f deg, take-off %.2f deg\n", i, eps.back(), phi1.back(), takeoff.back());
    }
    EXPECT_NEAR(eps[0], 0.03, 5e-4);
    EXPECT_NEAR(eps[1], 0.03, 5e-4);
    EXPECT_GT(eps[3], 0.033);  // 1800 m/min: beyond the onset
    for (std::size_t k = 1; k < runs.size(); ++k) {
        EXPECT_LT(phi1[k], phi1[k - 1]) << "phi1 falls with speed";
        EXPECT_GT(takeoff[k], takeoff[k - 1]) << "take-off angle grows with speed";
    }
}

// Fig 12 top: at 1700 m/min eps_T grows without settling.
TEST(Figures, Fig12_1700RunsAway) {
    const Outcome o = run_sweep_case("fig12_strain_1700", 0);
    const double early = o.trace.mean(o.trace.eps_T, 1, 2), late = o.trace.mean(o.trace.eps_T, 9, 10);
    std::printf("1700 m/min: mean eps_T %.5f over 1-2 s, %.5f over 9-10 s; phi1 %.1f deg at the end\n", early, late,
                o.trace.phi1.back());
    EXPECT_GT(late, early + 2e-3);
    EXPECT_LT(o.trace.phi1.back(), o.trace.mean(o.trace.phi1, 1, 2) - 10);
}

// Fig 17: at 1400 m/min the same drop recovers.
TEST(Figures, Fig17_1400Recovers) {
    EXPECT_TRUE(recovery(run_sweep_case("fig17_modulus_drop_1400", 0), 5.0).returned());
}
