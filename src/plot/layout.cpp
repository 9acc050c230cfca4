#include "plot/layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "plot/draw.hpp"
#include "plot/style.hpp"
#include "plot/text.hpp"

namespace opendraw::plot {

using namespace style;

double Axis::to_pt(double v) const {
    const auto f = [this](double u) { return log ? std::log10(u) : u; };
    return pt_lo + (f(v) - f(lo)) / (f(hi) - f(lo)) * (pt_hi - pt_lo);
}

bool Axis::plottable(double v) const { return std::isfinite(v) && (!log || v > 0); }

namespace {

constexpr int kMaxLabelledCells = 15;  // more cells per map axis get nice ticks instead

struct Extent {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
};

Axis make_axis(const std::optional<std::pair<double, double>>& range, const Extent& data, bool log) {
    Axis a{};
    a.log = log;
    if (range) {
        std::tie(a.lo, a.hi) = *range;
        if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || a.lo >= a.hi || (log && a.lo <= 0))
            throw std::invalid_argument("plot: axis range must be finite with lo < hi (and lo > 0 on a log axis)");
    } else if (data.lo > data.hi) {  // nothing plottable: an empty but labelled axis
        std::tie(a.lo, a.hi) = log ? auto_range(1, 10, true) : auto_range(0, 1, false);
    } else {
        std::tie(a.lo, a.hi) = auto_range(data.lo, data.hi, log);
    }
    a.ticks = log ? log_axis_ticks(a.lo, a.hi) : linear_axis_ticks(a.lo, a.hi);
    return a;
}

void validate(const Panel& p) {
    for (const Series& s : p.series) {
        if (s.x.size() != s.y.size())
            throw std::invalid_argument("plot: series \"" + s.label + "\": x has " + std::to_string(s.x.size()) +
                                        " values, y has " + std::to_string(s.y.size()));
        if (!s.fill_to.empty() && s.fill_to.size() != s.y.size())
            throw std::invalid_argument("plot: series \"" + s.label + "\": fill_to has " +
                                        std::to_string(s.fill_to.size()) + " values, y has " + std::to_string(s.y.size()));
    }
}

void validate_centres(const std::vector<double>& c, bool log, const char* name) {
    if (c.empty()) throw std::invalid_argument(std::string("plot: map ") + name + " is empty");
    for (std::size_t i = 0; i < c.size(); ++i)
        if (!std::isfinite(c[i]) || (i > 0 && c[i] <= c[i - 1]) || (log && c[i] <= 0))
            throw std::invalid_argument(std::string("plot: map ") + name +
                                        " must be finite, strictly ascending (and positive on a log axis)");
}

void validate(const Map& m) {
    validate_centres(m.x, m.log_x, "x");
    validate_centres(m.y, m.log_y, "y");
    const std::size_t n = m.x.size() * m.y.size();
    if (m.cell.size() != n)
        throw std::invalid_argument("plot: map has " + std::to_string(m.cell.size()) +
                                    " cells, expected x.size()*y.size() = " + std::to_string(n));
    for (int c : m.cell)
        if (c < -1 || c >= static_cast<int>(m.categories.size()))
            throw std::invalid_argument("plot: map cell category " + std::to_string(c) + " out of range");
    if (!m.annotations.empty() && m.annotations.size() != n)
        throw std::invalid_argument("plot: map annotations must be empty or one per cell");
}

Extent x_extent(const Panel& p) {
    Extent e;
    for (const Series& s : p.series)
        for (const auto& path : series_paths(s, p.log_x, p.log_y))
            for (const Point& q : path) e.add(q.x);
    for (const VLine& v : p.vlines)
        if (std::isfinite(v.x) && (!p.log_x || v.x > 0)) e.add(v.x);
    return e;
}

Extent y_extent(const Panel& p) {
    Extent e;
    for (const Series& s : p.series) {
        for (const auto& path : series_paths(s, p.log_x, p.log_y))
            for (const Point& q : path) e.add(q.y);
        for (double v : s.fill_to)
            if (std::isfinite(v) && (!p.log_y || v > 0)) e.add(v);
    }
    for (const HLine& h : p.hlines)
        if (std::isfinite(h.y) && (!p.log_y || h.y > 0)) e.add(h.y);
    return e;
}

// Cell boundaries: midpoints between centres (in log space on a log axis), the outer ones mirrored.
std::vector<double> cell_edges(const std::vector<double>& centres, bool log) {
    std::vector<double> c = centres;
    if (log)
        for (double& v : c) v = std::log10(v);
    std::vector<double> e;
    if (c.size() == 1) {
        e = {c[0] - 0.5, c[0] + 0.5};
    } else {
        e.push_back(c[0] - (c[1] - c[0]) / 2);
        for (std::size_t i = 1; i < c.size(); ++i) e.push_back((c[i - 1] + c[i]) / 2);
        e.push_back(c.back() + (c.back() - c[c.size() - 2]) / 2);
    }
    if (log)
        for (double& v : e) v = std::pow(10.0, v);
    return e;
}

// The shortest text that reads back as v (grid values are usually round), else 4 digits; fixed
// notation unless v is tiny or huge.
std::string centre_label(double v) {
    const bool scientific = v != 0 && (std::abs(v) >= 1e6 || std::abs(v) < 1e-4);
    char buf[32];
    for (int digits = 0; digits <= 6; ++digits) {
        std::snprintf(buf, sizeof buf, scientific ? "%.*e" : "%.*f", digits, v);
        if (std::abs(std::strtod(buf, nullptr) - v) <= 1e-9 * std::abs(v)) return buf;
    }
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

Axis map_axis(const std::vector<double>& centres, const std::vector<double>& edges, bool log) {
    Axis a{};
    a.lo = edges.front();
    a.hi = edges.back();
    a.log = log;
    if (centres.size() > kMaxLabelledCells) {
        a.ticks = log ? log_axis_ticks(a.lo, a.hi) : linear_axis_ticks(a.lo, a.hi);
    } else {
        for (double c : centres) a.ticks.major.push_back({c, centre_label(c)});
    }
    return a;
}

// What the text around one plot needs, in pt.
struct TextNeeds {
    double ytick_width = 0;
    double ylabel_ascent = 0, ylabel_descent = 0;
    double xtick_height = 0;
    double xlabel_height = 0;
    double title_height = 0;
};

TextNeeds measure_needs(cairo_t* cr, const Axis& x, const Axis& y, const std::string& xlabel, const std::string& ylabel,
                        const std::string& title) {
    TextNeeds n;
    for (const Tick& t : y.ticks.major)
        n.ytick_width = std::max(n.ytick_width, measure_text(cr, t.label, kTickFont).width);
    n.xtick_height = measure_text(cr, "0", kTickFont).height();
    for (const Tick& t : x.ticks.major)
        n.xtick_height = std::max(n.xtick_height, measure_text(cr, t.label, kTickFont).height());
    if (!ylabel.empty()) {
        const TextExtent e = measure_text(cr, ylabel, kLabelFont);
        n.ylabel_ascent = e.ascent;
        n.ylabel_descent = e.descent;
    }
    if (!xlabel.empty()) n.xlabel_height = measure_text(cr, xlabel, kLabelFont).height();
    if (!title.empty()) n.title_height = measure_text(cr, title, kTitleFont).height();
    return n;
}

// How far the last x tick label reaches right of the frame's right edge (frame from left to right).
double x_label_overhang(cairo_t* cr, Axis x, double left, double right) {
    if (x.ticks.major.empty()) return 0;
    x.pt_lo = left;
    x.pt_hi = right;
    const Tick& last = x.ticks.major.back();
    return x.to_pt(last.value) + measure_text(cr, last.label, kTickFont).width / 2 - right;
}

struct LeftEdge {
    double frame;              // the frames' left edge
    double ylabel_baseline_x;  // shared, so that stacked y labels line up too
};

LeftEdge left_edge(const std::vector<TextNeeds>& needs) {
    double ascent = 0, descent = 0, ytick = 0;
    for (const TextNeeds& n : needs) {
        ascent = std::max(ascent, n.ylabel_ascent);
        descent = std::max(descent, n.ylabel_descent);
        ytick = std::max(ytick, n.ytick_width);
    }
    const double ylabel = ascent + descent > 0 ? ascent + descent + kLabelGap : 0;
    return {kMargin + ylabel + ytick + kTickGap + kTickLength, kMargin + ascent};
}

// Frames one plot in the slot [slot_top, slot_top + slot_height) between left and right.
PlotLayout place(Axis x, Axis y, const TextNeeds& n, LeftEdge left, double right, double slot_top, double slot_height) {
    const double top = kMargin + (n.title_height > 0 ? n.title_height + kLabelGap : kTickFont.size_pt / 2);
    const double below_frame = kTickLength + kTickGap + n.xtick_height;
    const double bottom = below_frame + (n.xlabel_height > 0 ? kLabelGap + n.xlabel_height : 0) + kMargin;
    PlotLayout l{};
    l.frame = {left.frame, slot_top + top, right - left.frame, slot_height - top - bottom};
    if (l.frame.width < 20 || l.frame.height < 20)
        throw std::invalid_argument("plot: figure too small for its labels (width_pt / panel_height_pt)");
    x.pt_lo = left.frame;
    x.pt_hi = right;
    y.pt_lo = l.frame.top + l.frame.height;
    y.pt_hi = l.frame.top;
    l.x = std::move(x);
    l.y = std::move(y);
    l.ylabel_baseline_x = left.ylabel_baseline_x;
    l.xlabel_top = l.frame.top + l.frame.height + below_frame + kLabelGap;
    l.title_top = slot_top + kMargin;
    return l;
}

std::vector<Category> map_legend(const Map& m) {
    std::vector<Category> legend = m.categories;
    if (std::find(m.cell.begin(), m.cell.end(), -1) != m.cell.end()) legend.push_back({"no data", kNoData});
    return legend;
}

}  // namespace

FigureLayout layout_figure(cairo_t* cr, const Figure& fig) {
    if (!(fig.width_pt > 0) || !(fig.panel_height_pt > 0) || !std::isfinite(fig.width_pt) ||
        !std::isfinite(fig.panel_height_pt) ||
        (fig.height_pt && !(*fig.height_pt > 0 && std::isfinite(*fig.height_pt))))
        throw std::invalid_argument("plot: figure sizes must be positive and finite");
    if (fig.panels.empty() && !fig.map) throw std::invalid_argument("plot: the figure has neither panels nor a map");

    FigureLayout out{};
    out.width = fig.width_pt;
    const double pitch = kCaptionLeading * kCaptionFont.size_pt;
    if (!fig.caption.empty()) out.caption_lines = wrap_text(cr, fig.caption, kCaptionFont, fig.width_pt - 2 * kMargin);
    const double caption_gap = kCaptionGap - kMargin;  // the last slot's bottom margin gives the rest
    const double caption_height =
        out.caption_lines.empty() ? 0 : caption_gap + out.caption_lines.size() * pitch + kMargin / 2;
    const int slots = fig.map ? 1 : static_cast<int>(fig.panels.size());
    const double slot_height = fig.height_pt ? (*fig.height_pt - caption_height) / slots : fig.panel_height_pt;
    out.height = fig.height_pt ? *fig.height_pt : slots * slot_height + caption_height;
    out.caption_top = slots * slot_height + caption_gap;

    if (fig.map) {
        const Map& m = *fig.map;
        validate(m);
        MapLayout ml{};
        ml.x_edges = cell_edges(m.x, m.log_x);
        ml.y_edges = cell_edges(m.y, m.log_y);
        Axis x = map_axis(m.x, ml.x_edges, m.log_x), y = map_axis(m.y, ml.y_edges, m.log_y);
        const TextNeeds n = measure_needs(cr, x, y, m.xlabel, m.ylabel, m.title);
        ml.legend = map_legend(m);
        double legend_width = 0;
        for (const Category& c : ml.legend)
            legend_width = std::max(legend_width, measure_text(cr, c.label, kLegendFont).width);
        legend_width += kSwatch + kSwatchGap;
        const LeftEdge left = left_edge({n});
        const double right = fig.width_pt - kMargin - legend_width - kMapLegendGap;
        ml.plot = place(std::move(x), std::move(y), n, left, right, 0, slot_height);
        ml.legend_left = right + kMapLegendGap;
        ml.legend_top = ml.plot.frame.top;
        out.map = std::move(ml);
        return out;
    }

    std::vector<Axis> xs, ys;
    std::vector<TextNeeds> needs;
    for (const Panel& p : fig.panels) {
        validate(p);
        xs.push_back(make_axis(p.xrange, x_extent(p), p.log_x));
        ys.push_back(make_axis(p.yrange, y_extent(p), p.log_y));
        needs.push_back(measure_needs(cr, xs.back(), ys.back(), p.xlabel, p.ylabel, p.title));
    }
    // One left and right edge for all panels, so that stacked frames line up.
    const LeftEdge left = left_edge(needs);
    const double right_without_overhang = fig.width_pt - kMargin - kTickLength;
    double overhang = 0;
    for (const Axis& x : xs) overhang = std::max(overhang, x_label_overhang(cr, x, left.frame, right_without_overhang));
    const double right = fig.width_pt - kMargin - std::max(kTickLength, overhang);
    for (std::size_t i = 0; i < fig.panels.size(); ++i)
        out.panels.push_back(place(std::move(xs[i]), std::move(ys[i]), needs[i], left, right,
                                   static_cast<double>(i) * slot_height, slot_height));
    return out;
}

}  // namespace opendraw::plot
