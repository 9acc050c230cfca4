#include <algorithm>

#include "plot/draw.hpp"
#include "plot/style.hpp"
#include "plot/text.hpp"

namespace opendraw::plot {

using namespace style;

namespace {

constexpr double kInset = 6;    // legend box to the frame
constexpr double kPadding = 4;  // inside the box
constexpr double kSample = 22;  // length of the line sample
constexpr double kSampleGap = 5;
constexpr double kRowPitch = 1.45 * kLegendFont.size_pt;
constexpr double kBorderWidth = 0.5;

}  // namespace

std::optional<Frame> legend_box(cairo_t* cr, const Panel& panel, const Frame& frame) {
    using Pos = Panel::LegendPos;
    double text_width = 0;
    int rows = 0;
    for (const Series& s : panel.series) {
        if (s.label.empty()) continue;
        text_width = std::max(text_width, measure_text(cr, s.label, kLegendFont).width);
        ++rows;
    }
    if (panel.legend == Pos::none || rows == 0) return std::nullopt;
    const double w = kPadding + kSample + kSampleGap + text_width + kPadding;
    const double h = 2 * kPadding + rows * kRowPitch;
    const bool left = panel.legend == Pos::top_left || panel.legend == Pos::bottom_left;
    const bool top = panel.legend == Pos::top_left || panel.legend == Pos::top_right;
    return Frame{left ? frame.left + kInset : frame.left + frame.width - kInset - w,
                 top ? frame.top + kInset : frame.top + frame.height - kInset - h, w, h};
}

void draw_legend(cairo_t* cr, const Panel& panel, const std::vector<Rgb>& colours, const Frame& box) {
    cairo_rectangle(cr, box.left, box.top, box.width, box.height);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    set_colour(cr, kLegendBorder);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_line_width(cr, kBorderWidth);
    cairo_stroke(cr);

    int row = 0;
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
        const Series& s = panel.series[i];
        if (s.label.empty()) continue;
        const double y = box.top + kPadding + (row++ + 0.5) * kRowPitch;
        const double sx = box.left + kPadding;
        set_colour(cr, colours[i]);
        if (has_line(s.style)) {
            set_line_style(cr, s);
            cairo_move_to(cr, sx, y);
            cairo_line_to(cr, sx + kSample, y);
            cairo_stroke(cr);
        }
        if (has_markers(s.style)) draw_marker(cr, s, sx + kSample / 2, y);
        set_colour(cr, kText);
        draw_text(cr, s.label, kLegendFont, sx + kSample + kSampleGap, y, HAlign::left, VAlign::middle);
    }
}

}  // namespace opendraw::plot
