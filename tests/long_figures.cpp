// The paper's Section 3 figures (Fig 11-17) under the one material calibration, run from the
// shipped sweep files in scenes/ (README, "Gallery" and "Calibration"). Each case is one run, so
// ctest spreads them over the cores. The claims checked are the paper's qualitative ones; the
// numbers they rest on are printed and quoted in the README.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/loader.hpp"
#include "scene/sweep_loader.hpp"
#include "sim/simulation.hpp"

namespace fs = std::filesystem;
using namespace opendraw;

namespace {

class Trace final : public Observer {
public:
    void on_sample(const Snapshot& s) override {
        t.push_back(s.t_s);
        eps_T.push_back(s.eps_T);
        phi1.push_back(s.phi1_deg);
        length.push_back(s.web_length_m);
    }
    double mean(const std::vector<double>& v, double t0, double t1) const {
        double sum = 0;
        int n = 0;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] >= t0 && t[i] <= t1) sum += v[i], ++n;
        return n ? sum / n : NAN;
    }
    double max(const std::vector<double>& v, double t0, double t1) const {
        double m = -1e300;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] >= t0 && t[i] <= t1) m = std::max(m, v[i]);
        return m;
    }
    std::vector<double> t, eps_T, phi1, length;
};

struct Outcome {
    RunResult result;
    Trace trace;
};

// Runs run `index` of scenes/<sweep>.sweep.yaml, with `extra` overrides after the sweep's own.
Outcome run_sweep_case(const std::string& sweep, int index, const std::vector<std::string>& extra = {}) {
    const Sweep s = load_sweep((fs::path(OPENDRAW_SOURCE_DIR) / "scenes" / (sweep + ".sweep.yaml")).string());
    std::vector<std::string> sets = s.runs.at(index).sets;
    sets.insert(sets.end(), extra.begin(), extra.end());
    const Scene scene = load_scene(s.scene_path, sets);
    Outcome out;
    out.result = simulate(scene, {&out.trace});
    EXPECT_NE(out.result.status, "diverged") << out.result.message;
    return out;
}

// "Recovered": a steady state at the draw again. eps_T averaged over the run's last second is the
// draw to within 0.05 % strain (the 3 % +- 0.05 %; the release cycle moves eps_T by about
// +-0.1 % within a cycle, which the one-second mean removes), and the release point has settled:
// its means over the last two seconds agree within 0.2 deg. Whether it settled where it sat
// before the perturbation is a separate claim (`returned`): at 1600 m/min the model has a second
// steady state, at phi1 = -0.7 deg instead of 0.94 deg (README, "differs from the paper").
struct Recovery {
    double eps_tail, phi1_tail, phi1_prev, phi1_before, eps_peak;
    bool recovered() const { return std::abs(eps_tail - 0.03) <= 5e-4 && std::abs(phi1_tail - phi1_prev) < 0.2; }
    bool returned() const { return recovered() && std::abs(phi1_tail - phi1_before) < 0.2; }
};

Recovery recovery(const Outcome& o, double perturbation_start_s) {
    const double end = o.trace.t.back();
    Recovery r{o.trace.mean(o.trace.eps_T, end - 1, end), o.trace.mean(o.trace.phi1, end - 1, end),
               o.trace.mean(o.trace.phi1, end - 2, end - 1),
               o.trace.mean(o.trace.phi1, perturbation_start_s - 1, perturbation_start_s),
               o.trace.max(o.trace.eps_T, 0.1, end)};
    std::printf("end %.3g s: mean eps_T (last 1 s) %.5f, mean phi1 %.2f deg (second before %.2f, before the "
                "perturbation %.2f deg), peak eps_T %.4f, web %.3f m, %ld steps, %.0f s wall\n",
                end, r.eps_tail, r.phi1_tail, r.phi1_prev, r.phi1_before, r.eps_peak, o.trace.length.back(),
                o.result.steps, o.result.wall_s);
    return r;
}

}  // namespace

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

// Fig 13 (calibrated): the 3 s and 4 s drops recover to 3 % +- 0.05 % within the run.
// (Both also return to the steady state they left.)
TEST(Figures, Fig13_3sDropRecovers) { EXPECT_TRUE(recovery(run_sweep_case("fig13_modulus_drop", 0), 5.0).returned()); }
TEST(Figures, Fig13_4sDropRecovers) { EXPECT_TRUE(recovery(run_sweep_case("fig13_modulus_drop", 1), 5.0).returned()); }

// Fig 13: the 5 s drop does not recover: the release point keeps falling after E is restored at
// t = 10 s, the free web keeps growing, and eps_T creeps up instead of returning to the draw.
TEST(Figures, Fig13_5sDropRunsAway) {
    const Outcome o = run_sweep_case("fig13_modulus_drop", 2);
    const Recovery r = recovery(o, 5.0);
    EXPECT_FALSE(r.recovered());
    const Trace& t = o.trace;
    const double eps_mid = t.mean(t.eps_T, 15, 20), eps_end = t.mean(t.eps_T, 40, 45);
    const double phi_mid = t.mean(t.phi1, 15, 20), phi_end = t.mean(t.phi1, 40, 45);
    std::printf("5 s drop: mean eps_T %.5f over 15-20 s, %.5f over 40-45 s; phi1 %.1f -> %.1f deg\n", eps_mid, eps_end,
                phi_mid, phi_end);
    EXPECT_GT(eps_end, eps_mid + 1e-3);
    EXPECT_LT(phi_end, phi_mid - 20);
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

// Fig 17: at 1400 m/min the same drop recovers.
TEST(Figures, Fig17_1400Recovers) {
    EXPECT_TRUE(recovery(run_sweep_case("fig17_modulus_drop_1400", 0), 5.0).returned());
}

// Fig 15: excess grammage held for 5 s returns (to the steady state it left), held for 7 s it
// runs away: the release point keeps falling long after the grammage is restored (t = 14 s).
// The threshold duration therefore lies between 5 and 7 s (the paper: between 7 and 8 s). The
// 6 s case lies on it and is not pinned: it recovers in the default build, and runs away when
// only the rounding changes (-march=native, or a turn angle 2 ulp off; README, "Rounding alone
// moves Fig 15's 6 s case"). The 5 s case returned to phi1 = 0.94 deg by 30 s in both builds.
// The 7 s case is cut at 40 s, where the trend is already 20 s long.
TEST(Figures, Fig15_5sGrammageReturns) {
    EXPECT_TRUE(recovery(run_sweep_case("fig15_grammage", 0, {"perturbations.0.duration_s=5"}), 5.0).returned());
}

TEST(Figures, Fig15_7sGrammageRunsAway) {
    const Outcome o = run_sweep_case("fig15_grammage", 1, {"time.end_s=40"});
    EXPECT_FALSE(recovery(o, 5.0).recovered());
    const Trace& t = o.trace;
    const double phi_20 = t.mean(t.phi1, 18, 20), phi_30 = t.mean(t.phi1, 28, 30), phi_40 = t.mean(t.phi1, 38, 40);
    std::printf("7 s grammage: phi1 %.1f, %.1f, %.1f deg at 20, 30, 40 s; free web %.2f m at the end\n", phi_20, phi_30,
                phi_40, t.length.back());
    EXPECT_LT(phi_30, phi_20 - 5);
    EXPECT_LT(phi_40, phi_30 - 5);
}
