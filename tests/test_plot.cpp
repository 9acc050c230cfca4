// Report figures (src/plot): tick choice and labels, and the written SVG and PNG. Pixel checks use
// data_to_pt, the same layout the drawing uses, so they test what lands where.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "encode/png.hpp"
#include "plot/plot.hpp"

using namespace opendraw;
using namespace opendraw::plot;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kScale = 2.0;

void expect_ticks(const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_DOUBLE_EQ(got[i], want[i]) << "tick " << i;
}

// One panel over [0, 10]², ticks every 2, with no legend: points like (3, 9) are far from any line.
Panel square_panel() {
    Panel p;
    p.xlabel = "arc length from release s (m)";
    p.ylabel = "strain ε_{T} (–)";
    p.xrange = std::pair{0.0, 10.0};
    p.yrange = std::pair{0.0, 10.0};
    p.legend = Panel::LegendPos::none;
    return p;
}

Series thick(std::vector<double> x, std::vector<double> y, Style style = Style::line) {
    Series s;
    s.x = std::move(x);
    s.y = std::move(y);
    s.style = style;
    s.line_width_pt = 5;
    return s;
}

class PlotFigure : public ::testing::Test {
protected:
    void SetUp() override { dir_ = opendraw::testing::scratch_dir("plot"); }
    void TearDown() override { fs::remove_all(dir_); }

    // Writes fig and reads its PNG back.
    Image render(const Figure& fig) {
        write_figure(fig, dir_ / "fig", kScale);
        return read_png(dir_ / "fig.png");
    }

    // The pixel under data point (x, y) of panel i.
    static Rgb pixel_at(const Image& im, const Figure& fig, int i, double x, double y) {
        const auto [px, py] = data_to_pt(fig, i, x, y);
        return pixel_at_pt(im, px, py);
    }
    static Rgb pixel_at_pt(const Image& im, double px, double py) {
        const std::uint8_t* p = im.pixel(static_cast<int>(px * kScale), static_cast<int>(py * kScale));
        return {p[0] / 255.0, p[1] / 255.0, p[2] / 255.0};
    }

    fs::path dir_;
};

// Within a few 8-bit units.
::testing::AssertionResult same_colour(Rgb got, Rgb want) {
    const double d = std::max({std::abs(got.r - want.r), std::abs(got.g - want.g), std::abs(got.b - want.b)});
    if (d <= 4 / 255.0) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got (" << got.r * 255 << ", " << got.g * 255 << ", " << got.b * 255
                                         << "), want (" << want.r * 255 << ", " << want.g * 255 << ", " << want.b * 255
                                         << ")";
}

const Rgb kWhite{1, 1, 1};

}  // namespace

TEST(PlotNiceTicks, SmallStrainRangeInHalfPercentSteps) {
    expect_ticks(nice_ticks(0, 0.031), {0, 0.005, 0.01, 0.015, 0.02, 0.025, 0.03});
}

TEST(PlotNiceTicks, RollSpeedRangeInHundreds) { expect_ticks(nice_ticks(1400, 1800), {1400, 1500, 1600, 1700, 1800}); }

TEST(PlotNiceTicks, SymmetricRangeHasAnExactZero) {
    const auto t = nice_ticks(-1, 1);
    expect_ticks(t, {-1, -0.5, 0, 0.5, 1});
    EXPECT_FALSE(std::signbit(t[2]));
}

TEST(PlotNiceTicks, OnlyValuesInsideTheRange) { expect_ticks(nice_ticks(0.013, 0.97), {0.2, 0.4, 0.6, 0.8}); }

TEST(PlotNiceTicks, EndpointsSurviveRoundOff) {
    // 0.3 / 0.05 is 5.999999999999999 in doubles; the slack keeps the last tick.
    expect_ticks(nice_ticks(0, 0.3), {0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3});
}

TEST(PlotNiceTicks, DegenerateRangeIsWidenedAroundTheValue) {
    const auto t = nice_ticks(5, 5);
    ASSERT_GE(t.size(), 3u);
    EXPECT_LT(t.front(), 5);
    EXPECT_GT(t.back(), 5);
    EXPECT_NE(std::find(t.begin(), t.end(), 5.0), t.end());
    expect_ticks(nice_ticks(0, 0), {-1, -0.5, 0, 0.5, 1});
}

TEST(PlotNiceTicks, TargetCountSetsTheDensity) {
    EXPECT_EQ(nice_ticks(0, 10, 3).size(), 3u);    // 0, 5, 10
    EXPECT_EQ(nice_ticks(0, 10, 11).size(), 11u);  // 0, 1, ..., 10
}

TEST(PlotFormatTick, ShortestDecimalsForTheStep) {
    EXPECT_EQ(format_tick(0, 0.5), "0");
    EXPECT_EQ(format_tick(-0.0, 0.5), "0");
    EXPECT_EQ(format_tick(1e-17, 0.1), "0");  // round-off next to zero
    EXPECT_EQ(format_tick(0.5, 0.5), "0.5");
    EXPECT_EQ(format_tick(1.25, 0.25), "1.25");
    EXPECT_EQ(format_tick(1.5, 0.25), "1.5");
    EXPECT_EQ(format_tick(0.015000000000000001, 0.005), "0.015");
    EXPECT_EQ(format_tick(-0.5, 0.5), "-0.5");
    EXPECT_EQ(format_tick(1500, 100), "1500");
    EXPECT_EQ(format_tick(3, 1), "3");
}

TEST(PlotFormatTick, ScientificForTinyAndHugeValues) {
    EXPECT_EQ(format_tick(3e-5, 1e-5), "3e-05");
    EXPECT_EQ(format_tick(1.5e-5, 5e-6), "1.5e-05");
    EXPECT_EQ(format_tick(2e6, 1e6), "2e+06");
    EXPECT_EQ(format_tick(0.50001, 1e-5), "0.50001");  // a fine step on a large value stays fixed
}

TEST(PlotPalette, OkabeItoOrderThatCycles) {
    EXPECT_TRUE(same_colour(palette(0), {0x00 / 255.0, 0x72 / 255.0, 0xB2 / 255.0}));
    EXPECT_TRUE(same_colour(palette(1), {0xD5 / 255.0, 0x5E / 255.0, 0x00 / 255.0}));
    EXPECT_TRUE(same_colour(palette(7), {0, 0, 0}));
    EXPECT_TRUE(same_colour(palette(8), palette(0)));
    EXPECT_TRUE(same_colour(palette(-1), palette(7)));
}

TEST_F(PlotFigure, PngSizeSeriesColourAndWhiteBackground) {
    Figure fig;
    Panel p = square_panel();
    p.series.push_back(thick({0, 10}, {1, 9}));
    fig.panels = {p};
    const Image im = render(fig);
    EXPECT_EQ(im.width, std::lround(fig.width_pt * kScale));
    EXPECT_EQ(im.height, std::lround(figure_height_pt(fig) * kScale));
    EXPECT_EQ(figure_height_pt(fig), fig.panel_height_pt);               // one panel, no caption
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 2.5, 3), palette(0)));  // upwards on the page
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 2.5, 7), kWhite));
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 3, 9), kWhite));
    EXPECT_TRUE(same_colour(pixel_at_pt(im, 1, 1), kWhite));  // the page corner
}

TEST_F(PlotFigure, SvgIsAnXmlSvgDocument) {
    Figure fig;
    Panel p = square_panel();
    p.series.push_back(thick({0, 10}, {5, 5}));
    fig.panels = {p};
    write_figure(fig, dir_ / "fig");
    const std::string svg = opendraw::testing::read_text(dir_ / "fig.svg");
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("480pt"), std::string::npos);  // sized in pt, a report column
    EXPECT_FALSE(fs::exists(dir_ / "fig.svg.partial"));
}

TEST_F(PlotFigure, NonFinitePointsBreakTheLine) {
    Figure fig;
    Panel p = square_panel();
    p.series.push_back(thick({0, 10}, {kNaN, kNaN}));  // nothing at all to draw
    p.series.push_back(thick({0, 5, 10}, {2, 5, 8}));
    fig.panels = {p};
    Image im = render(fig);
    ASSERT_TRUE(same_colour(pixel_at(im, fig, 0, 5, 5), palette(1)));  // the line itself, unbroken

    fig.panels[0].series[1].y[1] = kNaN;  // both segments touch the NaN point
    im = render(fig);
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 5, 5), kWhite));
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 2.5, 3.5), kWhite));
}

TEST_F(PlotFigure, LinesAreClippedToTheFrame) {
    Figure fig;
    Panel p = square_panel();
    p.series.push_back(thick({3, 3}, {-100, 100}));
    fig.panels = {p};
    const Image im = render(fig);
    const Frame f = plot_frame(fig, 0);
    const double x = data_to_pt(fig, 0, 3, 0).first;
    EXPECT_TRUE(same_colour(pixel_at_pt(im, x, f.top + f.height / 2), palette(0)));
    EXPECT_TRUE(same_colour(pixel_at_pt(im, x, f.top - 2), kWhite));
    EXPECT_TRUE(same_colour(pixel_at_pt(im, x, f.top + f.height + 2), kWhite));
}

TEST_F(PlotFigure, StepsDrawAStaircase) {
    Figure fig;
    Panel p = square_panel();
    p.series.push_back(thick({1, 2, 3}, {2, 2, 6}, Style::steps));
    fig.panels = {p};
    const Image im = render(fig);
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 2.25, 2), palette(0)));  // bond 2 stays flat past its centre
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 2.5, 3), palette(0)));   // the riser at the midpoint
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 2.75, 6), palette(0)));
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 0.75, 2), palette(0)));  // the mirrored outer half step
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 2.25, 3), kWhite));      // where a straight line would run
}

TEST_F(PlotFigure, HollowMarkersAreOpen) {
    Figure fig;
    Panel p = square_panel();
    Series s = thick({5}, {5}, Style::markers);
    s.marker = Marker::square;
    s.marker_size_pt = 12;
    s.hollow_markers = true;
    p.series.push_back(s);
    fig.panels = {p};
    const auto [cx, cy] = data_to_pt(fig, 0, 5, 5);
    Image im = render(fig);
    EXPECT_TRUE(same_colour(pixel_at_pt(im, cx, cy), kWhite));
    EXPECT_TRUE(same_colour(pixel_at_pt(im, cx + 6, cy), palette(0)));  // on the outline

    fig.panels[0].series[0].hollow_markers = false;
    im = render(fig);
    EXPECT_TRUE(same_colour(pixel_at_pt(im, cx, cy), palette(0)));
}

TEST_F(PlotFigure, StackedPanelsShareTheirLeftEdge) {
    Figure fig;
    Panel a = square_panel(), b = square_panel();
    b.yrange = std::pair{1400.0, 1800.0};  // wider tick labels
    b.ylabel = "speed v (m/min)";
    fig.panels = {a, b};
    const Frame fa = plot_frame(fig, 0), fb = plot_frame(fig, 1);
    EXPECT_DOUBLE_EQ(fa.left, fb.left);
    EXPECT_DOUBLE_EQ(fa.width, fb.width);
    EXPECT_GT(fb.top, fa.top + fa.height);
    EXPECT_DOUBLE_EQ(figure_height_pt(fig), 2 * fig.panel_height_pt);
    EXPECT_THROW(plot_frame(fig, 2), std::out_of_range);
}

TEST_F(PlotFigure, CaptionWrapsAndAddsHeight) {
    Figure fig;
    fig.panels = {square_panel()};
    fig.caption = "Short.";
    const double one_line = figure_height_pt(fig);
    EXPECT_GT(one_line, fig.panel_height_pt);
    fig.caption = std::string(60, 'x') + " " + std::string(60, 'y') + " " + std::string(60, 'z');
    const double pitch = figure_height_pt(fig) - one_line;
    EXPECT_GT(pitch, 2 * 9.0);  // three lines of 9 pt text instead of one
    EXPECT_LT(pitch, 2 * 9.0 * 1.6);
}

TEST_F(PlotFigure, LogAxisPlacesDecadesEvenly) {
    Figure fig;
    Panel p;
    p.log_x = true;
    p.series.push_back(thick({1e-6, 1e-2}, {1, 2}));
    fig.panels = {p};
    const double x6 = data_to_pt(fig, 0, 1e-6, 1).first, x4 = data_to_pt(fig, 0, 1e-4, 1).first,
                 x2 = data_to_pt(fig, 0, 1e-2, 1).first;
    EXPECT_NEAR(x4 - x6, x2 - x4, 1e-9);
    const Frame f = plot_frame(fig, 0);
    EXPECT_GT(x6, f.left);  // padded inside the frame
    EXPECT_LT(x2, f.left + f.width);
    EXPECT_NO_THROW(write_figure(fig, dir_ / "log"));
}

TEST_F(PlotFigure, MapCellsHaveTheirCategoryColour) {
    Figure fig;
    Map m;
    m.xlabel = "nodes N";
    m.ylabel = "speed (m/min)";
    m.x = {10, 20, 40};  // non-uniform: edges at 5, 15, 30, 50
    m.y = {1400, 1600};
    m.categories = {{"stable", palette(2)}, {"break", palette(1)}};
    m.cell = {0, 0,  1,   // 1400 m/min
              1, -1, 0};  // 1600 m/min
    fig.map = m;
    const Image im = render(fig);
    for (std::size_t iy = 0; iy < m.y.size(); ++iy) {
        for (std::size_t ix = 0; ix < m.x.size(); ++ix) {
            const int c = m.cell[iy * m.x.size() + ix];
            const Rgb want = c < 0 ? Rgb{0.9, 0.9, 0.9} : m.categories[c].colour;
            EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, m.x[ix], m.y[iy]), want)) << ix << ", " << iy;
        }
    }
    // Near the far edge of the widest cell, still inside it.
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 48, 1400), m.categories[1].colour));
}

TEST_F(PlotFigure, MapAnnotationsContrastWithTheCell) {
    Figure fig;
    Map m;
    m.x = {0, 1};
    m.y = {0};
    m.categories = {{"dark", {0, 0, 0}}, {"light", {1, 1, 0.8}}};
    m.cell = {0, 1};
    m.annotations = {"█", "█"};  // a full block: the glyph's colour shows at the cell centre
    fig.map = m;
    const Image im = render(fig);
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 0, 0), kWhite));
    EXPECT_TRUE(same_colour(pixel_at(im, fig, 0, 1, 0), {0, 0, 0}));
}

TEST_F(PlotFigure, MissingDirectoryThrowsNamingThePathAndLeavesNoFile) {
    Figure fig;
    fig.panels = {square_panel()};
    const fs::path stem = dir_ / "missing" / "fig";
    try {
        write_figure(fig, stem);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find((dir_ / "missing" / "fig.svg").string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir_ / "missing"));
    EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(PlotFigure, InconsistentInputIsRejectedBeforeWriting) {
    Figure fig;
    Panel p = square_panel();
    p.series.push_back(thick({0, 1, 2}, {0, 1}));
    fig.panels = {p};
    EXPECT_THROW(write_figure(fig, dir_ / "fig"), std::invalid_argument);

    Figure map_fig;
    Map m;
    m.x = {0, 1};
    m.y = {0};
    m.categories = {{"only", palette(0)}};
    m.cell = {0, 1};  // category 1 does not exist
    map_fig.map = m;
    EXPECT_THROW(write_figure(map_fig, dir_ / "fig"), std::invalid_argument);

    EXPECT_THROW(write_figure(Figure{}, dir_ / "fig"), std::invalid_argument);
    EXPECT_TRUE(fs::is_empty(dir_));
}
