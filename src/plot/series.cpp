#include <cmath>
#include <numbers>

#include "plot/draw.hpp"
#include "plot/style.hpp"

namespace opendraw::plot {

namespace {

constexpr double kHollowEdge = 1.0;  // outline width of open markers and of crosses

bool plottable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// The staircase of one run: flat at each y between the midpoints to its neighbours, the outer half
// steps mirrored (midpoints in log space on a log x axis).
std::vector<Point> staircase(const std::vector<Point>& run, bool log_x) {
    if (run.size() < 2) return run;
    const auto f = [log_x](double v) { return log_x ? std::log10(v) : v; };
    const auto f_inv = [log_x](double u) { return log_x ? std::pow(10.0, u) : u; };
    const std::size_t n = run.size();
    std::vector<double> edges{f_inv(f(run[0].x) - (f(run[1].x) - f(run[0].x)) / 2)};
    for (std::size_t i = 1; i < n; ++i) edges.push_back(f_inv((f(run[i - 1].x) + f(run[i].x)) / 2));
    edges.push_back(f_inv(f(run[n - 1].x) + (f(run[n - 1].x) - f(run[n - 2].x)) / 2));
    std::vector<Point> out;
    for (std::size_t i = 0; i < n; ++i) {
        out.push_back({edges[i], run[i].y});
        out.push_back({edges[i + 1], run[i].y});
    }
    return out;
}

}  // namespace

std::vector<std::vector<Point>> series_paths(const Series& s, bool log_x, bool log_y) {
    std::vector<std::vector<Point>> runs(1);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (plottable(s.x[i], log_x) && plottable(s.y[i], log_y))
            runs.back().push_back({s.x[i], s.y[i]});
        else if (!runs.back().empty())
            runs.emplace_back();
    }
    if (runs.back().empty()) runs.pop_back();
    if (s.style == Style::steps)
        for (auto& run : runs) run = staircase(run, log_x);
    return runs;
}

std::vector<Rgb> series_colours(const Panel& panel) {
    std::vector<Rgb> colours;
    int next = 0;
    for (const Series& s : panel.series) colours.push_back(palette(s.colour >= 0 ? s.colour : next++));
    return colours;
}

bool has_line(Style style) { return style != Style::markers; }
bool has_markers(Style style) { return style == Style::markers || style == Style::line_markers; }

void set_line_style(cairo_t* cr, const Series& s) {
    cairo_set_line_width(cr, s.line_width_pt);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    if (s.style == Style::dashed) {
        // matplotlib's "--": dashes 3.7 and gaps 1.6 line widths long.
        const double dashes[] = {3.7 * s.line_width_pt, 1.6 * s.line_width_pt};
        cairo_set_dash(cr, dashes, 2, 0);
    } else {
        cairo_set_dash(cr, nullptr, 0, 0);
    }
}

void draw_marker(cairo_t* cr, const Series& s, double x, double y) {
    const double r = s.marker_size_pt / 2;
    cairo_new_path(cr);
    switch (s.marker) {
        case Marker::square: cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r); break;
        case Marker::circle: cairo_arc(cr, x, y, r, 0, 2 * std::numbers::pi); break;
        case Marker::triangle: {
            // Equilateral, pointing up, with its centroid on the point and the same area as the square.
            const double side = 2 * r * 1.52;
            const double h = side * std::sqrt(3.0) / 2;
            cairo_move_to(cr, x, y - 2 * h / 3);
            cairo_line_to(cr, x + side / 2, y + h / 3);
            cairo_line_to(cr, x - side / 2, y + h / 3);
            cairo_close_path(cr);
            break;
        }
        case Marker::cross:
            cairo_move_to(cr, x - r, y - r);
            cairo_line_to(cr, x + r, y + r);
            cairo_move_to(cr, x - r, y + r);
            cairo_line_to(cr, x + r, y - r);
            break;
    }
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_line_width(cr, kHollowEdge);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
    if (s.hollow_markers || s.marker == Marker::cross)
        cairo_stroke(cr);
    else
        cairo_fill(cr);
}

void draw_series(cairo_t* cr, const Series& s, Rgb colour, const PlotLayout& l) {
    const auto paths = series_paths(s, l.x.log, l.y.log);
    cairo_save(cr);
    cairo_rectangle(cr, l.frame.left, l.frame.top, l.frame.width, l.frame.height);
    cairo_clip(cr);
    if (!s.fill_to.empty()) {
        // The band: along y forwards, back along fill_to, over the points where both are drawable.
        cairo_new_path(cr);
        bool open = false;
        std::vector<std::size_t> kept;
        for (std::size_t i = 0; i < s.x.size(); ++i)
            if (plottable(s.x[i], l.x.log) && plottable(s.y[i], l.y.log) && plottable(s.fill_to[i], l.y.log)) kept.push_back(i);
        for (std::size_t i : kept) {
            if (!open) cairo_move_to(cr, l.x.to_pt(s.x[i]), l.y.to_pt(s.y[i])), open = true;
            else cairo_line_to(cr, l.x.to_pt(s.x[i]), l.y.to_pt(s.y[i]));
        }
        for (auto it = kept.rbegin(); it != kept.rend(); ++it) cairo_line_to(cr, l.x.to_pt(s.x[*it]), l.y.to_pt(s.fill_to[*it]));
        if (open) {
            cairo_close_path(cr);
            cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, 0.25);
            cairo_fill(cr);
        }
    }
    style::set_colour(cr, colour);
    if (has_line(s.style)) {
        set_line_style(cr, s);
        for (const auto& path : paths) {
            if (path.size() < 2) continue;  // an isolated point has no line
            cairo_move_to(cr, l.x.to_pt(path[0].x), l.y.to_pt(path[0].y));
            for (std::size_t i = 1; i < path.size(); ++i) cairo_line_to(cr, l.x.to_pt(path[i].x), l.y.to_pt(path[i].y));
            cairo_stroke(cr);
        }
    }
    if (has_markers(s.style))
        for (const auto& path : paths)
            for (const Point& p : path) draw_marker(cr, s, l.x.to_pt(p.x), l.y.to_pt(p.y));
    cairo_restore(cr);
}

}  // namespace opendraw::plot
