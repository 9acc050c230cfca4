#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "plot/draw.hpp"
#include "plot/style.hpp"
#include "plot/text.hpp"

namespace opendraw::plot {

using namespace style;

namespace {

constexpr double kMinorTick = 0.6;     // minor tick length relative to a major one
constexpr double kLabelSpacing = 3;    // least gap between neighbouring tick labels
constexpr double kReferenceInset = 3;  // reference-line label to the frame
constexpr double kReferenceGap = 2;    // reference-line label to its line
constexpr double kReferenceDash[] = {4, 2.5};

double right_of(const Frame& f) { return f.left + f.width; }
double bottom_of(const Frame& f) { return f.top + f.height; }

void clip_to(cairo_t* cr, const Frame& f) {
    cairo_rectangle(cr, f.left, f.top, f.width, f.height);
    cairo_clip(cr);
}

void line(cairo_t* cr, double x0, double y0, double x1, double y1) {
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    cairo_stroke(cr);
}

// Tick marks along one side: outward from the frame, by the unit normal (nx, ny).
void ticks_along(cairo_t* cr, const Axis& a, bool vertical_axis, double edge, double nx, double ny) {
    const auto mark = [&](double v, double length) {
        const double p = a.to_pt(v);
        if (vertical_axis)
            line(cr, edge, p, edge + nx * length, p);
        else
            line(cr, p, edge, p, edge + ny * length);
    };
    for (const Tick& t : a.ticks.major) mark(t.value, kTickLength);
    for (double v : a.ticks.minor) mark(v, kTickLength * kMinorTick);
}

struct Placement {
    double x, y;
    HAlign h;
    VAlign v;  // top or bottom
};

Frame label_box(cairo_t* cr, const std::string& label, const Placement& p) {
    const TextExtent t = measure_text(cr, label, kNoteFont);
    const double left = p.h == HAlign::left ? p.x : p.h == HAlign::centre ? p.x - t.width / 2 : p.x - t.width;
    return {left, p.v == VAlign::top ? p.y : p.y - t.height(), t.width, t.height()};
}

bool inside(const Frame& a, const Frame& outer) {
    return a.left >= outer.left && a.top >= outer.top && right_of(a) <= right_of(outer) &&
           bottom_of(a) <= bottom_of(outer);
}

bool overlap(const Frame& a, const Frame& b) {
    return a.left < right_of(b) && b.left < right_of(a) && a.top < bottom_of(b) && b.top < bottom_of(a);
}

// A reference-line label at the first candidate inside the frame and clear of the legend; failing
// that, the first inside the frame; failing that, the first.
void place_label(cairo_t* cr, const std::string& label, const std::vector<Placement>& candidates, const Frame& frame,
                 const std::optional<Frame>& legend) {
    if (label.empty()) return;
    const Placement* chosen = nullptr;
    for (const Placement& p : candidates) {
        const Frame box = label_box(cr, label, p);
        if (!inside(box, frame)) continue;
        if (!legend || !overlap(box, *legend)) {
            chosen = &p;
            break;
        }
        if (!chosen) chosen = &p;
    }
    if (!chosen) chosen = &candidates.front();
    set_colour(cr, kReferenceText);
    draw_text(cr, label, kNoteFont, chosen->x, chosen->y, chosen->h, chosen->v);
}

}  // namespace

void draw_bands(cairo_t* cr, const Panel& panel, const PlotLayout& l) {
    if (panel.vbands.empty()) return;
    const Frame& f = l.frame;
    cairo_save(cr);
    clip_to(cr, f);
    for (const VBand& b : panel.vbands) {
        const double lo = std::max(b.x0, l.x.lo), hi = std::min(b.x1, l.x.hi);
        if (!(hi > lo)) continue;
        const double x0 = l.x.to_pt(lo), x1 = l.x.to_pt(hi);
        cairo_set_source_rgb(cr, 0.93, 0.93, 0.96);
        cairo_rectangle(cr, std::min(x0, x1), f.top, std::abs(x1 - x0), f.height);
        cairo_fill(cr);
        set_colour(cr, kReferenceText);
        draw_text(cr, b.label, kNoteFont, std::min(x0, x1) + kReferenceGap, f.top + kReferenceInset, HAlign::left,
                  VAlign::top);
    }
    cairo_restore(cr);
}

void draw_grid(cairo_t* cr, const PlotLayout& l) {
    cairo_save(cr);
    clip_to(cr, l.frame);
    set_colour(cr, kGrid);
    cairo_set_line_width(cr, kGridWidth);
    for (const Tick& t : l.x.ticks.major)
        line(cr, l.x.to_pt(t.value), l.frame.top, l.x.to_pt(t.value), bottom_of(l.frame));
    for (const Tick& t : l.y.ticks.major)
        line(cr, l.frame.left, l.y.to_pt(t.value), right_of(l.frame), l.y.to_pt(t.value));
    cairo_restore(cr);
}

void draw_reference_lines(cairo_t* cr, const Panel& panel, const PlotLayout& l, const std::optional<Frame>& legend) {
    const Frame& f = l.frame;
    cairo_save(cr);
    clip_to(cr, f);
    cairo_set_line_width(cr, kReferenceWidth);
    const auto dashed_line = [cr](double x0, double y0, double x1, double y1) {
        set_colour(cr, kReference);
        cairo_set_dash(cr, kReferenceDash, 2, 0);
        line(cr, x0, y0, x1, y1);
        cairo_set_dash(cr, nullptr, 0, 0);
    };
    const double right = right_of(f) - kReferenceInset, left = f.left + kReferenceInset;
    for (const HLine& h : panel.hlines) {
        if (!l.y.plottable(h.y)) continue;
        const double y = l.y.to_pt(h.y);
        dashed_line(f.left, y, right_of(f), y);
        place_label(cr, h.label,
                    {{right, y - kReferenceGap, HAlign::right, VAlign::bottom},
                     {left, y - kReferenceGap, HAlign::left, VAlign::bottom},
                     {right, y + kReferenceGap, HAlign::right, VAlign::top},
                     {left, y + kReferenceGap, HAlign::left, VAlign::top}},
                    f, legend);
    }
    const double top = f.top + kReferenceInset, bottom = bottom_of(f) - kReferenceInset;
    for (const VLine& v : panel.vlines) {
        if (!l.x.plottable(v.x)) continue;
        const double x = l.x.to_pt(v.x);
        dashed_line(x, f.top, x, bottom_of(f));
        place_label(cr, v.label,
                    {{x + kReferenceGap, top, HAlign::left, VAlign::top},
                     {x - kReferenceGap, top, HAlign::right, VAlign::top},
                     {x + kReferenceGap, bottom, HAlign::left, VAlign::bottom},
                     {x - kReferenceGap, bottom, HAlign::right, VAlign::bottom}},
                    f, legend);
    }
    cairo_restore(cr);
}

void draw_frame_and_ticks(cairo_t* cr, const PlotLayout& l, bool ticks_on_all_sides) {
    const Frame& f = l.frame;
    set_colour(cr, kFrame);
    cairo_set_line_width(cr, kFrameWidth);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);  // closed corners
    cairo_rectangle(cr, f.left, f.top, f.width, f.height);
    cairo_stroke(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    ticks_along(cr, l.x, false, bottom_of(f), 0, 1);
    ticks_along(cr, l.y, true, f.left, -1, 0);
    if (ticks_on_all_sides) {
        ticks_along(cr, l.x, false, f.top, 0, -1);
        ticks_along(cr, l.y, true, right_of(f), 1, 0);
    }

    // Labels; one that would touch its predecessor (crowded map cells) is left out.
    set_colour(cr, kText);
    double last_right = -INFINITY;
    for (const Tick& t : l.x.ticks.major) {
        const double x = l.x.to_pt(t.value);
        const double half = measure_text(cr, t.label, kTickFont).width / 2;
        if (x - half < last_right + kLabelSpacing) continue;
        draw_text(cr, t.label, kTickFont, x, bottom_of(f) + kTickLength + kTickGap, HAlign::centre, VAlign::top);
        last_right = x + half;
    }
    double last_top = INFINITY;
    for (const Tick& t : l.y.ticks.major) {  // ascending values: upwards on the page
        const double y = l.y.to_pt(t.value);
        const double half = measure_text(cr, t.label, kTickFont).height() / 2;
        if (y + half > last_top - kLabelSpacing / 2) continue;
        draw_text(cr, t.label, kTickFont, f.left - kTickLength - kTickGap, y, HAlign::right, VAlign::middle);
        last_top = y - half;
    }
}

void draw_axis_labels(cairo_t* cr, const std::string& xlabel, const std::string& ylabel, const std::string& title,
                      const PlotLayout& l) {
    const Frame& f = l.frame;
    set_colour(cr, kText);
    if (!xlabel.empty())
        draw_text(cr, xlabel, kLabelFont, f.left + f.width / 2, l.xlabel_top, HAlign::centre, VAlign::top);
    if (!ylabel.empty()) {
        cairo_save(cr);
        cairo_translate(cr, l.ylabel_baseline_x, f.top + f.height / 2);
        cairo_rotate(cr, -std::numbers::pi / 2);  // reads upwards
        draw_text(cr, ylabel, kLabelFont, 0, 0, HAlign::centre, VAlign::baseline);
        cairo_restore(cr);
    }
    if (!title.empty()) draw_text(cr, title, kTitleFont, f.left, l.title_top, HAlign::left, VAlign::top);
}

}  // namespace opendraw::plot
