// The paper's Section 3 figures with 40-60 s transients (Fig 13, 15 and 16) under the one
// material calibration, run from the shipped sweep files in scenes/ (docs/figures.md, "Gallery" and
// "Calibration"): minutes each with the paper's scheme, hence label "long" (the shorter figures
// are in medium_figures.cpp). Each case is one run, so ctest spreads them over the cores. The
// claims checked are the paper's qualitative ones; the numbers they rest on are printed and
// quoted in docs/figures.md.
#include <gtest/gtest.h>

#include <cstdio>
#include <utility>
#include <vector>

#include "figure_runs.hpp"

using namespace opendraw::testing;

// Fig 13 (calibrated): the 3 s drop recovers to 3 % +- 0.05 % within the run, at a steady state.
// Which of the two at 1600 m/min is not asserted (P15: tests must not assume uniqueness). It
// returns to the phi1 = 0.94 deg it left in this build; it settles at the second steady state,
// -0.69 deg, when only the turn angle's rounding changes, and so does seulex under either rounding
// (docs/figures.md, "Rounding alone moves Fig 15's 6 s case and Fig 13's 3 s and 4 s cases").
TEST(Figures, Fig13_3sDropRecovers) { EXPECT_TRUE(recovery(run_sweep_case("fig13_modulus_drop", 0), 5.0).recovered()); }

namespace {

// The runaway's trend after E is restored: eps_T creeping up by 0.1 % strain and phi1 falling by
// 20 deg from 15-20 s to 40-45 s.
struct Trend {
    double eps_mid, eps_end, phi_mid, phi_end;
    bool eps_creeps_up() const { return eps_end > eps_mid + 1e-3; }
    bool phi1_falls() const { return phi_end < phi_mid - 20; }
};

Trend trend(const Trace& t, const char* label) {
    const Trend r{t.mean(t.eps_T, 15, 20), t.mean(t.eps_T, 40, 45), t.mean(t.phi1, 15, 20), t.mean(t.phi1, 40, 45)};
    std::printf("%s: mean eps_T %.5f over 15-20 s, %.5f over 40-45 s; phi1 %.1f -> %.1f deg\n", label, r.eps_mid,
                r.eps_end, r.phi_mid, r.phi_end);
    return r;
}

}  // namespace

// Fig 13: the 4 s drop lies on the threshold. The release point sits on a plateau near -40 deg for
// about 30 s, and which way it leaves is decided by the last bits: in this build it is back at
// 0.94 deg by 37 s, under seulex (rtol 1e-5 to 1e-7, either turn angle) by 38-42 s or still
// climbing at 45 s, and with the turn angle's series it is still on the plateau at 45 s and runs
// away after (-56 deg at 64 s). So the recovery is not asserted, only what held in all of those:
// by the 5 s case's measure it has not run away by the run's end, 45 s.
TEST(Figures, Fig13_4sDropHasNotRunAwayBy45s) {
    const Outcome o = run_sweep_case("fig13_modulus_drop", 1);
    recovery(o, 5.0);  // printed only: the end state docs/figures.md quotes
    const Trend r = trend(o.trace, "4 s drop");
    EXPECT_FALSE(r.eps_creeps_up());
    EXPECT_FALSE(r.phi1_falls());
}

// Fig 13: the 5 s drop does not recover: the release point keeps falling after E is restored at
// t = 10 s, the free web keeps growing, and eps_T creeps up instead of returning to the draw.
TEST(Figures, Fig13_5sDropRunsAway) {
    const Outcome o = run_sweep_case("fig13_modulus_drop", 2);
    EXPECT_FALSE(recovery(o, 5.0).recovered());
    const Trend r = trend(o.trace, "5 s drop");
    EXPECT_TRUE(r.eps_creeps_up());
    EXPECT_TRUE(r.phi1_falls());
}

// Fig 16: raising the draw to 3.5 % at 15 s stops the runaway of the 5 s drop; each later draw
// step settles into a steady state at its own strain (means over the last 2 s of each step, within
// 0.05 % strain, with phi1 still to within 0.2 deg over those 2 s).
TEST(Figures, Fig16_DrawStopsTheRunaway) {
    const Outcome o = run_sweep_case("fig16_draw_countermeasure", 0);
    const Trace& t = o.trace;
    for (const auto& [t1, draw] : std::vector<std::pair<double, double>>{{25, 0.035}, {30, 0.0325}, {45, 0.03}}) {
        const double eps = t.mean(t.eps_T, t1 - 2, t1);
        const double phi_a = t.mean(t.phi1, t1 - 2, t1 - 1), phi_b = t.mean(t.phi1, t1 - 1, t1);
        std::printf("draw %.4f: mean eps_T %.5f over %.0f-%.0f s, phi1 %.2f / %.2f deg\n", draw, eps, t1 - 2, t1, phi_a, phi_b);
        EXPECT_NEAR(eps, draw, 5e-4) << "before t = " << t1;
        EXPECT_NEAR(phi_a, phi_b, 0.2) << "before t = " << t1;
    }
    // The runaway had set in before the countermeasure: the release point had fallen far.
    EXPECT_LT(t.mean(t.phi1, 14, 15), -30);
}


// Fig 15: excess grammage held for 5 s returns (to the steady state it left), held for 7 s it
// runs away: the release point keeps falling long after the grammage is restored (t = 14 s).
// The threshold duration therefore lies between 5 and 7 s (the paper: between 7 and 8 s). The
// 6 s case lies on it and is not pinned: it recovers in the default build, and runs away when
// only the rounding changes (-march=native, or a turn angle 2 ulp off; docs/figures.md, "Rounding alone
// moves Fig 15's 6 s case and Fig 13's 3 s and 4 s cases"). The 5 s case returned to
// phi1 = 0.94 deg by 30 s in both builds. The 7 s case is cut at 40 s, where the trend is already
// 20 s long.
TEST(Figures, Fig15_5sGrammageReturns) {
    EXPECT_TRUE(recovery(run_sweep_case("fig15_grammage", 0), 5.0).returned());
}

TEST(Figures, Fig15_7sGrammageRunsAway) {
    const Outcome o = run_sweep_case("fig15_grammage", 2, {"time.end_s=40"});
    EXPECT_FALSE(recovery(o, 5.0).recovered());
    const Trace& t = o.trace;
    const double phi_20 = t.mean(t.phi1, 18, 20), phi_30 = t.mean(t.phi1, 28, 30), phi_40 = t.mean(t.phi1, 38, 40);
    std::printf("7 s grammage: phi1 %.1f, %.1f, %.1f deg at 20, 30, 40 s; free web %.2f m at the end\n", phi_20, phi_30,
                phi_40, t.length.back());
    EXPECT_LT(phi_30, phi_20 - 5);
    EXPECT_LT(phi_40, phi_30 - 5);
}
