// Renderer: strain colours, framing, the phi1 arc, and golden frames compared with the
// `opendraw diff` metric (channel threshold 24, one-pixel blend neighbourhood) at a tolerance of
// 0.05% of the pixels. The neighbourhood absorbs sub-pixel anti-aliasing changes between
// Mesa/LLVM versions; the tolerance is set by the smallest defect the goldens must catch: the
// release marker covers ~0.15% of a 640x360 frame, so the tolerance sits at a third of that
// (the printed numbers below show each margin).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "app/image_diff.hpp"
#include "cli_helpers.hpp"
#include "encode/png.hpp"
#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/renderer.hpp"

using namespace opendraw;
using namespace opendraw::testing;
namespace fs = std::filesystem;

TEST(Colormap, ViridisMatchesMatplotlibAtItsEndsAndMiddle) {
    // matplotlib's viridis table at 0, 0.5 and 1; the polynomial fit is within ~1%.
    const Colormap v("viridis");
    const struct {
        double u;
        float r, g, b;
    } ref[] = {{0.0, 0.267004f, 0.004874f, 0.329415f}, {0.5, 0.127568f, 0.566949f, 0.550556f},
               {1.0, 0.993248f, 0.906157f, 0.143936f}};
    for (const auto& p : ref) {
        const Rgb c = v.at(p.u);
        EXPECT_NEAR(c.r, p.r, 0.015) << p.u;
        EXPECT_NEAR(c.g, p.g, 0.015) << p.u;
        EXPECT_NEAR(c.b, p.b, 0.015) << p.u;
    }
}

TEST(Colormap, StrainMapsLinearlyOntoTheFixedRangeAndClamps) {
    const Colormap v("viridis"), r("viridis_r");
    EXPECT_DOUBLE_EQ(normalized(0.02, 0.0, 0.04), 0.5);
    EXPECT_DOUBLE_EQ(normalized(-0.01, 0.0, 0.04), 0.0);
    EXPECT_DOUBLE_EQ(normalized(0.09, 0.0, 0.04), 1.0);
    EXPECT_FLOAT_EQ(r.at(0.2).g, v.at(0.8).g);
    // Lightness grows along viridis: a perceptually ordered scale.
    double last = -1;
    for (int i = 0; i <= 20; ++i) {
        const Rgb c = v.at(i / 20.0);
        const double luma = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
        EXPECT_GT(luma, last);
        last = luma;
    }
    EXPECT_THROW(Colormap("jet"), std::invalid_argument);
}

TEST(Camera, FramingKeepsEveryNodeInsideWithMarginsAndTheAspect) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.15, 0.15);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<double> xs, ys;
        for (int i = 0; i < 60; ++i) xs.push_back(0.69 + u(rng)), ys.push_back(2 * u(rng));
        const double aspect = trial % 2 ? 16.0 / 9.0 : 4.0 / 3.0;
        const ViewBox b = frame_open_draw(1.38, 0.675, 0.675, xs, ys, aspect);
        EXPECT_NEAR(b.width() / b.height(), aspect, 1e-9);
        const double margin = 0.05 * std::min(b.width(), b.height());
        for (std::size_t i = 0; i < xs.size(); ++i) {
            EXPECT_GT(xs[i], b.x0 + margin);
            EXPECT_LT(xs[i], b.x1 - margin);
            EXPECT_GT(ys[i], b.y0 + margin);
            EXPECT_LT(ys[i], b.y1 - margin);
        }
    }
}

TEST(Phi1Arc, RunsFromTheLineOfCentresToTheReleaseAngleAtItsRadius) {
    const double phi1 = 8.75 * M_PI / 180.0, r = 0.7;
    const auto pts = phi1_arc_points(phi1, r, 10);
    ASSERT_EQ(pts.size(), 11u);
    EXPECT_NEAR(pts.front().first, r, 1e-15);
    EXPECT_NEAR(pts.front().second, 0.0, 1e-15);
    EXPECT_NEAR(std::atan2(pts.back().second, pts.back().first), phi1, 1e-14);
    for (const auto& p : pts) EXPECT_NEAR(std::hypot(p.first, p.second), r, 1e-14);
    // A release below the line of centres (negative phi1) draws the arc downwards.
    EXPECT_LT(phi1_arc_points(-0.1, r, 4).back().second, 0.0);
}

namespace {

// Renders a golden case through the product's own path (opendraw run), with overrides, and reads
// the picture its golden is: `picture` in the output folder.
Image run_golden_case(const std::string& name, const std::string& extra, const std::string& picture) {
    const fs::path out = scratch_dir("golden_" + name);
    const CommandResult r =
        run_opendraw(OPENDRAW_SOURCE_DIR, "run tests/golden/" + name + ".yaml --quiet --out " + out.string() + " " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const Image img = read_png(out / picture);
    fs::remove_all(out);
    return img;
}

// A snapshot golden case: its snapshot at 0.06 s; a movie's: its frame 7 (tests/golden/regenerate.sh).
Image render_case(const std::string& name, const std::string& extra = "") {
    return run_golden_case(name, extra, "snapshot_0.06.png");
}
Image render_movie_case(const std::string& name, const std::string& extra = "") {
    return run_golden_case(name, extra, "frames/frame_00007.png");
}

// The golden comparison movie's still (tests/golden/comparison.sweep.yaml), its sweep file edited
// by `edit` (a text and its replacement) for the deliberate failures.
Image render_comparison_case(const std::string& from = "", const std::string& to = "") {
    const fs::path out = scratch_dir("golden_comparison");
    const fs::path golden_dir = fs::path(OPENDRAW_SOURCE_DIR) / "tests/golden";
    std::string sweep = read_text(golden_dir / "comparison.sweep.yaml");
    sweep.replace(sweep.find("scene: comparison/"), 18, "scene: " + (golden_dir / "comparison").string() + "/");
    if (!from.empty()) {
        const std::size_t at = sweep.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) sweep.replace(at, from.size(), to);
    }
    write_text(out / "comparison.sweep.yaml", sweep);
    const CommandResult r = run_opendraw(out, "sweep comparison.sweep.yaml --render --quiet --out out");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const Image img = read_png(out / "out/comparison.png");
    fs::remove_all(out);
    return img;
}

Image golden(const std::string& name) { return read_png(fs::path(OPENDRAW_SOURCE_DIR) / "tests/golden" / (name + ".png")); }

double metric(const Image& a, const Image& b) { return compare_images(a, b).metric; }

constexpr double kGoldenTolerancePercent = 0.05;

Image shifted(const Image& img, int dx) {
    Image out(img.width, img.height);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const int sx = std::clamp(x - dx, 0, img.width - 1);
            std::copy_n(img.pixel(sx, y), 3, out.pixel(x, y));
        }
    return out;
}

}  // namespace

TEST(GoldenFrames, MatchWithinTheDiffTolerance) {
    for (const char* name : {"steady_side", "perturbed_side", "perspective", "captioned_side", "zoom_inset_side", "arrows_side"}) {
        const double m = metric(render_case(name), golden(name));
        std::printf("%s: %.4f%% of pixels differ from tests/golden/%s.png\n", name, m, name);
        EXPECT_LE(m, kGoldenTolerancePercent) << name;
    }
}

TEST(GoldenFrames, DeliberatelyWrongFramesFail) {
    const Image good = golden("steady_side");
    const double reversed = metric(render_case("steady_side", "--set render.colormap=viridis_r"), good);
    const double no_marker = metric(render_case("steady_side", "--set render.release_marker=false"), good);
    const double moved = metric(shifted(good, 3), good);
    const double moved_release = metric(golden("perturbed_side"), golden("steady_side"));
    std::printf("reversed colormap %.3f%%, release marker missing %.3f%%, shifted 3 px %.3f%%, other scene %.3f%%\n",
                reversed, no_marker, moved, moved_release);
    EXPECT_GT(reversed, kGoldenTolerancePercent);
    EXPECT_GT(no_marker, kGoldenTolerancePercent);
    EXPECT_GT(moved, kGoldenTolerancePercent);
    EXPECT_GT(moved_release, kGoldenTolerancePercent);
}

// A caption that is missing, or shown at the wrong time, fails its golden.
TEST(GoldenFrames, AMissingOrMistimedCaptionFails) {
    const Image good = golden("captioned_side");
    const double none = metric(render_case("captioned_side", "--set outputs.movie.captions=[]"), good);
    const double late = metric(render_case("captioned_side", "--set outputs.movie.captions.0.from_s=0.061"), good);
    std::printf("caption missing %.3f%%, caption not yet shown %.3f%%\n", none, late);
    EXPECT_GT(none, kGoldenTolerancePercent);
    EXPECT_GT(late, kGoldenTolerancePercent);
}

// The zoom inset on the release point: missing, or showing another width, fails its golden.
TEST(GoldenFrames, AMissingOrWrongZoomInsetFails) {
    const Image good = golden("zoom_inset_side");
    const double none = metric(render_case("zoom_inset_side", "--set render.zoom_inset_m=0"), good);
    const double wider = metric(render_case("zoom_inset_side", "--set render.zoom_inset_m=0.06"), good);
    std::printf("zoom inset missing %.3f%%, twice as wide %.3f%%\n", none, wider);
    EXPECT_GT(none, kGoldenTolerancePercent);
    EXPECT_GT(wider, kGoldenTolerancePercent);
}

// The composite frame: the view beside plot panels with a cursor and the perturbation's window.
// Its golden fails when a panel shows another quantity, when the cursor and curves stand at
// another instant, or when the panels are missing (the view alone, at the frame's full width).
TEST(GoldenFrames, CompositeFrameMatchesAndWrongPanelsFail) {
    const Image good = golden("composite");
    const double m = metric(render_movie_case("composite"), good);
    std::printf("composite: %.4f%% of pixels differ from tests/golden/composite.png\n", m);
    EXPECT_LE(m, kGoldenTolerancePercent);
    const double other_panel =
        metric(render_movie_case("composite", "--set outputs.movie.layout.panels.1=web_length_m"), good);
    const double other_time =
        metric(render_movie_case("composite", "--set outputs.movie.sim_seconds_per_video_second=0.05"), good);
    const double no_panels = metric(render_movie_case("composite", "--set outputs.movie.layout.panels=[]"), good);
    std::printf("other panel %.3f%%, another instant %.3f%%, no panels %.3f%%\n", other_panel, other_time, no_panels);
    EXPECT_GT(other_panel, kGoldenTolerancePercent);
    EXPECT_GT(other_time, kGoldenTolerancePercent);
    EXPECT_GT(no_panels, kGoldenTolerancePercent);
}

// A sweep's comparison movie: two runs' views stacked on one clock beside one eps_T plot, the
// second run's pane saying that it ended. Its golden fails when the runs trade places, when the
// still stands at another instant, when the plot shows another column, and when the second run
// has not ended (no note).
TEST(GoldenFrames, ComparisonMovieStillMatchesAndWrongOnesFail) {
    const Image good = golden("comparison");
    const double m = metric(render_comparison_case(), good);
    std::printf("comparison: %.4f%% of pixels differ from tests/golden/comparison.png\n", m);
    EXPECT_LE(m, kGoldenTolerancePercent);
    const std::string a = "  - {label: \"20 ms drop\", set: {perturbations.0.duration_s: 0.02}}\n";
    const std::string b = "  - {label: \"30 ms drop\", set: {perturbations.0.duration_s: 0.03, time.end_s: 0.05}}\n";
    const double swapped = metric(render_comparison_case(a + b, b + a), good);
    const double other_time = metric(render_comparison_case("still_at_s: 0.054", "still_at_s: 0.036"), good);
    const double other_column = metric(render_comparison_case("y: eps_T", "y: phi1_deg"), good);
    const double not_ended = metric(render_comparison_case(", time.end_s: 0.05", ""), good);
    std::printf("runs swapped %.3f%%, another instant %.3f%%, another column %.3f%%, second run not ended %.3f%%\n",
                swapped, other_time, other_column, not_ended);
    EXPECT_GT(swapped, kGoldenTolerancePercent);
    EXPECT_GT(other_time, kGoldenTolerancePercent);
    EXPECT_GT(other_column, kGoldenTolerancePercent);
    EXPECT_GT(not_ended, kGoldenTolerancePercent);
}

// The teaching arrows: a missing force pair (with its gauge) or missing speed arrows fail the golden.
TEST(GoldenFrames, ArrowsMatchAndMissingArrowsFail) {
    const Image good = golden("arrows_side");
    const double no_forces = metric(render_case("arrows_side", "--set render.force_arrows=false"), good);
    const double no_speeds = metric(render_case("arrows_side", "--set render.velocity_arrows=false"), good);
    std::printf("force arrows and gauge missing %.3f%%, speed arrows missing %.3f%%\n", no_forces, no_speeds);
    EXPECT_GT(no_forces, kGoldenTolerancePercent);
    EXPECT_GT(no_speeds, kGoldenTolerancePercent);
}
