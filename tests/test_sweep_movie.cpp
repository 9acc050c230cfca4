// A sweep's movie plot (kind: movie, docs/sweeps.md): its checks, that every run takes its frames
// on one clock, that the MP4 holds the longest run's frames at the composed size, and that the
// movie is made only from the runs' frames of a --render sweep, again byte for byte by --plots-only.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_helpers.hpp"
#include "observe/frame_store.hpp"
#include "scene/loader.hpp"
#include "scene/movie_timing.hpp"
#include "scene/sweep_loader.hpp"
#include "video_probe.hpp"

namespace fs = std::filesystem;
using namespace opendraw;
using namespace opendraw::testing;

namespace {

// Drops of 20 and 30 ms from t = 20 ms; the movie slows down around each perturbation's start and
// end, so that the runs' own clocks differ (at 40 and 50 ms) unless the sweep shares them.
constexpr const char* kScene =
    "name: m\n"
    "web: {viscosity_m2_per_s: 30}\n"
    "perturbations:\n  - {quantity: youngs_modulus, shape: step, start_s: 0.02, duration_s: 0.02, factor: 0.85}\n"
    "time: {end_s: 0.06, sample_interval_s: 1.0e-3}\n"
    "outputs:\n  movie:\n    fps: 10\n    sim_seconds_per_video_second: 0.01\n"
    "    slow_down: {at_perturbations: true, sim_seconds_per_video_second: 0.004, width_s: 0.004}\n";

constexpr const char* kSweep =
    "scene: m.yaml\n"
    "runs:\n"
    "  - {label: a, set: {perturbations.0.duration_s: 0.02}}\n"
    "  - {label: b, set: {perturbations.0.duration_s: 0.03, time.end_s: 0.045}}\n"
    "plots:\n"
    "  - {kind: movie, name: cmp, y: eps_T, pane_width_px: 160, pane_height_px: 90, plot_size_px: 200}\n";

std::string sweep_error(const std::string& scene, const std::string& sweep) {
    const fs::path dir = scratch_dir("sweep_movie_err");
    write_text(dir / "m.yaml", scene);
    write_text(dir / "s.sweep.yaml", sweep);
    std::string what;
    try {
        load_sweep((dir / "s.sweep.yaml").string());
    } catch (const SceneError& e) {
        what = e.what();
    }
    fs::remove_all(dir);
    return what;
}

}  // namespace

TEST(SweepMovie, LoaderChecksTheMoviePlot) {
    const std::string runs = "scene: m.yaml\nruns:\n  - {label: a}\n  - {label: b, set: {machine.draw: 0.04}}\nplots:\n";
    // No movie clock in the scene.
    const std::string no_clock = sweep_error("name: m\ntime: {end_s: 0.01}\n", runs + "  - {kind: movie, name: c, y: eps_T}\n");
    EXPECT_NE(no_clock.find("s.sweep.yaml:6:plots.0.kind: a movie plot takes every run's frames on one clock"), std::string::npos)
        << no_clock;
    EXPECT_NE(no_clock.find("m.yaml has none"), std::string::npos) << no_clock;
    // The runs' clocks differ.
    const std::string other_clock = sweep_error(
        kScene, "scene: m.yaml\nruns:\n  - {label: a}\n  - {label: b, set: {outputs.movie.fps: 20}}\nplots:\n"
                "  - {kind: movie, name: c, y: eps_T}\n");
    EXPECT_NE(other_clock.find("run 1 (b) has another outputs.movie fps, rate or start_s than run 0"), std::string::npos)
        << other_clock;
    EXPECT_NE(sweep_error(kScene, runs + "  - {kind: movie, name: c, y: eps_T, pane_width_px: 321}\n")
                  .find("plots.0.pane_width_px: must be an even whole number of pixels"),
              std::string::npos);
    EXPECT_NE(sweep_error(kScene, runs + "  - {kind: movie, name: c, y: eps_T, panes: grid}\n")
                  .find("plots.0.panes: unknown arrangement 'grid'; valid: column | row"),
              std::string::npos);
    EXPECT_NE(sweep_error(kScene, runs + "  - {kind: movie, name: c, y: [eps_T, phi1_deg]}\n").find("a movie plots one column"),
              std::string::npos);
    EXPECT_NE(sweep_error(kScene, runs + "  - {kind: overlay, name: c, y: eps_T, panes: row}\n")
                  .find("plots.0.panes: belongs to a movie plot"),
              std::string::npos);
    EXPECT_EQ(sweep_error(kScene, runs + "  - {kind: movie, name: c, y: eps_T, panes: row}\n"), "");
}

TEST(SweepMovie, RunsShareOneClockAndTheMovieHoldsTheLongestRunsFrames) {
    const fs::path dir = scratch_dir("sweep_movie");
    write_text(dir / "m.yaml", kScene);
    write_text(dir / "s.sweep.yaml", kSweep);
    const CommandResult r = run_opendraw(dir, "sweep s.sweep.yaml --render --out out");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("movie: out/cmp.mp4"), std::string::npos) << r.output;
    // The clock: the slow-down around every run's instants (20, 40 and 50 ms), in both runs.
    const Sweep sweep = load_sweep((dir / "s.sweep.yaml").string());
    EXPECT_EQ(sweep.movie_clock_instants_s, (std::vector<double>{0.02, 0.04, 0.05}));
    Scene longest = load_scene((dir / "m.yaml").string());
    share_movie_clock(longest, sweep.movie_clock_instants_s);
    const std::vector<double> expected = movie_frame_times(longest, kMaxMovieFrames);
    const std::vector<Snapshot> a = read_frame_states(dir / "out/runs/000" / kFrameStatesFile);
    const std::vector<Snapshot> b = read_frame_states(dir / "out/runs/001" / kFrameStatesFile);
    ASSERT_EQ(a.size(), expected.size());
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].t_s, expected[k]) << k;
    // Run b ends at 45 ms: a prefix of the same instants.
    ASSERT_LT(b.size(), a.size());
    ASSERT_GT(b.size(), 0u);
    for (std::size_t k = 0; k < b.size(); ++k) EXPECT_EQ(b[k].t_s, a[k].t_s) << k;
    EXPECT_LE(b.back().t_s, 0.045);
    // Without the shared clock run b's own would differ (it slows down at 50 ms, not 40 ms).
    const Scene own_b = load_scene((dir / "m.yaml").string(), {"perturbations.0.duration_s=0.03"});
    EXPECT_NE(movie_frame_times(own_b, kMaxMovieFrames), expected);
    // The movie: the longest run's frames, two panes of 160 x 90 stacked beside the 200 px plot.
    const VideoInfo v = probe_video((dir / "out/cmp.mp4").string());
    EXPECT_EQ(v.frames, static_cast<long>(a.size()));
    EXPECT_EQ(v.width, 160 + 200);
    EXPECT_EQ(v.height, 2 * 90);
    EXPECT_NEAR(v.duration_s, a.size() / 10.0, 1e-3);
    EXPECT_TRUE(fs::exists(dir / "out/cmp.png"));
    EXPECT_FALSE(fs::exists(dir / "out/cmp.mp4.partial"));
    // The runs' own movies were not encoded: their frames are the states.
    EXPECT_FALSE(fs::exists(dir / "out/runs/000/movie.mp4"));
    fs::remove_all(dir);
}

TEST(SweepMovie, MadeOnlyFromRenderedRunsAndRedrawnByteForByte) {
    const fs::path dir = scratch_dir("sweep_movie_redraw");
    write_text(dir / "m.yaml", kScene);
    write_text(dir / "s.sweep.yaml", kSweep);
    // Without --render: no frames, no movie, and the sweep says how to make it.
    CommandResult r = run_opendraw(dir, "sweep s.sweep.yaml --out out");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("plot cmp: a movie, made from the runs' frames; run the sweep with --render"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "out/cmp.mp4"));
    EXPECT_FALSE(fs::exists(dir / "out/runs/000" / kFrameStatesFile));
    r = run_opendraw(dir, "sweep s.sweep.yaml --render --out out --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string movie = read_text(dir / "out/cmp.mp4"), still = read_text(dir / "out/cmp.png");
    ASSERT_FALSE(movie.empty());
    r = run_opendraw(dir, "sweep s.sweep.yaml --plots-only --out out --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(read_text(dir / "out/cmp.mp4"), movie);
    EXPECT_EQ(read_text(dir / "out/cmp.png"), still);
    // A sweep run again without --render removes the frames: no movie from stale ones.
    r = run_opendraw(dir, "sweep s.sweep.yaml --out out --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out/runs/001" / kFrameStatesFile));
    fs::remove_all(dir);
}

// An ensemble's case shows its member 0: the other members make no frames (no states, no MP4).
TEST(SweepMovie, OnlyMemberZeroOfAnEnsembleMakesFrames) {
    const fs::path dir = scratch_dir("sweep_movie_ensemble");
    write_text(dir / "m.yaml", kScene);
    const std::string plain = kSweep;
    const std::size_t runs = plain.find("runs:");
    const std::string sweep =
        plain.substr(0, runs) + "set: {ensemble.members: 2, ensemble.initial_jitter: 1.0e-9}\n" + plain.substr(runs);
    write_text(dir / "s.sweep.yaml", sweep);
    const CommandResult r = run_opendraw(dir, "sweep s.sweep.yaml --render --out out --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // Runs 0 and 1 are case a's members 0 and 1, runs 2 and 3 case b's.
    for (const char* run : {"000", "002"}) EXPECT_TRUE(fs::exists(dir / "out/runs" / run / kFrameStatesFile)) << run;
    for (const char* run : {"001", "003"}) {
        EXPECT_FALSE(fs::exists(dir / "out/runs" / run / kFrameStatesFile)) << run;
        EXPECT_FALSE(fs::exists(dir / "out/runs" / run / "movie.mp4")) << run;
    }
    EXPECT_FALSE(read_text(dir / "out/cmp.mp4").empty());
    fs::remove_all(dir);
}
