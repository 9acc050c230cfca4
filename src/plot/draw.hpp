// Drawing the parts of a figure (internal to src/plot). Everything draws in pt on a context whose
// user space is the figure's, with the layout from layout.hpp.
#pragma once

#include <cairo.h>

#include <optional>
#include <vector>

#include "plot/layout.hpp"
#include "plot/plot.hpp"

namespace opendraw::plot {

struct Point {
    double x, y;
};

// A series' connected pieces in data space: runs of plottable points (a non-plottable point ends a
// run); for Style::steps each run is already turned into its staircase.
std::vector<std::vector<Point>> series_paths(const Series& s, bool log_x, bool log_y);

// The panel's series colours, resolving -1 to the next automatic palette colour.
std::vector<Rgb> series_colours(const Panel& panel);

// axes.cpp: grid and reference lines go under the data; the frame, ticks and labels over it.
void draw_grid(cairo_t* cr, const PlotLayout& l);
// Shaded x spans (VBand), under the grid, each labelled at its top left.
void draw_bands(cairo_t* cr, const Panel& panel, const PlotLayout& l);
// Each label goes to the first of its places that keeps clear of the legend box.
void draw_reference_lines(cairo_t* cr, const Panel& panel, const PlotLayout& l, const std::optional<Frame>& legend);
void draw_frame_and_ticks(cairo_t* cr, const PlotLayout& l, bool ticks_on_all_sides);
void draw_axis_labels(cairo_t* cr, const std::string& xlabel, const std::string& ylabel, const std::string& title,
                      const PlotLayout& l);

// series.cpp; the legend draws its samples with the same line style and markers.
void draw_series(cairo_t* cr, const Series& s, Rgb colour, const PlotLayout& l);
void set_line_style(cairo_t* cr, const Series& s);  // width, dash pattern, joins
void draw_marker(cairo_t* cr, const Series& s, double x, double y);
bool has_line(Style style);
bool has_markers(Style style);

// legend.cpp: the box in its corner of the frame (none without labelled series or with LegendPos::none).
std::optional<Frame> legend_box(cairo_t* cr, const Panel& panel, const Frame& frame);
void draw_legend(cairo_t* cr, const Panel& panel, const std::vector<Rgb>& colours, const Frame& box);

// map.cpp
void draw_map(cairo_t* cr, const Map& map, const MapLayout& l);

}  // namespace opendraw::plot
