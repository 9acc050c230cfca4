// Numerical stability stress (ctest label "stress"): N from 10 to 640, nu from 1 to 100 m^2/s,
// speeds from 500 to 2500 m/min, 5 ms each from the initial web. The adaptive stepper must never
// diverge on these physical parameters; the explicit one, pushed past its stability limit, must
// end as `diverged` (exit 3) with the time and the place, and no NaN or inf may reach a file.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cli_helpers.hpp"
#include "model/model.hpp"
#include "sim/simulation.hpp"

using namespace opendraw;
using namespace opendraw::testing;

namespace {

struct FiniteCheck final : Observer {
    bool finite = true;
    long samples = 0;
    void on_sample(const Snapshot& s) override {
        ++samples;
        for (double v : {s.eps_T, s.eps_max, s.phi1_deg, s.takeoff_deg, s.web_length_m}) finite = finite && std::isfinite(v);
        for (double v : s.x_m) finite = finite && std::isfinite(v);
    }
};

Scene stress_scene(int nodes, double nu, double speed_m_per_min) {
    Scene s;
    s.name = "stress";
    s.numerics.nodes = nodes;
    s.web.viscosity_m2_per_s = nu;
    s.machine.speed_m_per_s = speed_m_per_min / 60.0;
    s.time.end_s = 0.005;
    s.time.sample_interval_s = 1e-4;
    s.time.stop_at_break = false;  // a break is physics; the test is about the numerics
    return s;
}

}  // namespace

namespace {

// Runs the grid N x nu x speed with an adaptive integrator at rtol 1e-5, printing a table; no run
// may diverge, no sample may be non-finite, and every run must reach its end (51 samples).
void expect_never_diverges(IntegratorKind kind, const std::vector<int>& node_counts, bool skip_160_at_nu_100) {
    std::printf("| N | nu m^2/s | speed m/min | status | steps | rejected | wall s |\n| --- | --- | --- | --- | --- | --- | --- |\n");
    for (int n : node_counts)
        for (double nu : {1.0, 10.0, 100.0})
            for (double v : {500.0, 1500.0, 2500.0}) {
                Scene s = stress_scene(n, nu, v);
                if (n < min_nodes_to_adhere(s)) continue;  // rejected as input: see the cascade test below
                if (skip_160_at_nu_100 && n == 160 && nu == 100.0) continue;
                s.numerics.integrator = kind;
                s.numerics.rtol = 1e-5;
                FiniteCheck check;
                const RunResult r = simulate(s, {&check});
                std::printf("| %d | %g | %g | %s | %ld | %ld | %.2f |\n", n, nu, v, r.status.c_str(), r.steps,
                            r.rejected_steps, r.wall_s);
                EXPECT_NE(r.status, "diverged") << "N=" << n << " nu=" << nu << " v=" << v << ": " << r.message;
                EXPECT_TRUE(check.finite);
                EXPECT_EQ(check.samples, 51);
            }
}

}  // namespace

TEST(Stress, AdaptiveStepperNeverDivergesOnPhysicalParameters) {
    expect_never_diverges(IntegratorKind::seulex, {10, 40, 160, 640}, false);
}

// gbs is explicit: its step is capped at the stability bound of the estimated spectral radius, so
// it must not diverge either. N = 640 and N = 160 at nu = 100 need steps of nanoseconds (minutes).
TEST(Stress, GbsNeverDivergesOnPhysicalParameters) { expect_never_diverges(IntegratorKind::gbs, {10, 40, 160}, true); }

// dop853 is explicit too, with the same cap on its step (its own stability interval), and the same grid.
TEST(Stress, Dop853NeverDivergesOnPhysicalParameters) {
    expect_never_diverges(IntegratorKind::dop853, {10, 40, 160}, true);
}

// rodas is implicit (L-stable), as seulex: the whole grid.
TEST(Stress, RodasNeverDivergesOnPhysicalParameters) {
    expect_never_diverges(IntegratorKind::rodas, {10, 40, 160, 640}, false);
}

// rkc's stage count grows with the spectral radius (s ~ sqrt(h rho)), so it covers the whole grid.
TEST(Stress, RkcNeverDivergesOnPhysicalParameters) {
    expect_never_diverges(IntegratorKind::rkc, {10, 40, 160, 640}, false);
}

TEST(Stress, ExplicitSchemeAtItsAutomaticStepStaysStable) {
    // N = 160 at nu = 100 needs 10 ns steps: minutes; the long suite runs N = 160 at nu = 30.
    for (int n : {10, 40})
        for (double nu : {1.0, 10.0, 100.0})
            for (double v : {500.0, 2500.0}) {
                if (n < min_nodes_to_adhere(stress_scene(n, nu, v))) continue;
                Scene s = stress_scene(n, nu, v);
                s.numerics.integrator = IntegratorKind::richardson_euler;
                FiniteCheck check;
                const RunResult r = simulate(s, {&check});
                EXPECT_NE(r.status, "diverged") << "N=" << n << " nu=" << nu << " v=" << v << ": " << r.message;
                EXPECT_TRUE(check.finite);
            }
}

TEST(Stress, StepsPastTheStabilityLimitEndAsDivergedWithTimeAndPlace) {
    for (int n : {10, 40, 160}) {
        const Scene base = stress_scene(n, 10.0, 1400.0);
        const double limit = auto_macro_step(base) / base.numerics.step_safety;
        for (double factor : {4.0, 30.0}) {  // clearly past: the bound is conservative by up to ~1.5x
            const auto dir = scratch_dir("unstable");
            char yaml[400];
            std::snprintf(yaml, sizeof yaml,
                          "name: unstable\nnumerics: {nodes: %d, integrator: richardson_euler, macro_step_s: %.6g}\n"
                          "time: {end_s: 0.005, sample_interval_s: 1.0e-4, stop_at_break: false}\n",
                          n, factor * limit);
            write_text(dir / "s.yaml", yaml);
            const CommandResult r = run_opendraw(dir, "run s.yaml --out o --quiet");
            EXPECT_EQ(r.exit_code, 3) << "N=" << n << " step " << factor << "x the limit\n" << r.output;
            EXPECT_NE(r.output.find("numerical divergence at t = "), std::string::npos) << r.output;
            const std::string ts = read_text(dir / "o" / "timeseries.csv");
            for (const char* bad : {"nan", "inf", "NaN", "Inf"}) EXPECT_EQ(ts.find(bad), std::string::npos);
            EXPECT_NE(read_text(dir / "o" / "summary.json").find("\"status\": \"diverged\""), std::string::npos);
            std::filesystem::remove_all(dir);
        }
    }
}

TEST(Stress, AWebTooCoarseToAdhereIsRejectedOrStopsWithAReleaseCascade) {
    // N = 10 at 2500 m/min: one node's centrifugal force (78 N) beats the adhesion (67 N).
    Scene s = stress_scene(10, 10.0, 2500.0);
    EXPECT_GT(min_nodes_to_adhere(s), 10);
    const auto dir = scratch_dir("cascade");
    write_text(dir / "s.yaml", "name: c\nnumerics: {nodes: 10}\nmachine: {speed_m_per_min: 2500}\n");
    const CommandResult r = run_opendraw(dir, "run s.yaml --out o");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("s.yaml:2:numerics.nodes: too few nodes"), std::string::npos) << r.output;
    std::filesystem::remove_all(dir);
    // Reached in a run (no loader in between), the cascade ends the run instead of growing the web forever.
    const RunResult run = simulate(s, {});
    EXPECT_EQ(run.status, "diverged");
    EXPECT_NE(run.message.find("release cascade"), std::string::npos) << run.message;
}
