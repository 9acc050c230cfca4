#include "app/movie_panels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "app/quantity_axis.hpp"
#include "plot/plot.hpp"
#include "scene/enum_names.hpp"

namespace opendraw {

namespace {

std::string column_name(PanelQuantity q) { return std::string(name_of(kPanelQuantityNames, q)); }

// "E x0.85", or for the draw and the speed the value itself ("draw 3.5 %").
std::string perturbation_label(const Perturbation& p, const Scene& scene) {
    char text[64];
    switch (p.quantity) {
        case PerturbedQuantity::draw:
            std::snprintf(text, sizeof text, "draw %.3g %%", 100 * p.factor * scene.machine.draw);
            return text;
        case PerturbedQuantity::machine_speed:
            std::snprintf(text, sizeof text, "v2 %.4g m/min", 60 * p.factor * scene.machine.speed_m_per_s);
            return text;
        default: break;
    }
    const char* name = p.quantity == PerturbedQuantity::youngs_modulus ? "E"
                       : p.quantity == PerturbedQuantity::grammage     ? "grammage"
                       : p.quantity == PerturbedQuantity::viscosity    ? "ν"
                                                                        : "adhesion";
    std::snprintf(text, sizeof text, "%s x%.3g", name, p.factor);
    return text;
}

}  // namespace

SampleRow SampleRow::of(const Snapshot& s) {
    return {s.t_s, s.eps_T, s.eps_max, s.phi1_deg, s.takeoff_deg, s.web_length_m, static_cast<double>(s.nodes)};
}

double SampleRow::value(PanelQuantity q) const {
    switch (q) {
        case PanelQuantity::eps_T: return eps_T;
        case PanelQuantity::eps_max: return eps_max;
        case PanelQuantity::phi1_deg: return phi1_deg;
        case PanelQuantity::takeoff_deg: return takeoff_deg;
        case PanelQuantity::web_length_m: return web_length_m;
        case PanelQuantity::nodes: return nodes;
    }
    return 0;
}

Image movie_panels(const Scene& scene, const std::vector<SampleRow>& rows, std::size_t count, double t_s, int width_px,
                   int height_px) {
    const MovieLayout& layout = scene.outputs.movie.layout;
    // Text at the report figures' sizes on a 360 pt tall column, scaled to the frame.
    const double scale = height_px / 360.0;
    plot::Figure fig;
    fig.width_pt = width_px / scale;
    fig.height_pt = height_px / scale;
    fig.panel_height_pt = *fig.height_pt / static_cast<double>(layout.panels.size());
    count = std::min(count, rows.size());
    const double t0 = scene.outputs.movie.start_s, t1 = std::max(scene.time.end_s, t0 + 1e-9);
    // About two points per pixel column of the panel.
    const std::size_t stride = std::max<std::size_t>(1, count / static_cast<std::size_t>(2 * width_px));
    for (std::size_t i = 0; i < layout.panels.size(); ++i) {
        const PanelQuantity q = layout.panels[i];
        const Axis axis = axis_of(column_name(q));
        plot::Panel p;
        p.ylabel = axis.label;
        if (i + 1 == layout.panels.size()) p.xlabel = "time t (s)";
        p.xrange = std::pair{t0, t1};
        p.legend = plot::Panel::LegendPos::none;
        plot::Series s;
        s.line_width_pt = 1.2;
        for (std::size_t k = 0; k < count; k += stride) s.x.push_back(rows[k].t_s), s.y.push_back(rows[k].value(q) * axis.scale);
        if (count > 0 && (count - 1) % stride != 0)
            s.x.push_back(rows[count - 1].t_s), s.y.push_back(rows[count - 1].value(q) * axis.scale);
        if (s.x.empty()) s.x = {t0}, s.y = {std::numeric_limits<double>::quiet_NaN()};
        p.series.push_back(std::move(s));
        if (q == PanelQuantity::eps_T || q == PanelQuantity::eps_max) {
            p.hlines.push_back({scene.web.break_strain * axis.scale, "break strain"});
            p.hlines.push_back({scene.machine.draw * axis.scale, "draw"});
        }
        for (const Perturbation& pert : scene.perturbations) {
            const double end = pert.start_s + pert.duration_s + (pert.shape == RampShape::step ? 0.0 : pert.ramp_s);
            p.vbands.push_back({pert.start_s, std::isfinite(end) ? end : t1, perturbation_label(pert, scene)});
        }
        p.vlines.push_back({t_s, ""});  // the cursor
        fig.panels.push_back(std::move(p));
    }
    return figure_image_sized(fig, scale, width_px, height_px);
}

Image figure_image_sized(const plot::Figure& fig, double scale, int width_px, int height_px) {
    Image img = plot::render_figure_image(fig, scale);
    if (img.width == width_px && img.height == height_px) return img;
    // Rounding of the pt sizes: crop or pad (white) to the exact size.
    Image out(width_px, height_px);
    std::fill(out.rgb.begin(), out.rgb.end(), std::uint8_t{255});
    for (int y = 0; y < std::min(height_px, img.height); ++y)
        std::memcpy(out.pixel(0, y), img.pixel(0, y), 3 * static_cast<std::size_t>(std::min(width_px, img.width)));
    return out;
}

Image side_by_side(const Image& left, const Image& right) {
    Image out(left.width + right.width, left.height);
    for (int y = 0; y < left.height; ++y) {
        std::memcpy(out.pixel(0, y), left.pixel(0, y), 3 * static_cast<std::size_t>(left.width));
        std::memcpy(out.pixel(left.width, y), right.pixel(0, y), 3 * static_cast<std::size_t>(right.width));
    }
    return out;
}

}  // namespace opendraw
