// Where everything goes (internal to src/plot): axis ranges, margins from measured text, the plot
// frames, the caption lines. Drawing and data_to_pt both use this, so tests see the drawn geometry.
#pragma once

#include <cairo.h>

#include <optional>
#include <string>
#include <vector>

#include "plot/plot.hpp"
#include "plot/ticks.hpp"

namespace opendraw::plot {

struct Axis {
    double lo, hi;  // data range
    bool log = false;
    double pt_lo, pt_hi;  // where lo and hi go (for y, pt_lo is the frame's bottom)
    AxisTicks ticks;

    double to_pt(double v) const;
    bool plottable(double v) const;  // finite, and positive on a log axis
};

struct PlotLayout {  // a panel or the map
    Frame frame;
    Axis x, y;
    double ylabel_baseline_x;  // the rotated y label's baseline
    double xlabel_top;
    double title_top;
};

struct MapLayout {
    PlotLayout plot;
    std::vector<double> x_edges, y_edges;  // cell boundaries, size x.size() + 1 and y.size() + 1
    std::vector<Category> legend;          // the categories, then "no data" if some cell is -1
    double legend_left, legend_top;
};

struct FigureLayout {
    double width, height;
    std::vector<PlotLayout> panels;  // one per Figure::panels entry (empty when a map is drawn)
    std::optional<MapLayout> map;
    std::vector<std::string> caption_lines;
    double caption_top;
};

// Validates fig (std::invalid_argument) and lays it out, measuring text with cr.
FigureLayout layout_figure(cairo_t* cr, const Figure& fig);

}  // namespace opendraw::plot
