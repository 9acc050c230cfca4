// Ensembles (issue 24; P20-P22): the seeded members, their report, and their verdicts.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "app/ensemble_report.hpp"
#include "app/sweep.hpp"
#include "app/sweep_table.hpp"
#include "cli_helpers.hpp"
#include "model/formation_noise.hpp"
#include "model/initial_state.hpp"
#include "model/model.hpp"
#include "observe/run_stats.hpp"
#include "scene/loader.hpp"
#include "scene/sweep_loader.hpp"
#include "sim/simulation.hpp"
#include "sim/status.hpp"

namespace fs = std::filesystem;
using namespace opendraw;
using namespace opendraw::testing;

namespace {

// A short, coarse scene with an ensemble of formation noise and the sensitivity probe.
constexpr const char* kScene =
    "name: tiny\n"
    "numerics:\n  nodes: 20\n"
    "time:\n  end_s: 0.004\n  sample_interval_s: 2.0e-4\n"
    "ensemble:\n  members: 4\n  seed: 11\n  initial_jitter: 1.0e-9\n"
    "  formation: {cv: 0.02, correlation_length_m: 0.05}\n";

std::string line(const std::string& text, std::size_t k) {  // the k-th line (0-based) with its newline
    std::size_t pos = 0;
    for (std::size_t i = 0; i < k; ++i) pos = text.find('\n', pos) + 1;
    return text.substr(pos, text.find('\n', pos) + 1 - pos);
}

}  // namespace

// Known values: 0/10 and 10/10 from the closed form at the edges (z^2 / (n + z^2)), 5/10 as
// tabulated (0.2366-0.7634), 81/263 from the closed form evaluated outside this code.
TEST(Ensemble, WilsonIntervalMatchesKnownValues) {
    const Interval a = wilson_interval(0, 10);
    EXPECT_EQ(a.low, 0.0);
    EXPECT_NEAR(a.high, 0.27753, 5e-6);
    const Interval b = wilson_interval(10, 10);
    EXPECT_NEAR(b.low, 0.72247, 5e-6);
    EXPECT_EQ(b.high, 1.0);
    EXPECT_EQ(wilson_interval(0, 6).low, 0.0);  // exactly: 6 members gave 2.8e-17 before
    EXPECT_EQ(wilson_interval(6, 6).high, 1.0);
    const Interval c = wilson_interval(5, 10);
    EXPECT_NEAR(c.low, 0.23659, 5e-6);
    EXPECT_NEAR(c.high, 0.76341, 5e-6);
    const Interval d = wilson_interval(81, 263);  // the score interval's closed form, evaluated independently
    EXPECT_NEAR(d.low, 0.255289, 5e-6);
    EXPECT_NEAR(d.high, 0.366210, 5e-6);
    EXPECT_DOUBLE_EQ(quantile({3, 1, 2, 4}, 0.5), 2.5);
    EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 0.1), 1.4);
}

// P20: cv = 0 and no jitter reproduce the noiseless run exactly; a noisy member differs.
TEST(Ensemble, FormationNoiseWithZeroCvReproducesTheNoiselessRunBitForBit) {
    Scene plain;
    plain.numerics.nodes = 20;
    plain.time.end_s = 0.01;
    plain.time.sample_interval_s = 1e-3;
    Scene zero = plain;
    zero.ensemble.seed = 5;
    zero.ensemble.formation.cv = 0.0;
    zero.ensemble.member = 2;
    WebState a, b, c;
    RunOptions oa, ob, oc;
    oa.final_state = &a, ob.final_state = &b, oc.final_state = &c;
    simulate(plain, {}, oa);
    simulate(zero, {}, ob);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.bond_modulus, b.bond_modulus);
    EXPECT_EQ(a.node_density, b.node_density);
    Scene noisy = zero;
    noisy.ensemble.formation.cv = 0.02;
    simulate(noisy, {}, oc);
    EXPECT_NE(c.bond_modulus, a.bond_modulus);
    // Noise on E only: grammage and adhesion stay nominal.
    noisy.ensemble.formation.grammage = noisy.ensemble.formation.roll1_adhesion = false;
    const WebState s = make_initial_state(make_model(noisy));
    for (double rho : s.node_density) EXPECT_EQ(rho, plain.web.density_kg_per_m3);
}

// P20's process: unit variance, correlation exp(-a0 / l) between neighbours, clipping counted.
TEST(Ensemble, FormationNoiseIsAnOrnsteinUhlenbeckProcessInTheMaterialCoordinate) {
    FormationNoise noise;
    noise.cv = 0.01;
    noise.correlation_length_m = 0.05;
    noise.grammage = true, noise.youngs_modulus = noise.roll1_adhesion = false;
    FormationState st;
    st.rng = Random(42);
    const double a0 = 0.01, rho = std::exp(-a0 / noise.correlation_length_m);
    const int n = 200000;
    double sum = 0, sum2 = 0, lag = 0, prev = 0;
    for (int i = 0; i < n; ++i) {
        const double z = (next_material(noise, a0, st).grammage - 1.0) / noise.cv;
        sum += z, sum2 += z * z;
        if (i) lag += z * prev;
        prev = z;
    }
    const double mean = sum / n, var = sum2 / n - mean * mean, corr = (lag / (n - 1) - mean * mean) / var;
    std::printf("mean %.4f, variance %.4f, lag-1 correlation %.4f (expected %.4f)\n", mean, var, corr, rho);
    // Standard errors at n = 2e5 with correlation 0.82: about 0.007 for the mean, 0.01 for the variance.
    EXPECT_NEAR(mean, 0.0, 0.03);
    EXPECT_NEAR(var, 1.0, 0.04);
    EXPECT_NEAR(corr, rho, 0.005);
    EXPECT_EQ(st.clipped, 0);  // 1 + 0.01 z leaves [0.5, 1.5] only at |z| > 50
    noise.cv = 0.4;
    for (int i = 0; i < 10000; ++i) next_material(noise, a0, st);
    EXPECT_GT(st.clipped, 0);  // |z| > 1.25: about a fifth of the draws
}

// A member rerun alone (ensemble.member) reproduces its files and its table row byte for byte,
// and merged shards of an ensemble sweep equal the unsharded table and report.
TEST(Ensemble, AMemberRerunAloneAndMergedShardsReproduceTheEnsemble) {
    const fs::path dir = scratch_dir("ensemble");
    write_text(dir / "tiny.yaml", kScene);
    write_text(dir / "s.sweep.yaml",
               "name: s\nscene: tiny.yaml\ngrid:\n  machine.speed_m_per_min: [1400, 1500]\n"
               "plots:\n  - {kind: overlay, name: eps, y: eps_T}\n");
    const CommandResult whole = run_opendraw(dir, "sweep s.sweep.yaml --out whole --jobs 2 --quiet");
    ASSERT_EQ(whole.exit_code, 0) << whole.output;
    for (const char* shard : {"0/3", "1/3", "2/3"})
        ASSERT_EQ(run_opendraw(dir, std::string("sweep s.sweep.yaml --out split --quiet --shard ") + shard).exit_code, 0);
    ASSERT_EQ(run_opendraw(dir, "sweep s.sweep.yaml --out split --quiet --merge").exit_code, 0);
    for (const char* f : {"table.csv", "ensemble.csv", "bands.csv"})
        EXPECT_EQ(read_text(dir / "whole" / f), read_text(dir / "split" / f)) << f;
    const std::string table = read_text(dir / "whole" / "table.csv");
    const Table t = read_table(dir / "whole" / "table.csv");
    ASSERT_EQ(t.rows.size(), 8u);  // 2 cells x 4 members
    EXPECT_EQ(t.rows[5][t.column("cell")], "1");
    EXPECT_EQ(t.rows[5][t.column("member")], "1");
    EXPECT_EQ(t.rows[5][t.column("member_seed")], std::to_string(member_seed(11, 1)));
    // Members differ (the noise is there) ...
    EXPECT_NE(read_text(dir / "whole/runs/004/timeseries.csv"), read_text(dir / "whole/runs/005/timeseries.csv"));
    // ... and member 1 of cell 1 (run 5), rerun alone from the command line, gives the same files.
    const CommandResult alone = run_opendraw(
        dir, "run tiny.yaml --out alone --no-render --quiet --set machine.speed_m_per_min=1500 --set ensemble.member=1");
    ASSERT_EQ(alone.exit_code, 0) << alone.output;
    EXPECT_EQ(read_text(dir / "alone/timeseries.csv"), read_text(dir / "whole/runs/005/timeseries.csv"));
    // Its row, from a run of the same scene in this process.
    const Sweep sweep = load_sweep((dir / "s.sweep.yaml").string());
    const SweepRun& run = sweep.runs.at(5);
    RunStatsObserver stats;
    const RunResult r = simulate(load_scene(sweep.scene_path, run.sets), {&stats});
    EXPECT_EQ(sweep_table_row(sweep, run, r, stats.stats()), line(table, 6));
    // The report: per cell the members by verdict, with Wilson intervals.
    const Table e = read_table(dir / "whole" / "ensemble.csv");
    ASSERT_EQ(e.rows.size(), 2u);
    EXPECT_EQ(e.rows[1][e.column("members")], "4");
    const Table b = read_table(dir / "whole" / "bands.csv");
    EXPECT_EQ(b.rows.front()[b.column("members")], "4");
    fs::remove_all(dir);
}

// An ensemble scene run with `opendraw run` runs its members as a one-cell sweep.
TEST(Ensemble, RunOfAnEnsembleSceneWritesItsMembersAndReport) {
    const fs::path dir = scratch_dir("ensemble_run");
    write_text(dir / "tiny.yaml", kScene);
    const CommandResult r = run_opendraw(dir, "run tiny.yaml --out o --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* f : {"table.csv", "ensemble.csv", "bands.csv", "ensemble_eps_T.png", "ensemble_phi1_deg.png",
                          "runs/003/summary.json"})
        EXPECT_TRUE(fs::exists(dir / "o" / f)) << f;
    EXPECT_NE(read_text(dir / "o/runs/003/summary.json").find("\"member_seed\": \"" + std::to_string(member_seed(11, 3))),
              std::string::npos);
    fs::remove_all(dir);
}

// Bad input: exit 2 naming file, line and key with the valid range, nothing written.
TEST(Ensemble, BadInputNamesFileLineKeyAndRange) {
    const fs::path dir = scratch_dir("ensemble_bad");
    const std::pair<const char*, const char*> cases[] = {
        {"ensemble:\n  members: 0\n", "bad.yaml:2:ensemble.members: must be an integer in [1, 100000]"},
        {"ensemble:\n  formation: {cv: -0.01}\n", "bad.yaml:2:ensemble.formation.cv:"},
        {"ensemble:\n  formation: {correlation_length_m: -1}\n", "bad.yaml:2:ensemble.formation.correlation_length_m:"},
        {"ensemble:\n  seed: 1.5\n", "bad.yaml:2:ensemble.seed: must be an integer"},
        {"ensemble:\n  seed: abc\n", "bad.yaml:2:ensemble.seed: must be an integer"},
        {"ensemble:\n  members: 3\n  member: 3\n", "bad.yaml:3:ensemble.member:"},
        {"ensemble:\n  formation: {quantities: [caliper]}\n", "bad.yaml:2:ensemble.formation.quantities.0:"},
        {"experiment: buckling\nensemble:\n  members: 5\n", "bad.yaml:3:ensemble.members: applies to open-draw runs only"},
        {"verdict:\n  startup_s: -1\n", "bad.yaml:2:verdict.startup_s:"},
    };
    for (const auto& [yaml, expected] : cases) {
        write_text(dir / "bad.yaml", yaml);
        const CommandResult r = run_opendraw(dir, "run bad.yaml --out out");
        EXPECT_EQ(r.exit_code, 2) << yaml;
        EXPECT_NE(r.output.find(expected), std::string::npos) << yaml << "\n" << r.output;
        EXPECT_NE(r.output.find("valid:"), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(dir / "out")) << yaml;
    }
    fs::remove_all(dir);
}

// Issue 24, deliverable 2: a run whose largest strain crosses the break strain only during the
// start-up from the straight web is a break without verdict.startup_s and not a break with it.
TEST(Verdict, AnOvershootOnlyAtStartUpIsNotABreakWhenTheStartUpIsExcluded) {
    // The runnability map's material at 1800 m/min: the start-up overshoot takes eps_max to about
    // 4.05 % at 15 ms, then the web settles below the 4 % break strain (3.68 % at most after 30 ms).
    Scene s;
    s.machine.speed_m_per_s = 1800.0 / 60.0;
    s.web.youngs_modulus_Pa = 3.0e7;
    s.time.end_s = 0.1;
    s.time.sample_interval_s = 1e-4;
    s.time.stop_at_break = false;
    Scene excluded = s;
    excluded.verdict.startup_s = 0.03;
    struct Peak final : Observer {
        double after = 0;
        void on_sample(const Snapshot& snap) override {
            if (snap.t_s >= 0.03) after = std::max(after, snap.eps_max);
        }
    } peak;
    const RunResult a = simulate(s, {}), b = simulate(excluded, {&peak});
    std::printf("from t = 0: %s at %.4g s; from 0.03 s: %s (verdict %s), eps_max after 0.03 s %.4f\n", a.status.c_str(),
                a.break_time_s, b.status.c_str(), b.verdict.c_str(), peak.after);
    EXPECT_EQ(a.status, "break");
    EXPECT_LT(a.break_time_s, 0.03);
    EXPECT_LT(peak.after, s.web.break_strain);
    EXPECT_NE(b.status, "break");
    EXPECT_NE(b.verdict, "break");
    EXPECT_LT(b.break_time_s, 0.0);
}

// A window settled in every mean is not steady when its web is longer than
// verdict.steady_web_length_max_m: the slow plateau of Fig 13's drops (phi1 near -40 deg, a web
// of 0.7-1.1 m) holds its means for seconds and is left either way.
TEST(Verdict, ASettledWindowWithALongWebIsNotSteadyUnderTheLengthBound) {
    std::vector<double> t, eps, phi, short_web, long_web;
    for (int i = 0; i <= 500; ++i) {
        t.push_back(10.0 + 0.01 * i);
        eps.push_back(0.03 + 1e-6 * std::sin(0.1 * i));
        phi.push_back(-40.0 + 0.01 * std::sin(0.05 * i));
        short_web.push_back(0.27);
        long_web.push_back(0.95);
    }
    const double draw = 0.03;
    EXPECT_TRUE(settled_over_window(t, eps, phi, short_web, draw));
    EXPECT_TRUE(settled_over_window(t, eps, phi, long_web, draw));  // no bound: the means alone
    EXPECT_TRUE(settled_over_window(t, eps, phi, short_web, draw, 0.5));
    EXPECT_FALSE(settled_over_window(t, eps, phi, long_web, draw, 0.5));
}

// ensemble.stop_at_verdict: a member stops once its verdict is settled: a break at once, a
// runaway past its bound, a steady state once a settle window after the inputs' last change is.
TEST(Verdict, AMemberStopsOnceItsVerdictIsSettled) {
    Scene s;
    s.numerics.nodes = 20;
    s.time.end_s = 2.0;
    s.time.sample_interval_s = 1e-3;
    s.ensemble.stop_at_verdict = true;
    s.verdict.settle_window_s = 0.3;
    const RunResult steady = simulate(s, {});
    std::printf("steady: %s at %.3g s\n", steady.verdict.c_str(), steady.t_end_s);
    EXPECT_EQ(steady.verdict, "steady");
    EXPECT_TRUE(steady.stopped_at_verdict);
    EXPECT_LT(steady.t_end_s, 1.5);
    // A perturbation until 0.4 s: no steady verdict before 0.4 s + the window.
    Scene late = s;
    late.perturbations.push_back({PerturbedQuantity::youngs_modulus, RampShape::step, 0.2, 0.2, 0.0, 0.97});
    const RunResult after = simulate(late, {});
    std::printf("after the drop: %s at %.3g s\n", after.verdict.c_str(), after.t_end_s);
    EXPECT_GE(after.t_end_s, 0.7);
    // A web-length bound below the steady web (about 0.27 m here) leaves no window steady.
    Scene short_bound = s;
    short_bound.verdict.steady_web_length_max_m = 0.1;
    const RunResult unsettled = simulate(short_bound, {});
    EXPECT_FALSE(unsettled.stopped_at_verdict);
    EXPECT_DOUBLE_EQ(unsettled.t_end_s, s.time.end_s);
    // A runaway bound that the start-up already passes (phi1 below 90 deg) ends the run at once.
    Scene bound = s;
    bound.verdict.runaway_phi1_deg = 89.0;
    const RunResult runaway = simulate(bound, {});
    EXPECT_EQ(runaway.verdict, "runaway");
    EXPECT_TRUE(runaway.stopped_at_verdict);
    EXPECT_LT(runaway.t_end_s, 0.01);
    EXPECT_GE(runaway.runaway_time_s, 0.0);
}
