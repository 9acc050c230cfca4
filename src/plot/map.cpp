#include <cmath>

#include "plot/draw.hpp"
#include "plot/style.hpp"
#include "plot/text.hpp"

namespace opendraw::plot {

using namespace style;

namespace {

constexpr double kSeparatorWidth = 0.75;
constexpr double kSwatchBorderWidth = 0.4;  // keeps yellow and the no-data grey visible on white
constexpr Font kAnnotationFont{7};

// Relative luminance (sRGB, linearised) decides black or white text on a cell.
double luminance(Rgb c) {
    const auto lin = [](double u) { return u <= 0.04045 ? u / 12.92 : std::pow((u + 0.055) / 1.055, 2.4); };
    return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

Rgb cell_colour(const Map& m, std::size_t i) { return m.cell[i] < 0 ? kNoData : m.categories[m.cell[i]].colour; }

}  // namespace

void draw_map(cairo_t* cr, const Map& m, const MapLayout& l) {
    const Axis& ax = l.plot.x;
    const Axis& ay = l.plot.y;
    const std::size_t nx = m.x.size();
    for (std::size_t iy = 0; iy < m.y.size(); ++iy) {
        for (std::size_t ix = 0; ix < nx; ++ix) {
            const double x0 = ax.to_pt(l.x_edges[ix]), x1 = ax.to_pt(l.x_edges[ix + 1]);
            const double y0 = ay.to_pt(l.y_edges[iy]), y1 = ay.to_pt(l.y_edges[iy + 1]);
            cairo_rectangle(cr, x0, y1, x1 - x0, y0 - y1);
            set_colour(cr, cell_colour(m, iy * nx + ix));
            cairo_fill(cr);
        }
    }

    // White separators on the inner cell edges.
    const Frame& f = l.plot.frame;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, kSeparatorWidth);
    for (std::size_t i = 1; i + 1 < l.x_edges.size(); ++i) {
        cairo_move_to(cr, ax.to_pt(l.x_edges[i]), f.top);
        cairo_line_to(cr, ax.to_pt(l.x_edges[i]), f.top + f.height);
    }
    for (std::size_t i = 1; i + 1 < l.y_edges.size(); ++i) {
        cairo_move_to(cr, f.left, ay.to_pt(l.y_edges[i]));
        cairo_line_to(cr, f.left + f.width, ay.to_pt(l.y_edges[i]));
    }
    cairo_stroke(cr);

    if (!m.annotations.empty()) {
        for (std::size_t iy = 0; iy < m.y.size(); ++iy) {
            for (std::size_t ix = 0; ix < nx; ++ix) {
                const double v = luminance(cell_colour(m, iy * nx + ix)) > 0.4 ? 0.0 : 1.0;
                cairo_set_source_rgb(cr, v, v, v);
                draw_text(cr, m.annotations[iy * nx + ix], kAnnotationFont, ax.to_pt(m.x[ix]), ay.to_pt(m.y[iy]),
                          HAlign::centre, VAlign::middle);
            }
        }
    }

    draw_frame_and_ticks(cr, l.plot, false);
    draw_axis_labels(cr, m.xlabel, m.ylabel, m.title, l.plot);

    for (std::size_t row = 0; row < l.legend.size(); ++row) {
        const double top = l.legend_top + row * kMapLegendPitch;
        cairo_rectangle(cr, l.legend_left, top, kSwatch, kSwatch);
        set_colour(cr, l.legend[row].colour);
        cairo_fill_preserve(cr);
        set_colour(cr, kLegendBorder);
        cairo_set_line_width(cr, kSwatchBorderWidth);
        cairo_stroke(cr);
        set_colour(cr, kText);
        draw_text(cr, l.legend[row].label, kLegendFont, l.legend_left + kSwatch + kSwatchGap, top + kSwatch / 2,
                  HAlign::left, VAlign::middle);
    }
}

}  // namespace opendraw::plot
