// Movie and picture files of a run (issue: renderer and encoder): the MP4 decodes to what the
// scene asked for, a PNG sequence has one file per frame, --no-render makes none, and SIGINT
// leaves the previous complete movie intact.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "cli_helpers.hpp"
#include "encode/png.hpp"
#include "render/overlays.hpp"
#include "scene/loader.hpp"
#include "scene/movie_timing.hpp"
#include "video_probe.hpp"

using namespace opendraw;
using namespace opendraw::testing;
namespace fs = std::filesystem;

namespace {

// 21 frames: t = 0, 1, ..., 20 ms at 10 fps with 0.01 simulated seconds per video second.
const char* kMovieScene =
    "name: movie_test\n"
    "web: {viscosity_m2_per_s: 30}\n"
    "time: {end_s: 0.02, sample_interval_s: 1.0e-3}\n"
    "outputs:\n"
    "  movie: {fps: 10, sim_seconds_per_video_second: 0.01, width: 320, height: 180, format: FORMAT}\n";

std::string scene_with(const std::string& format) {
    std::string s = kMovieScene;
    s.replace(s.find("FORMAT"), 6, format);
    return s;
}

}  // namespace

TEST(Movie, Mp4HasTheCodecSizePixelFormatFramesAndDurationOfTheScene) {
    const fs::path dir = scratch_dir("movie");
    write_text(dir / "m.yaml", scene_with("mp4"));
    const CommandResult r = run_opendraw(dir, "run m.yaml --out out");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("movie: out/movie.mp4"), std::string::npos) << r.output;
    const VideoInfo v = probe_video((dir / "out" / "movie.mp4").string());
    EXPECT_EQ(v.codec, "h264");
    EXPECT_EQ(v.width, 320);
    EXPECT_EQ(v.height, 180);
    EXPECT_EQ(v.pix_fmt, "yuv420p");
    EXPECT_EQ(v.frames, 21);
    EXPECT_NEAR(v.duration_s, 2.1, 1e-3);
    EXPECT_EQ(v.color_primaries, "bt709");
    EXPECT_EQ(v.color_space, "bt709");
    EXPECT_FALSE(fs::exists(dir / "out" / "movie.mp4.partial"));
    fs::remove_all(dir);
}

TEST(Movie, PngSequenceHasOneFilePerFrame) {
    const fs::path dir = scratch_dir("frames");
    write_text(dir / "m.yaml", scene_with("png"));
    const CommandResult r = run_opendraw(dir, "run m.yaml --out out --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    long count = 0;
    for (const auto& e : fs::directory_iterator(dir / "out" / "frames")) {
        ++count;
        EXPECT_EQ(e.path().extension(), ".png");
    }
    EXPECT_EQ(count, 21);
    const Image last = read_png(dir / "out" / "frames" / "frame_00020.png");
    EXPECT_EQ(last.width, 320);
    EXPECT_EQ(last.height, 180);
    EXPECT_FALSE(fs::exists(dir / "out" / "movie.mp4"));
    EXPECT_FALSE(fs::exists(dir / "out" / "frames.partial"));
    fs::remove_all(dir);
}

TEST(Movie, NoRenderMakesNoPictures) {
    const fs::path dir = scratch_dir("norender");
    write_text(dir / "m.yaml", scene_with("both"));
    const CommandResult r = run_opendraw(dir, "run m.yaml --out out --no-render --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir / "out")) files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    EXPECT_EQ(files, (std::vector<std::string>{"summary.json", "timeseries.csv"}));
    fs::remove_all(dir);
}

TEST(Movie, InterruptKeepsThePreviousMovieAndLeavesAPlayableIncompleteOne) {
    const fs::path dir = scratch_dir("sigint");
    write_text(dir / "m.yaml",
               "name: long_movie\nweb: {viscosity_m2_per_s: 30}\ntime: {end_s: 0.5, sample_interval_s: 1.0e-3}\n"
               "outputs:\n  movie: {fps: 30, sim_seconds_per_video_second: 0.01, width: 640, height: 360}\n");
    fs::create_directories(dir / "out");
    write_text(dir / "out" / "movie.mp4", "the previous, complete movie\n");
    const pid_t pid = start_opendraw(dir, {"run", "m.yaml", "--out", "out"});
    // Wait until a few frames are in the partial movie, then interrupt.
    // The encoded segments go to a packets file until the movie is finished.
    const fs::path partial = dir / "out" / "movie.mp4.partial", packets = dir / "out" / "movie.mp4.partial.packets";
    ASSERT_TRUE(wait_for_file(packets, 20000, 20)) << "the run never started its movie";
    const int status = signal_and_wait(pid, SIGINT);
    EXPECT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    EXPECT_EQ(read_text(dir / "out" / "movie.mp4"), "the previous, complete movie\n");
    EXPECT_FALSE(fs::exists(partial));
    EXPECT_FALSE(fs::exists(packets));
    EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
    const VideoInfo v = probe_video((dir / "out" / "movie.incomplete.mp4").string());
    EXPECT_GT(v.frames, 0);
    EXPECT_LT(v.frames, 1501);
    fs::remove_all(dir);
}

// A constant rate: frame k at start_s + k * rate / fps exactly, the last at or before end_s.
TEST(MovieTiming, ConstantRateIsTheStartPlusWholeIntervals) {
    Scene s;
    s.time.end_s = 0.02;
    s.outputs.movie.enabled = true;
    s.outputs.movie.fps = 10;
    s.outputs.movie.sim_seconds_per_video_second = 0.01;
    const std::vector<double> t = movie_frame_times(s, kMaxMovieFrames);
    ASSERT_EQ(t.size(), 21u);  // 0, 1, ..., 20 ms
    for (std::size_t k = 0; k < t.size(); ++k) EXPECT_EQ(t[k], static_cast<double>(k) * (0.01 / 10));
}

// A slow-down: the time-lapse rate far from the instants, the slow rate at them, a smooth bend
// between (no jump in the frames' spacing), around each perturbation's start and end too.
TEST(MovieTiming, SlowDownBendsSmoothlyAroundTheInstants) {
    Scene s;
    s.time.end_s = 12.0;
    MovieOutput& m = s.outputs.movie;
    m.enabled = true;
    m.fps = 30;
    m.sim_seconds_per_video_second = 1.0;
    m.slow_down.at_s = {3.0};
    m.slow_down.at_perturbations = true;
    m.slow_down.sim_seconds_per_video_second = 0.01;
    m.slow_down.width_s = 0.2;
    s.perturbations.push_back({PerturbedQuantity::youngs_modulus, RampShape::step, 6.0, 3.0, 0.0, 0.85});
    EXPECT_EQ(slow_down_instants(s), (std::vector<double>{3.0, 6.0, 9.0}));
    const std::vector<double> t = movie_frame_times(s, kMaxMovieFrames);
    ASSERT_GT(t.size(), 3u);
    double worst_ratio = 1, spacing_at_3 = 0, spacing_at_1 = 0;
    for (std::size_t k = 1; k + 1 < t.size(); ++k) {
        const double a = t[k] - t[k - 1], b = t[k + 1] - t[k];
        ASSERT_GT(a, 0.0);
        worst_ratio = std::max(worst_ratio, std::max(a / b, b / a));
        if (t[k] <= 3.0 && t[k + 1] > 3.0) spacing_at_3 = b;
        if (t[k] <= 1.0 && t[k + 1] > 1.0) spacing_at_1 = b;
    }
    std::printf("%zu frames, spacing %.3g s at an instant, %.3g s far from them, worst neighbour ratio %.3f\n",
                t.size(), spacing_at_3, spacing_at_1, worst_ratio);
    EXPECT_NEAR(spacing_at_3, 0.01 / 30, 0.02 * 0.01 / 30);
    EXPECT_NEAR(spacing_at_1, 1.0 / 30, 1e-3 / 30);
    EXPECT_LT(worst_ratio, 1.2);  // smooth: no spacing jumps by more than a fifth between frames
    EXPECT_LE(t.back(), s.time.end_s);
    // The HUD's words for the rate.
    EXPECT_EQ(render::playback_label(0.005), "1/200 real time");
    EXPECT_EQ(render::playback_label(2.0), "2x real time");
    EXPECT_EQ(render::playback_label(1.0), "real time");
}

// A slowed movie has one frame per instant of the schedule; its rate shows in the HUD.
TEST(Movie, SlowDownGivesTheScheduledFrames) {
    const fs::path dir = scratch_dir("slow_down");
    write_text(dir / "m.yaml",
               "name: slow\nweb: {viscosity_m2_per_s: 30}\ntime: {end_s: 0.04, sample_interval_s: 1.0e-3}\n"
               "outputs:\n  movie:\n    fps: 10\n    sim_seconds_per_video_second: 0.01\n    width: 320\n    height: 180\n"
               "    format: png\n    slow_down: {at_s: [0.02], sim_seconds_per_video_second: 0.001, width_s: 0.003}\n");
    const CommandResult r = run_opendraw(dir, "run m.yaml --out out --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::size_t expected = movie_frame_times(load_scene((dir / "m.yaml").string()), kMaxMovieFrames).size();
    std::size_t count = 0;
    for (const auto& e : fs::directory_iterator(dir / "out" / "frames")) count += e.path().extension() == ".png";
    EXPECT_EQ(count, expected);
    EXPECT_GT(count, 41u);  // more frames than the 41 of the constant rate
    fs::remove_all(dir);
}

// A bent-time MP4: as many decoded frames as the schedule has instants, lasting frames / fps.
TEST(Movie, SlowDownMp4HasTheMappingsFramesAndDuration) {
    const fs::path dir = scratch_dir("slow_down_mp4");
    write_text(dir / "m.yaml",
               "name: slow\nweb: {viscosity_m2_per_s: 30}\ntime: {end_s: 0.04, sample_interval_s: 1.0e-3}\n"
               "outputs:\n  movie:\n    fps: 10\n    sim_seconds_per_video_second: 0.01\n    width: 320\n    height: 180\n"
               "    slow_down: {at_s: [0.02], sim_seconds_per_video_second: 0.001, width_s: 0.003}\n");
    const CommandResult r = run_opendraw(dir, "run m.yaml --out out --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const long expected = static_cast<long>(movie_frame_times(load_scene((dir / "m.yaml").string()), kMaxMovieFrames).size());
    const VideoInfo v = probe_video((dir / "out" / "movie.mp4").string());
    EXPECT_EQ(v.frames, expected);
    EXPECT_GT(v.frames, 41);  // more than the constant rate's 41
    EXPECT_NEAR(v.duration_s, expected / 10.0, 1e-3);
    fs::remove_all(dir);
}

// A caption is in exactly the decoded frames whose instants its interval covers: frame k (at
// t = k ms) of a movie with the caption against the same movie without it, in the captions' band
// at the top of the frame.
TEST(Movie, CaptionIsInExactlyTheFramesOfItsInterval) {
    const fs::path dir = scratch_dir("caption_frames");
    std::string scene = scene_with("mp4");
    scene.replace(scene.find(", format: mp4}"), 14, ", format: mp4, captions: [{from_s: 0.0065, to_s: 0.0125, text: \"In frames 7 to 12\"}]}");
    write_text(dir / "m.yaml", scene);
    ASSERT_EQ(run_opendraw(dir, "run m.yaml --out with --quiet").exit_code, 0);
    ASSERT_EQ(run_opendraw(dir, "run m.yaml --out without --quiet --set outputs.movie.captions=[]").exit_code, 0);
    for (long k = 0; k <= 20; ++k) {
        const Image a = decode_frame_rgb((dir / "with" / "movie.mp4").string(), k);
        const Image b = decode_frame_rgb((dir / "without" / "movie.mp4").string(), k);
        ASSERT_EQ(a.width, b.width);
        // Pixels of the top fifth that differ by more than a coding error (x264 at crf 20 moves a
        // channel by a few levels; white text on the dark panel by over 100).
        long differing = 0;
        for (int y = 0; y < a.height / 5; ++y)
            for (int x = 0; x < a.width; ++x)
                for (int c = 0; c < 3; ++c) differing += std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c]) > 48;
        const bool covered = k >= 7 && k <= 12;
        if (covered) EXPECT_GT(differing, 100) << "frame " << k << " (t = " << k << " ms) lacks its caption";
        else EXPECT_LT(differing, 10) << "frame " << k << " (t = " << k << " ms) shows a caption";
    }
    fs::remove_all(dir);
}

// The same scene gives the same files on a rerun: the MP4's bytes and every PNG frame's, with the
// plot panels, a caption, a zoom inset, the arrows and a bent clock all on.
TEST(Movie, RerunGivesTheSameMovieAndFramesByteForByte) {
    const fs::path dir = scratch_dir("movie_rerun");
    write_text(dir / "m.yaml",
               "name: rerun\nweb: {viscosity_m2_per_s: 30}\ntime: {end_s: 0.03, sample_interval_s: 1.0e-3}\n"
               "render: {zoom_inset_m: 0.03, force_arrows: true, velocity_arrows: true, inset_plot: false}\n"
               "outputs:\n  movie:\n    fps: 10\n    sim_seconds_per_video_second: 0.01\n    width: 480\n    height: 270\n"
               "    format: both\n    layout: {panels: [eps_T, phi1_deg], panel_width_px: 200}\n"
               "    captions: [{from_s: 0.01, to_s: 0.02, text: \"A caption\"}]\n"
               "    slow_down: {at_s: [0.015], sim_seconds_per_video_second: 0.002, width_s: 0.003}\n");
    ASSERT_EQ(run_opendraw(dir, "run m.yaml --out a --quiet").exit_code, 0);
    ASSERT_EQ(run_opendraw(dir, "run m.yaml --out b --quiet").exit_code, 0);
    EXPECT_EQ(read_text(dir / "a" / "movie.mp4"), read_text(dir / "b" / "movie.mp4"));
    std::size_t frames = 0;
    for (const auto& e : fs::directory_iterator(dir / "a" / "frames")) {
        ++frames;
        EXPECT_EQ(read_text(e.path()), read_text(dir / "b" / "frames" / e.path().filename())) << e.path().filename();
    }
    EXPECT_GT(frames, 31u);  // the slowed clock's frames, more than the constant rate's 31
    fs::remove_all(dir);
}

// slow_down.at_break: a first pass without pictures finds the break (here the start-up's at
// 2500 m/min, about 7 ms in); the movie slows down around it, frame for frame as a slow-down at
// that instant would.
TEST(Movie, SlowDownAtTheBreakFoundByAFirstPass) {
    const fs::path dir = scratch_dir("slow_down_break");
    write_text(dir / "m.yaml",
               "name: brk\nmachine: {speed_m_per_min: 2500}\nnumerics: {nodes: 40}\n"
               "time: {end_s: 0.03, sample_interval_s: 1.0e-4, stop_at_break: false}\n"
               "outputs:\n  movie:\n    fps: 10\n    sim_seconds_per_video_second: 0.01\n    width: 320\n    height: 180\n"
               "    format: png\n    slow_down: {at_break: true, sim_seconds_per_video_second: 0.001, width_s: 0.002}\n");
    const CommandResult r = run_opendraw(dir, "run m.yaml --out out");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string said = "the movie slows down around the break at t = ";
    const std::size_t at = r.output.find(said);
    ASSERT_NE(at, std::string::npos) << r.output;
    const double t_break = std::stod(r.output.substr(at + said.size()));
    EXPECT_GT(t_break, 0.003);
    EXPECT_LT(t_break, 0.02);
    Scene expected = load_scene((dir / "m.yaml").string());
    expected.outputs.movie.slow_down.at_break = false;
    expected.outputs.movie.slow_down.at_s = {t_break};
    std::size_t count = 0;
    for (const auto& e : fs::directory_iterator(dir / "out" / "frames")) count += e.path().extension() == ".png";
    EXPECT_EQ(count, movie_frame_times(expected, kMaxMovieFrames).size());
    EXPECT_GT(count, 31u);  // the constant rate's 31 frames and the slowed ones around the break
    fs::remove_all(dir);
}
