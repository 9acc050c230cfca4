// Report-quality figures with Cairo: stacked x-y panels or one categorical map, plus a caption,
// written as SVG (vector) and PNG (raster). The look follows a matplotlib default figure: DejaVu Sans,
// outward ticks, light grid, colour-blind-safe Okabe-Ito colours.
//
// All text (labels, titles, legend entries, captions) takes a mini markup: "_{...}" is a subscript
// and "^{...}" a superscript, e.g. "ε_{T}" or "m^{2}/s". Anything else is literal UTF-8.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "encode/image.hpp"

namespace opendraw::plot {

// Every aggregate member has a default initializer, so designated initializers may leave any out
// (also without -Wmissing-field-initializers noise).

struct Rgb {
    double r = 0, g = 0, b = 0;  // 0..1
};

// Okabe-Ito order: blue, vermillion, bluish green, reddish purple, orange, sky blue, yellow, black;
// i cycles (negative i too).
Rgb palette(int i);

enum class Style { line, dashed, markers, line_markers, steps };
enum class Marker { square, circle, triangle, cross };

struct Series {
    std::string label{};  // legend text ("" = not in legend)
    // Same size; non-finite points (and ≤ 0 on a log axis) are skipped and break a line.
    std::vector<double> x{}, y{};
    Style style = Style::line;  // steps: flat at y[i] between the midpoints to its neighbours (per-bond values)
    Marker marker = Marker::circle;
    int colour = -1;  // palette index; -1 = the panel's next automatic colour (counting automatic series only)
    double line_width_pt = 1.5;
    double marker_size_pt = 5;    // full width of the marker
    bool hollow_markers = false;  // the paper draws continuum values as open squares
    // Same size as y when set: the area between y and fill_to is filled in the series' colour at
    // a quarter of its opacity (an ensemble's 10-90 % band), under any line.
    std::vector<double> fill_to{};
};

struct HLine {  // dashed grey reference line (e.g. 4 % break strain) with a small label at its right end
    double y = 0;
    std::string label{};
};
struct VLine {  // dashed grey reference line with a small label at its top
    double x = 0;
    std::string label{};
};

struct VBand {  // a shaded span of x behind the data (e.g. a perturbation's window), labelled at its top
    double x0 = 0, x1 = 0;
    std::string label{};
};

struct Panel {
    std::string title{};             // small bold text above the panel's top-left corner, e.g. "(a) N = 40"
    std::string xlabel{}, ylabel{};  // with units, e.g. "arc length from release s (m)"
    // Else from the data, snapped outwards to nice ticks (decades on a log axis), then padded by 4 %.
    std::optional<std::pair<double, double>> xrange{}, yrange{};
    bool log_x = false, log_y = false;
    std::vector<Series> series{};
    std::vector<HLine> hlines{};
    std::vector<VLine> vlines{};
    std::vector<VBand> vbands{};
    enum class LegendPos { top_left, top_right, bottom_left, bottom_right, none } legend = LegendPos::top_right;
};

struct Category {
    std::string label{};
    Rgb colour{0, 0, 0};
};

struct Map {  // a categorical map on a (possibly non-uniform) grid
    std::string xlabel{}, ylabel{}, title{};
    std::vector<double> x{}, y{};       // cell centres, ascending; cell edges at midpoints, outer edges mirrored
    bool log_x = false, log_y = false;  // log axes, midpoints in log space (e.g. for N = 10, 20, 40, 80)
    // Size x.size()*y.size(), index [iy*x.size()+ix] into categories; -1 = no data (light grey,
    // listed in the legend as "no data").
    std::vector<int> cell{};
    std::vector<Category> categories{};      // the legend lists them all
    std::vector<std::string> annotations{};  // empty or same size as cell: short text centred in the cell
};

struct Figure {
    std::vector<Panel> panels{};   // stacked vertically, sharing the figure width
    std::optional<Map> map{};      // if set, drawn instead of the panels
    std::string caption{};         // wrapped text below the plot(s), smaller font; "\n" forces a line break
    double width_pt = 480;         // ~ a report column
    double panel_height_pt = 260;  // per panel (or for the map)
    // Total height including the caption; if unset, panels × panel_height_pt plus the caption.
    std::optional<double> height_pt{};
};

// Writes <stem>.svg (vector) and <stem>.png (raster at png_scale × the pt size, white background).
// Both are rendered in memory first and each is written atomically, so a failure never leaves a
// half-written file. Throws std::runtime_error naming the file on failure and std::invalid_argument
// on inconsistent input (x and y sizes differ, a map cell index out of range, nothing to draw).
void write_figure(const Figure& fig, const std::filesystem::path& stem, double png_scale = 2.0);

// The figure rasterised in memory at `scale` pixels per pt (a movie's plot panels), RGB, on white.
Image render_figure_image(const Figure& fig, double scale);

// The figure's height in pt (the PNG is png_scale × this, rounded).
double figure_height_pt(const Figure& fig);

// Exposed for tests:

// 1-2-5 × 10^k steps covering [lo, hi], the count nearest target_count; only values inside [lo, hi]
// (with 1e-9 relative slack). A degenerate range (lo == hi) is widened around lo first.
std::vector<double> nice_ticks(double lo, double hi, int target_count = 6);

// Shortest decimal that distinguishes ticks at this step: "0", "0.5", "1.25"; "3e-05" style for
// tiny or huge values.
std::string format_tick(double v, double step);

struct Frame {  // the plot area of a panel (or the map) in pt, from the figure's top-left corner
    double left, top, width, height;
};

// The plot area of panel panel_index (ignored for a map figure), from the same layout code as drawing.
Frame plot_frame(const Figure& fig, int panel_index);

// Maps data to pt in the given panel of the figure (or the map), from the same layout code as drawing.
std::pair<double, double> data_to_pt(const Figure& fig, int panel_index, double x, double y);

}  // namespace opendraw::plot
