#include "app/sweep_figures.hpp"

#include "app/quantity_axis.hpp"
#include "app/running_mean.hpp"

#include "model/continuum_law.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>

#include <Eigen/Dense>

#include "app/sweep.hpp"
#include "plot/plot.hpp"
#include "scene/loader.hpp"

namespace opendraw {

namespace fs = std::filesystem;

namespace {


std::string fmt(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

// "25,500": thousands separated, as the paper prints E*.
std::string thousands(double v) {
    std::string digits = fmt("%.0f", v);
    for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) digits.insert(i, ",");
    return digits;
}

bool swept(const Sweep& sweep, const std::string& key) {
    return std::find(sweep.keys.begin(), sweep.keys.end(), key) != sweep.keys.end();
}

// The caption's closing sentences: which runs are drawn, and the material they share.
std::string context(const Sweep& sweep, const Scene& scene, std::size_t runs_drawn) {
    std::string out;
    if (runs_drawn > 1) {
        out += std::to_string(runs_drawn) + (sweep.members > 1 ? " cases" : " runs");
        if (runs_drawn <= 8) {
            out += ": ";
            // One label per case (an ensemble's members share their case's).
            std::size_t listed = 0;
            for (std::size_t i = 0; i < sweep.runs.size() && listed < runs_drawn; ++i)
                if (i == 0 || sweep.runs[i].cell != sweep.runs[i - 1].cell) out += (listed++ ? "; " : "") + sweep.runs[i].label;
        } else {
            out += " over ";
            for (std::size_t i = 0; i < sweep.keys.size(); ++i) out += (i ? " × " : "") + axis_of(sweep.keys[i]).label;
        }
        out += ". ";
    }
    const WebMaterial& w = scene.web;
    if (!swept(sweep, "web.youngs_modulus_Pa"))
        out += "Material: E = " + fmt("%.1f", w.youngs_modulus_Pa / 1e7) + "×10^{7} Pa (E* = E/ρ = " +
               thousands(w.youngs_modulus_Pa / w.density_kg_per_m3) + " N m/kg)" +
               (scene.calibration.empty() ? "" : ", calibration \"" + scene.calibration + "\"") + "; ";
    out += "ν = " + fmt("%g", w.viscosity_m2_per_s) + " m^{2}/s, ρ = " + fmt("%g", w.density_kg_per_m3) +
           " kg/m^{3}, T = " + fmt("%g", w.thickness_m * 1e6) + " µm";
    if (!swept(sweep, "numerics.nodes")) out += ", N = " + std::to_string(scene.numerics.nodes);
    if (!swept(sweep, "machine.speed_m_per_min")) out += ", v_{2} = " + fmt("%g", scene.machine.speed_m_per_s * 60) + " m/min";
    if (!swept(sweep, "machine.draw")) out += ", draw " + fmt("%g", scene.machine.draw * 100) + " %";
    out += ". ";
    const Ensemble& e = scene.ensemble;
    if (sweep.members > 1) {
        out += "Ensemble of " + std::to_string(sweep.members) + " members per case (seed " + std::to_string(e.seed) + ")";
        if (e.formation.active()) {
            std::string q;
            for (const auto& [on, name] : {std::pair{e.formation.grammage, "grammage"}, std::pair{e.formation.youngs_modulus, "E"},
                                           std::pair{e.formation.roll1_adhesion, "roll-1 adhesion"}})
                if (on) q += (q.empty() ? "" : ", ") + std::string(name);
            out += ": formation noise of " + q + ", CV " + fmt("%g", e.formation.cv * 100) + " %, correlation length " +
                   fmt("%g", e.formation.correlation_length_m) + " m";
        }
        if (e.initial_jitter > 0)
            out += std::string(e.formation.active() ? "; " : ": ") + "initial positions jittered by " +
                   fmt("%g", e.initial_jitter) + " (a sensitivity probe, not physical)";
        out += ". ";
    }
    if (scene.verdict.startup_s > 0) out += "The break test starts at t = " + fmt("%g", scene.verdict.startup_s) + " s (start-up excluded). ";
    return out + (sweep.source_file.ends_with(".sweep.yaml") ? "Sweep " : "Scene ") + sweep.source_file + ".";
}

std::string caption(const SweepPlot& p, const Sweep& sweep, const Scene& scene, std::size_t runs_drawn) {
    return (p.caption.empty() ? "" : p.caption + " ") + context(sweep, scene, runs_drawn);
}

// At most ~2 points per output column: the min and max of each bucket, so that peaks survive.
void decimate(std::vector<double>& x, std::vector<double>& y, std::size_t buckets = 2000) {
    if (x.size() <= 2 * buckets) return;
    std::vector<double> xo, yo;
    const std::size_t per = (x.size() + buckets - 1) / buckets;
    for (std::size_t b = 0; b < x.size(); b += per) {
        const std::size_t e = std::min(x.size(), b + per);
        const auto [lo, hi] = std::minmax_element(y.begin() + b, y.begin() + e);
        for (auto it : {std::min(lo, hi), std::max(lo, hi)}) xo.push_back(x[it - y.begin()]), yo.push_back(*it);
    }
    x.swap(xo), y.swap(yo);
}

std::vector<double> column(const Table& t, const std::string& name, double scale = 1) {
    std::vector<double> out;
    for (std::size_t r = 0; r < t.rows.size(); ++r) out.push_back(t.number(r, name).value_or(NAN) * scale);
    return out;
}

// The legend goes into the corner of the panel where the fewest data points lie (a box of about
// 40 % x 35 % of the data range, roughly what a legend of a few entries covers).
plot::Panel::LegendPos emptiest_corner(const plot::Panel& panel) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const plot::Series& s : panel.series)
        for (std::size_t i = 0; i < s.x.size(); ++i)
            if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
                x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]), y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    using P = plot::Panel::LegendPos;
    if (x0 >= x1 || y0 >= y1) return P::top_right;
    const P corners[] = {P::top_left, P::top_right, P::bottom_left, P::bottom_right};
    P best = P::top_left;
    long fewest = -1;
    for (P c : corners) {
        const bool left = c == P::top_left || c == P::bottom_left, top = c == P::top_left || c == P::top_right;
        const double bx0 = left ? x0 : x1 - 0.4 * (x1 - x0), bx1 = left ? x0 + 0.4 * (x1 - x0) : x1;
        const double by0 = top ? y1 - 0.35 * (y1 - y0) : y0, by1 = top ? y1 : y0 + 0.35 * (y1 - y0);
        long n = 0;
        for (const plot::Series& s : panel.series)
            for (std::size_t i = 0; i < s.x.size(); ++i) n += s.x[i] >= bx0 && s.x[i] <= bx1 && s.y[i] >= by0 && s.y[i] <= by1;
        if (fewest < 0 || n < fewest) fewest = n, best = c;
    }
    return best;
}

std::vector<plot::HLine> strain_lines(const std::string& y, const Scene& scene) {
    if (!y.starts_with("eps")) return {};
    return {{scene.machine.draw * 100, "draw"}, {scene.web.break_strain * 100, "break strain"}};
}

// An ensemble's overlay: per cell the members' median, over their 10-90 % band (bands.csv).
void ensemble_series(const SweepPlot& p, const Sweep& sweep, const fs::path& dir, const Axis& a, plot::Panel& panel) {
    const Table bands = read_table(dir / "bands.csv");
    const std::string& y = p.y.front();
    const std::string base = y == "phi1_deg" ? "phi1_deg" : "eps_T";
    const std::vector<double> cell = column(bands, "cell"), t = column(bands, "t_s");
    const std::vector<double> lo = column(bands, base + "_p10", a.scale), mid = column(bands, base + "_p50", a.scale),
                              hi = column(bands, base + "_p90", a.scale);
    for (int c = 0; c < sweep.cells; ++c) {
        std::vector<double> tc, lc, mc, hc;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (static_cast<int>(cell[i]) == c && t[i] >= p.t_min_s && (p.t_max_s < 0 || t[i] <= p.t_max_s))
                tc.push_back(t[i]), lc.push_back(lo[i]), mc.push_back(mid[i]), hc.push_back(hi[i]);
        if (p.smooth_s > 0) lc = running_mean(tc, lc, p.smooth_s), mc = running_mean(tc, mc, p.smooth_s), hc = running_mean(tc, hc, p.smooth_s);
        const std::string label =
            std::find_if(sweep.runs.begin(), sweep.runs.end(), [&](const SweepRun& r) { return r.cell == c; })->label;
        plot::Series band;
        band.x = tc, band.y = lc, band.fill_to = hc;
        band.colour = c;
        band.line_width_pt = 0;
        plot::Series median;
        median.label = label;
        median.x = tc, median.y = mc;
        median.colour = c;
        median.line_width_pt = 1.2;
        panel.series.push_back(std::move(band));
        panel.series.push_back(std::move(median));
    }
}

plot::Figure overlay(const SweepPlot& p, const Sweep& sweep, const fs::path& dir, const Scene& scene) {
    const Axis a = axis_of(p.y.front());
    plot::Panel panel;
    panel.title = p.title;
    panel.xlabel = "time t (s)";
    panel.ylabel = a.label;
    panel.hlines = strain_lines(p.y.front(), scene);
    panel.legend = plot::Panel::LegendPos::top_left;
    const bool ensemble = sweep.members > 1 && (p.y.front() == "eps_T" || p.y.front() == "phi1_deg");
    if (ensemble) ensemble_series(p, sweep, dir, a, panel);
    for (const SweepRun& run : sweep.runs) {
        if (ensemble) break;
        const Table ts = read_table(sweep_run_dir(sweep, dir, run.index) / "timeseries.csv");
        plot::Series s;
        s.label = run.label;
        s.line_width_pt = 1.2;
        const std::vector<double> t = column(ts, "t_s"), raw = column(ts, p.y.front(), a.scale);
        const std::vector<double> y = p.smooth_s > 0 ? running_mean(t, raw, p.smooth_s) : raw;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] >= p.t_min_s && (p.t_max_s < 0 || t[i] <= p.t_max_s)) s.x.push_back(t[i]), s.y.push_back(y[i]);
        decimate(s.x, s.y);
        panel.series.push_back(std::move(s));
    }
    if (p.t_max_s > 0) panel.xrange = std::pair{p.t_min_s, p.t_max_s};
    panel.legend = emptiest_corner(panel);
    plot::Figure fig;
    fig.panels = {panel};
    fig.caption = caption(p, sweep, scene, ensemble ? sweep.cells : sweep.runs.size());
    if (ensemble)
        fig.caption = "Each curve is the median of " + std::to_string(sweep.members) +
                      " ensemble members, over their 10-90 % band (bands.csv; the members' runs are in runs/). " +
                      (scene.ensemble.stop_at_verdict
                           ? "A curve ends once its members have stopped at their verdicts (" +
                                 std::string(scene.time.stop_at_break ? "break: the largest strain past the break strain; " : "") +
                                 "runaway: φ_{1} below " +
                                 fmt("%g", scene.verdict.runaway_phi1_deg) + "° or a free web longer than " +
                                 fmt("%g", scene.verdict.runaway_web_length_m) +
                                 " m after the inputs' last change; steady: a settled " +
                                 fmt("%g", scene.verdict.settle_window_s) + " s window). "
                           : std::string()) +
                      fig.caption;
    if (p.smooth_s > 0)
        fig.caption = "Curves are centred running means over " + fmt("%g", p.smooth_s * 1e3) +
                      " ms; the raw samples are in each run's timeseries.csv (largest values: eps_T_max in table.csv). " +
                      fig.caption;
    return fig;
}

// Least-squares quadratic through the finite points, evaluated on a fine grid.
plot::Series quadratic_fit(const std::vector<double>& x, const std::vector<double>& y, double x_min) {
    std::vector<double> xs, ys;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (std::isfinite(x[i]) && std::isfinite(y[i]) && x[i] >= x_min) xs.push_back(x[i]), ys.push_back(y[i]);
    plot::Series s;
    s.label = "quadratic fit";
    s.style = plot::Style::dashed;
    s.colour = 7;
    s.line_width_pt = 1;
    if (xs.size() < 3) return s;
    const double x0 = xs.front(), span = std::max(1e-300, xs.back() - x0);
    Eigen::MatrixXd A(xs.size(), 3);
    Eigen::VectorXd b(xs.size());
    for (std::size_t i = 0; i < xs.size(); ++i) {
        const double u = (xs[i] - x0) / span;  // scaled for conditioning
        A.row(i) << 1, u, u * u;
        b(i) = ys[i];
    }
    const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
    for (int k = 0; k <= 100; ++k) {
        const double u = k / 100.0;
        s.x.push_back(x0 + u * span), s.y.push_back(c(0) + c(1) * u + c(2) * u * u);
    }
    return s;
}

plot::Figure versus(const SweepPlot& p, const Sweep& sweep, const Table& table, const Scene& scene) {
    const Axis ax = axis_of(p.x);
    const std::vector<double> x = column(table, p.x, ax.scale);
    // Runs that share the other swept keys' values form one series.
    std::map<std::string, std::vector<std::size_t>> groups;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        std::string rest;
        for (const std::string& k : sweep.keys)
            if (k != p.x) rest += (rest.empty() ? "" : ", ") + k.substr(k.rfind('.') + 1) + " = " + table.rows[r][table.column(k)];
        groups[rest].push_back(r);
    }
    plot::Figure fig;
    const char letters[] = "abcdefgh";
    for (std::size_t i = 0; i < p.y.size(); ++i) {
        const Axis ay = axis_of(p.y[i]);
        const std::vector<double> y = column(table, p.y[i], ay.scale);
        plot::Panel panel;
        panel.title = p.y.size() > 1 ? std::string("(") + letters[i % 8] + ")" + (i == 0 && !p.title.empty() ? " " + p.title : "")
                                     : p.title;
        panel.xlabel = ax.label;
        panel.ylabel = ay.label;
        panel.hlines = strain_lines(p.y[i], scene);
        panel.legend = plot::Panel::LegendPos::top_left;
        for (const auto& [name, rows] : groups) {
            plot::Series s;
            s.label = name;
            s.style = plot::Style::line_markers;
            s.marker = plot::Marker::square;
            for (std::size_t r : rows) s.x.push_back(x[r]), s.y.push_back(y[r]);
            if (std::find(p.fit_quadratic.begin(), p.fit_quadratic.end(), p.y[i]) != p.fit_quadratic.end()) {
                s.style = plot::Style::markers;
                panel.series.push_back(quadratic_fit(s.x, s.y, p.fit_x_min * ax.scale));
            }
            panel.series.push_back(std::move(s));
        }
        panel.legend = emptiest_corner(panel);
        fig.panels.push_back(std::move(panel));
    }
    fig.panel_height_pt = p.y.size() > 1 ? 200 : 260;
    fig.caption = caption(p, sweep, scene, table.rows.size());
    return fig;
}

// The last profile file a run wrote (profile_<t>.csv with the largest t).
fs::path last_profile(const fs::path& run_dir) {
    fs::path best;
    double best_t = -1;
    for (const auto& e : fs::directory_iterator(run_dir)) {
        const std::string f = e.path().filename().string();
        if (!f.starts_with("profile_") || !f.ends_with(".csv")) continue;
        const double t = std::strtod(f.c_str() + 8, nullptr);
        if (t > best_t) best_t = t, best = e.path();
    }
    if (best.empty()) throw std::runtime_error(run_dir.string() + ": no profile_<t>.csv; the scene needs outputs.profiles_at_s");
    return best;
}

plot::Figure profile(const SweepPlot& p, const Sweep& sweep, const fs::path& dir, const std::vector<Scene>& scenes) {
    const struct {
        const char* column;
        const char* label;
        double scale;
    } q = p.quantity == "strain"        ? decltype(q){"strain", "strain ε (%)", 100}
          : p.quantity == "strain_rate" ? decltype(q){"strain_rate_per_s", "strain rate dε/dt (1/s)", 1}
                                        : decltype(q){"curvature_per_m", "curvature κ (1/m)", 1};
    plot::Figure fig;
    const char letters[] = "abcdefgh";
    for (const SweepRun& run : sweep.runs) {
        const Scene& sc = scenes[run.index];
        const Table prof = read_table(last_profile(sweep_run_dir(sweep, dir, run.index)));
        plot::Panel panel;
        panel.title = (sweep.runs.size() > 1 ? std::string("(") + letters[run.index % 8] + ") " : std::string()) + run.label;
        panel.xlabel = "arc length from the release point x (m)";
        panel.ylabel = q.label;
        panel.legend = p.quantity == "strain" ? plot::Panel::LegendPos::bottom_right : plot::Panel::LegendPos::top_right;
        plot::Series model;
        model.label = "particle model, N = " + std::to_string(sc.numerics.nodes) + " (per bond)";
        model.x = column(prof, "s_m");
        model.y = column(prof, q.column, q.scale);
        model.style = sc.numerics.nodes <= 60 ? plot::Style::line_markers : plot::Style::line;
        model.colour = 0;
        model.marker_size_pt = 4;
        // P18 on the profile's own free length (the last bond's far end).
        const std::vector<double> s = model.x;
        const double length = s.empty() ? 0 : s.back() + (s.size() > 1 ? 0.5 * (s.back() - s[s.size() - 2]) : 0);
        const ContinuumLaw continuum = ContinuumLaw::of(sc, length);
        if (p.quantity != "curvature" && length > 0) {
            plot::Series law;
            law.label = "continuum law P18";
            law.colour = 7;
            law.line_width_pt = 1;
            law.marker_size_pt = 4;
            law.hollow_markers = true;
            law.style = sc.numerics.nodes > 60 ? plot::Style::markers : plot::Style::dashed;
            law.marker = plot::Marker::square;
            const int points = sc.numerics.nodes > 60 ? 40 : 200;
            for (int i = 0; i <= points; ++i) {
                const double x = length * i / points;
                law.x.push_back(x);
                law.y.push_back(p.quantity == "strain" ? continuum.strain_percent(x) : continuum.strain_rate_per_s(x));
            }
            panel.series.push_back(std::move(law));
        }
        panel.series.insert(panel.series.begin(), std::move(model));
        fig.panels.push_back(std::move(panel));
    }
    fig.panel_height_pt = sweep.runs.size() > 1 ? 220 : 260;
    fig.caption = caption(p, sweep, scenes.front(), sweep.runs.size());
    return fig;
}

// A map over two swept keys of the rows of `t` (the sweep table, or ensemble.csv): `fill` sets
// each row's category (an index into `categories`) and the text in its cell.
plot::Map grid_map(const SweepPlot& p, const Table& t, std::vector<plot::Category> categories,
                   const std::function<void(std::size_t row, int& category, std::string& text)>& fill) {
    const Axis ax = axis_of(p.x), ay = axis_of(p.y_key);
    const std::vector<double> x = column(t, p.x, ax.scale), y = column(t, p.y_key, ay.scale);
    plot::Map m;
    m.xlabel = ax.label;
    m.ylabel = ay.label;
    m.title = p.title;
    for (double v : x) if (std::find(m.x.begin(), m.x.end(), v) == m.x.end()) m.x.push_back(v);
    for (double v : y) if (std::find(m.y.begin(), m.y.end(), v) == m.y.end()) m.y.push_back(v);
    std::sort(m.x.begin(), m.x.end());
    std::sort(m.y.begin(), m.y.end());
    m.categories = std::move(categories);
    m.cell.assign(m.x.size() * m.y.size(), -1);
    m.annotations.assign(m.cell.size(), "");
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const std::size_t ix = std::find(m.x.begin(), m.x.end(), x[r]) - m.x.begin();
        const std::size_t iy = std::find(m.y.begin(), m.y.end(), y[r]) - m.y.begin();
        fill(r, m.cell[iy * m.x.size() + ix], m.annotations[iy * m.x.size() + ix]);
    }
    return m;
}

// An ensemble's map: per cell P(runaway or break) among its members, coloured by where its 95 %
// Wilson interval lies against 50 % (P22's threshold), the percentage written in the cell.
plot::Figure probability_map(const SweepPlot& p, const Sweep& sweep, const fs::path& dir, const Scene& scene) {
    const Table e = read_table(dir / "ensemble.csv");
    plot::Figure fig;
    fig.map = grid_map(p, e,
                       {{"runnable: P(runaway or break) below 50 %", plot::palette(2)},
                        {"at the threshold: its interval contains 50 %", plot::palette(6)},
                        {"not runnable: above 50 %", plot::palette(1)}},
                       [&](std::size_t r, int& category, std::string& text) {
                           const double pf = e.number(r, "p_runaway_or_break").value_or(NAN);
                           const double lo = e.number(r, "p_low_runaway_or_break").value_or(NAN);
                           const double hi = e.number(r, "p_high_runaway_or_break").value_or(NAN);
                           category = hi < 0.5 ? 0 : lo > 0.5 ? 2 : 1;
                           text = fmt("%.0f", pf * 100) + (lo < 0.5 && hi > 0.5 ? "*" : "");
                       });
    fig.caption = "Cell text: P(runaway or break) in % among the " + std::to_string(sweep.members) +
                  " members of each cell; * marks cells whose 95 % Wilson interval contains 50 % (the intervals are in "
                  "ensemble.csv). " + caption(p, sweep, scene, e.rows.size());
    return fig;
}

plot::Figure status_map(const SweepPlot& p, const Sweep& sweep, const Table& table, const Scene& scene) {
    const std::vector<std::string> statuses = {"steady", "transient", "break", "diverged", "completed"};
    const int status_col = table.column("status");
    plot::Figure fig;
    fig.map = grid_map(p, table,
                       {{"steady", plot::palette(2)}, {"transient", plot::palette(4)},
                        {"break (ε_{max} > break strain)", plot::palette(1)}, {"diverged", {0.1, 0.1, 0.1}},
                        {"completed (too short to tell)", {0.6, 0.6, 0.6}}},
                       [&](std::size_t r, int& category, std::string& text) {
                           const auto it = std::find(statuses.begin(), statuses.end(), table.rows[r][status_col]);
                           category = it == statuses.end() ? -1 : static_cast<int>(it - statuses.begin());
                           if (const auto e = table.number(r, "eps_T_tail_mean")) text = fmt("%.2f", *e * 100);
                       });
    fig.caption = "Cell text: mean ε_{T} (%) over the run's tail (its last tenth). " + caption(p, sweep, scene, table.rows.size());
    return fig;
}

}  // namespace

std::vector<fs::path> draw_sweep_figures(const Sweep& sweep, const fs::path& dir, const Table& table) {
    if (sweep.plots.empty()) return {};
    std::vector<Scene> scenes;
    for (const SweepRun& run : sweep.runs) scenes.push_back(load_scene(sweep.scene_path, run.sets));
    std::vector<fs::path> written;
    for (const SweepPlot& p : sweep.plots) {
        plot::Figure fig;
        switch (p.kind) {
            case SweepPlotKind::movie: continue;  // app/sweep_movie, from the runs' frames
            case SweepPlotKind::overlay: fig = overlay(p, sweep, dir, scenes.front()); break;
            case SweepPlotKind::versus: fig = versus(p, sweep, table, scenes.front()); break;
            case SweepPlotKind::profile: fig = profile(p, sweep, dir, scenes); break;
            case SweepPlotKind::map:
                fig = sweep.members > 1 ? probability_map(p, sweep, dir, scenes.front()) : status_map(p, sweep, table, scenes.front());
                break;
        }
        plot::write_figure(fig, dir / p.name);
        written.push_back(dir / (p.name + ".png"));
    }
    return written;
}

}  // namespace opendraw
