// Work-precision benchmark (issue 4): wall time against error for each integrator and
// tolerance, side by side in one process.
//   (a) a settled web with its node count frozen (no events), 10 ms, N = 40 and N = 160;
//       the library peers (Boost odeint, SUNDIALS CVODE) run here when built with OPENDRAW_PEERS,
//       and each peer point is set against the fastest of our runs at its accuracy or better
//       (with runs at the rtol interpolated to its error);
//   (b) the steady state with release and attach events, 0.1 s from the settled web; with the
//       peers, CVODE with its root finding on the event conditions (odeint locates no events);
//   (c) the Fig 13 transient, 30 s at N = 40 (only with the argument "c": minutes).
// The argument picks scenarios ("ab" by default); "40" in it skips N = 160. "r" runs (b) at
// N = 160 with richardson_euler at steps of 1/8, 1/12 and 1/16 of its stable one (about 10 min),
// between the table's 1/4, which misses the target's accuracy, and 1/16, which meets it, with
// gbs, seulex and rkc at rtol 1e-6 in the same run, for the ratio at equal accuracy. "f" runs it
// at 1e-9 s (about 30 min), where its attach times all lie closer to the reference's than the
// reference's nearest attach to a sample instant (1.9e-8 s). "t" alternates the default and
// richardson_euler at 1/12 of its stable step (the cheapest that meets (b)'s accuracy at N = 160)
// three times, seulex's time the mean of eight runs around each (about 9 min), for the target's
// ratio on a host whose speed drifts.
// Prints markdown tables and writes work_precision_<scenario>.png (error against wall time).
#include <cairo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "frozen_web.hpp"
#include "integrate/dormand_prince_853.hpp"
#include "integrate/gragg_bulirsch_stoer.hpp"
#include "integrate/linear_implicit_extrapolation.hpp"
#include "integrate/richardson_euler.hpp"
#include "integrate/rodas.hpp"
#include "integrate/runge_kutta_chebyshev.hpp"
#ifdef OPENDRAW_HAVE_PEERS
#include "cvode_events.hpp"
#include "peers.hpp"
#endif

using namespace opendraw;
using namespace opendraw::bench;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Row {
    std::string method;
    double tol;  // rtol, or macro step for richardson_euler
    double wall_s;
    long rhs, jac, steps;
    double err_eps, err_phi_deg, err_pos_m;
    std::string note;
    double err_window_eps = -1;  // (c): max over 1 s windows of |mean eps_T - the reference's|
    double err_attach_s = -1;    // (b): max |attach time - the reference's|, attach by attach
};

void print_table(const std::string& title, const std::vector<Row>& rows) {
    const bool windows = std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.err_window_eps >= 0; });
    const bool attaches = std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.err_attach_s >= 0; });
    std::printf("\n### %s\n\n| method | tolerance / step | wall s | RHS | Jacobians | steps | max err eps_T | max err phi1 (deg) | err positions (m) |%s%s\n"
                "| --- | --- | --- | --- | --- | --- | --- | --- | --- |%s%s\n", title.c_str(),
                windows ? " window-mean err eps_T |" : "", attaches ? " max err attach t (s) |" : "",
                windows ? " --- |" : "", attaches ? " --- |" : "");
    // Errors in scientific notation: positions are ~1e-9 m and phi1 ~1e-6 deg at tight tolerances.
    auto error = [](double e) {
        char text[16] = "-";
        if (e >= 0) std::snprintf(text, sizeof text, "%.2e", e);
        return std::string(text);
    };
    for (const Row& r : rows) {
        const std::string extra = (windows ? " " + error(r.err_window_eps) + " |" : "") + (attaches ? " " + error(r.err_attach_s) + " |" : "");
        std::printf("| %s | %.3g | %.3f | %ld | %ld | %ld | %.2e | %s | %s |%s%s\n", r.method.c_str(), r.tol, r.wall_s, r.rhs,
                    r.jac, r.steps, r.err_eps, error(r.err_phi_deg).c_str(), error(r.err_pos_m).c_str(), extra.c_str(),
                    r.note.empty() ? "" : (" " + r.note).c_str());
    }
    std::fflush(stdout);
}

// A target of issue 4 that a plot marks: dashed lines at the wall time and the error it asks for.
struct PlotTarget {
    double wall_s = 0, err = 0;  // 0: none
};

// Log-log plot of error against wall time, one polyline per method. Rows that all carry window
// means ((c)) are plotted by them, the target's measure; the others by the max error in eps_T.
void plot(const std::string& path, const std::string& title, const std::vector<Row>& rows, PlotTarget target = {}) {
    const int W = 1000, H = 600, ml = 90, mr = 300, mt = 50, mb = 70;
    const bool windows = !rows.empty() && std::all_of(rows.begin(), rows.end(), [](const Row& r) { return r.err_window_eps >= 0; });
    auto err = [&](const Row& r) { return windows ? r.err_window_eps : r.err_eps; };
    cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t* cr = cairo_create(surf);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    double tmin = 1e300, tmax = 0, emin = 1e300, emax = 0;
    for (const Row& r : rows) {
        if (err(r) <= 0 || !std::isfinite(err(r))) continue;
        tmin = std::min(tmin, r.wall_s), tmax = std::max(tmax, r.wall_s);
        emin = std::min(emin, err(r)), emax = std::max(emax, err(r));
    }
    if (tmax <= 0) return;
    if (target.wall_s > 0) tmin = std::min(tmin, target.wall_s), tmax = std::max(tmax, target.wall_s);
    if (target.err > 0) emin = std::min(emin, target.err), emax = std::max(emax, 10 * target.err);  // its line inside
    const double lt0 = std::floor(std::log10(tmin)), lt1 = std::ceil(std::log10(tmax));
    const double le0 = std::floor(std::log10(emin)), le1 = std::ceil(std::log10(emax));
    auto X = [&](double t) { return ml + (std::log10(t) - lt0) / std::max(1.0, lt1 - lt0) * (W - ml - mr); };
    auto Y = [&](double e) { return H - mb - (std::log10(e) - le0) / std::max(1.0, le1 - le0) * (H - mt - mb); };
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 13);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, ml, mt, W - ml - mr, H - mt - mb);
    cairo_stroke(cr);
    char buf[64];
    for (double d = lt0; d <= lt1; ++d) {
        std::snprintf(buf, sizeof buf, "1e%g", d);
        cairo_move_to(cr, X(std::pow(10, d)) - 12, H - mb + 20);
        cairo_show_text(cr, buf);
    }
    for (double d = le0; d <= le1; ++d) {
        std::snprintf(buf, sizeof buf, "1e%g", d);
        cairo_move_to(cr, ml - 50, Y(std::pow(10, d)) + 4);
        cairo_show_text(cr, buf);
    }
    cairo_move_to(cr, ml + 180, H - 25);
    cairo_show_text(cr, "wall time (s)");
    cairo_move_to(cr, 10, mt - 15);
    cairo_show_text(cr, windows ? "max |error in 1 s window means of eps_T|" : "max |error in eps_T(t)|");
    cairo_move_to(cr, ml + (windows ? 300 : 100), mt - 20);
    cairo_show_text(cr, title.c_str());
    if (target.wall_s > 0 || target.err > 0) {
        const double dash[] = {6, 4};
        cairo_set_dash(cr, dash, 2, 0);
        cairo_set_source_rgb(cr, 0.75, 0.1, 0.1);
        if (target.wall_s > 0) cairo_move_to(cr, X(target.wall_s), mt), cairo_line_to(cr, X(target.wall_s), H - mb);
        if (target.err > 0) cairo_move_to(cr, ml, Y(target.err)), cairo_line_to(cr, W - mr, Y(target.err));
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        cairo_move_to(cr, X(target.wall_s > 0 ? target.wall_s : std::pow(10, lt0)) + 6, Y(target.err > 0 ? target.err : emax) + 16);
        cairo_show_text(cr, "target: below and left");
    }
    std::map<std::string, std::vector<const Row*>> by;
    for (const Row& r : rows)
        if (err(r) > 0 && std::isfinite(err(r))) by[r.method].push_back(&r);
    // Okabe-Ito, then black, grey and four darker tones: one colour per method up to fourteen (the
    // table of (a) has eleven).
    const double colors[][3] = {{0.90, 0.62, 0.0}, {0.34, 0.71, 0.91}, {0.0, 0.62, 0.45}, {0.94, 0.89, 0.26},
                                {0.0, 0.45, 0.70}, {0.84, 0.37, 0.0},  {0.80, 0.47, 0.65}, {0.0, 0.0, 0.0},
                                {0.55, 0.55, 0.55}, {0.45, 0.25, 0.10}, {0.60, 0.0, 0.15}, {0.0, 0.35, 0.35},
                                {0.35, 0.20, 0.55}, {0.50, 0.50, 0.0}};
    constexpr int kColors = sizeof colors / sizeof colors[0];
    int ci = 0, li = 0;
    for (auto& [name, pts] : by) {
        const double* c = colors[ci++ % kColors];
        cairo_set_source_rgb(cr, c[0], c[1], c[2]);
        cairo_set_line_width(cr, 2);
        std::sort(pts.begin(), pts.end(), [](const Row* a, const Row* b) { return a->wall_s < b->wall_s; });
        for (std::size_t i = 0; i < pts.size(); ++i) {
            if (i == 0) cairo_move_to(cr, X(pts[i]->wall_s), Y(err(*pts[i])));
            else cairo_line_to(cr, X(pts[i]->wall_s), Y(err(*pts[i])));
        }
        cairo_stroke(cr);
        for (const Row* p : pts) {
            cairo_arc(cr, X(p->wall_s), Y(err(*p)), 4, 0, 2 * M_PI);
            cairo_fill(cr);
        }
        const double ly = mt + 20 + 20 * li++;
        cairo_move_to(cr, W - mr + 12, ly - 4);
        cairo_line_to(cr, W - mr + 32, ly - 4);
        cairo_stroke(cr);
        cairo_move_to(cr, W - mr + 38, ly);
        cairo_show_text(cr, name.c_str());
    }
    cairo_destroy(cr);
    cairo_surface_write_to_png(surf, path.c_str());
    cairo_surface_destroy(surf);
    std::printf("\nwrote %s\n", path.c_str());
}

// ---- (a) frozen node count ------------------------------------------------------------------

struct Trajectory {
    std::vector<Eigen::VectorXd> states;
    long rhs = 0, jac = 0, steps = 0;
    double wall_s = 0;
};

Trajectory run_own(Stepper& stepper, OdeSystem& sys, Eigen::VectorXd y, const std::vector<double>& t_out) {
    Trajectory tr;
    const auto t0 = Clock::now();
    Eigen::VectorXd f;
    double t = 0.0;
    sys.derivative(t, y, f);
    ++tr.rhs;
    for (double target : t_out) {
        while (t < target) {
            const auto r = stepper.step(sys, t, y, f, target - t);
            t = r.dt_taken >= target - t ? target : t + r.dt_taken;
            ++tr.steps;
            // As the run loop: an explicit stepper's end derivative is the next step's f0.
            if (const Eigen::VectorXd* f_end = stepper.derivative_at_end()) {
                f = *f_end;
            } else {
                sys.derivative(t, y, f);
                ++tr.rhs;
            }
        }
        tr.states.push_back(y);
    }
    tr.wall_s = seconds(t0);
    tr.rhs += stepper.rhs_evaluations();
    tr.jac = stepper.jacobian_evaluations();
    return tr;
}

// Wall times of runs this short (10 ms of (a) at N = 40 takes 2-50 ms) move by 10-30 % on these
// VMs from one run to the next: a run under kRepeatBelow_s is repeated kRepeats times, each with
// a fresh stepper, and timed by the median. The runs are deterministic, so only the time differs.
constexpr double kRepeatBelow_s = 0.5;
constexpr int kRepeats = 5;
template <class Run>
auto median_timed(Run run) {
    auto first = run();
    if (first.wall_s >= kRepeatBelow_s) return first;
    std::vector<double> walls{first.wall_s};
    for (int i = 1; i < kRepeats; ++i) walls.push_back(run().wall_s);
    std::nth_element(walls.begin(), walls.begin() + kRepeats / 2, walls.end());
    first.wall_s = walls[kRepeats / 2];
    return first;
}

struct OwnRun {
    Trajectory tr;
    long rejected = 0;
    double wall_s = 0;
};
// One row's run of a stepper made by make() (fresh for each repeat).
template <class Make>
OwnRun run_own_timed(Make make, OdeSystem& sys, const Eigen::VectorXd& y0, const std::vector<double>& t_out) {
    return median_timed([&] {
        auto stepper = make();
        OwnRun r;
        r.tr = run_own(stepper, sys, y0, t_out);
        r.rejected = stepper.rejected_steps();
        r.wall_s = r.tr.wall_s;
        return r;
    });
}

struct ScenarioA {
    std::vector<Row> rows;
    // Each peer point with the fastest of our rows at its accuracy or better (method empty: none).
    std::vector<std::pair<Row, Row>> matches;
};

void print_matches(const std::string& title, const std::vector<std::pair<Row, Row>>& matches) {
    std::printf("\n### %s\n\n| peer | rtol | wall s | max err eps_T | opendraw | rtol | wall s | max err eps_T | peer time / opendraw time |\n"
                "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n", title.c_str());
    for (const auto& [peer, own] : matches) {
        if (own.method.empty()) {
            std::printf("| %s | %.0e | %.4f | %.2e | none at this accuracy | | | | |\n", peer.method.c_str(), peer.tol, peer.wall_s, peer.err_eps);
            continue;
        }
        std::printf("| %s | %.0e | %.4f | %.2e | %s | %.3g | %.4f | %.2e | %.2f |\n", peer.method.c_str(), peer.tol,
                    peer.wall_s, peer.err_eps, own.method.c_str(), own.tol, own.wall_s, own.err_eps, peer.wall_s / own.wall_s);
    }
    std::fflush(stdout);
}

ScenarioA scenario_a(int nodes) {
    auto web = make_frozen_web(nodes);
    std::vector<double> t_out;
    for (int i = 1; i <= 100; ++i) t_out.push_back(i * 1e-4);
    const Eigen::VectorXd y0 = web->state.y;
    Scene scene = web->scene;
    const double dt_auto = auto_macro_step(scene);

    // Reference: dop853 at rtol 1e-13, explicit and so independent of the implicit methods'
    // Jacobian and linear algebra, and with an error estimate made of increments, which rounding
    // of the absolute positions does not reach. Checked against seulex (12 lines) at rtol 1e-11,
    // gbs (6 lines) at rtol 1e-12 and richardson_euler (3 extrapolations) at a quarter of its
    // stable step; the table's first rows give their distances. dop853 at rtol 1e-12 and 1e-14
    // lie within 1e-12 (N = 40) and 7e-12 (N = 160) of it, seulex within 2e-12 and 1e-11. gbs at
    // 1e-12, the reference of earlier versions, lies 9e-12 and 3e-11 off all of them: its
    // tableau extrapolates absolute positions (metres), whose rounding the high lines amplify.
    DormandPrince853 ref_stepper({.rtol = 1e-13, .first_step_s = 1e-7});
    const Trajectory ref = run_own(ref_stepper, *web->frozen, y0, t_out);
    const std::string vs_ref = "vs dop853 1e-13";
    auto errors = [&](const std::vector<Eigen::VectorXd>& states, Row& row) {
        row.err_eps = 0;
        for (std::size_t i = 0; i < states.size(); ++i)
            row.err_eps = std::max(row.err_eps, std::abs(eps_T_of(*web->system, t_out[i], states[i]) -
                                                         eps_T_of(*web->system, t_out[i], ref.states[i])));
        // The settled web's free nodes (fewer than the scene's count: its span is shorter), whose
        // x and y lead the packed state.
        const PackedLayout lay = web->state.layout();
        double e = 0;
        for (int i = 0; i < 2 * lay.free_nodes; ++i)
            e = std::max(e, std::abs(states.back()[lay.x() + i] - ref.states.back()[lay.x() + i]));
        row.err_pos_m = e;
        row.err_phi_deg = -1;
    };
    std::vector<Row> rows;
    auto add = [&](const std::string& method, double tol, const OwnRun& r, const std::string& note) {
        Row row{method, tol, r.wall_s, r.tr.rhs, r.tr.jac, r.tr.steps, 0, 0, 0, note};
        errors(r.tr.states, row);
        rows.push_back(row);
    };
    auto rejected = [](const OwnRun& r) { return "rejected " + std::to_string(r.rejected); };
    std::vector<std::size_t> peer_rows;
    {
        const OwnRun r = run_own_timed([&] { return RichardsonEuler(3, 0.25 * dt_auto); }, *web->frozen, y0, t_out);
        add("reference check: richardson_euler m=3", 0.25 * dt_auto, r, vs_ref);
    }
    {
        const OwnRun r = run_own_timed(
            [] { return LinearImplicitExtrapolation({.max_lines = 12, .rtol = 1e-11, .first_step_s = 1e-6}); },
            *web->frozen, y0, t_out);
        add("reference check: seulex k<=12", 1e-11, r, vs_ref);
    }
    {
        const OwnRun r = run_own_timed(
            [] { return GraggBulirschStoer({.max_columns = 6, .rtol = 1e-12, .first_step_s = 1e-7}); }, *web->frozen,
            y0, t_out);
        add("reference check: gbs k<=6", 1e-12, r, vs_ref);
    }
    {
        const OwnRun r = run_own_timed([] { return DormandPrince853({.rtol = 1e-12, .first_step_s = 1e-7}); },
                                       *web->frozen, y0, t_out);
        add("reference check: dop853", 1e-12, r, vs_ref + " (its own convergence)");
    }
    for (double factor : {1.0, 0.5}) {
        const OwnRun r = run_own_timed([&] { return RichardsonEuler(2, factor * dt_auto); }, *web->frozen, y0, t_out);
        add("richardson_euler m=2", factor * dt_auto, r, "");
    }
    // seulex as every run uses it (order control up to 10 lines, the web's analytic Jacobian),
    // and as it was before both: fixed order 4 with the banded differences of the derivative
    // (24 calls per Jacobian).
    for (bool before : {false, true})
        for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
            const OwnRun r = run_own_timed(
                [&] {
                    LinearImplicitExtrapolation se(
                        before ? LinearImplicitExtrapolation::Options{.max_lines = 4, .rtol = rtol, .first_step_s = 1e-6, .fixed_order = true}
                               : LinearImplicitExtrapolation::Options{.max_lines = 10, .rtol = rtol, .first_step_s = 1e-6});
                    se.use_differenced_jacobian(before);
                    return se;
                },
                *web->frozen, y0, t_out);
            add(before ? "seulex k=4 fixed, differenced J" : "seulex k<=10", rtol, r, "");
        }
    // The adaptive methods as a run uses them, by rtol (the seulex family is the rows above).
    struct Family {
        std::string name;
        std::function<OwnRun(double)> run;
        std::vector<std::size_t> rows;  // into rows, by rtol as measured
    };
    std::vector<Family> families;
    auto timed = [&](auto make) { return run_own_timed(make, *web->frozen, y0, t_out); };
    families.push_back({"seulex k<=10", [&](double rtol) {
                            return timed([&] { return LinearImplicitExtrapolation({.max_lines = 10, .rtol = rtol, .first_step_s = 1e-6}); });
                        }, {}});
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (rows[i].method == "seulex k<=10") families.back().rows.push_back(i);
    families.push_back({"gbs k<=4", [&](double rtol) {
                            return timed([&] { return GraggBulirschStoer({.max_columns = 4, .rtol = rtol, .first_step_s = 1e-6}); });
                        }, {}});
    families.push_back({"dop853", [&](double rtol) {
                            return timed([&] { return DormandPrince853({.rtol = rtol, .first_step_s = 1e-6}); });
                        }, {}});
    families.push_back({"rkc", [&](double rtol) {
                            return timed([&] { return RungeKuttaChebyshev({.rtol = rtol, .first_step_s = 1e-6}); });
                        }, {}});
    families.push_back({"rodas", [&](double rtol) {
                            return timed([&] { return Rodas({.rtol = rtol, .first_step_s = 1e-6}); });
                        }, {}});
    for (std::size_t f = 1; f < families.size(); ++f)
        for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
            const OwnRun r = families[f].run(rtol);
            add(families[f].name, rtol, r, rejected(r));
            families[f].rows.push_back(rows.size() - 1);
        }
#ifdef OPENDRAW_HAVE_PEERS
    for (const std::string& method : peer_methods()) {
        for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
            const PeerRun pr = median_timed([&] { return run_peer(method, *web->frozen, 0.0, y0, t_out, rtol); });
            Row row{method, rtol, pr.wall_s, pr.rhs, pr.jacobians, pr.steps, -1, -1, -1, pr.error};
            if (pr.error.empty()) errors(pr.at_outputs, row);
            rows.push_back(row);
            if (pr.error.empty()) peer_rows.push_back(rows.size() - 1);
        }
    }
#endif
    // The target's test, each peer point against opendraw at its accuracy: the fastest own run
    // whose eps_T error is at most the peer's. Besides the rows above, each family is run at the
    // rtol that its two rows around the peer's error give by log-log interpolation (once more
    // from the run's own error if that one misses), so that the comparison is at equal accuracy
    // and not at whichever rtol grid the table has. Those runs are rows of the table too.
    auto matched_run = [&](Family& fam, double target_err, const std::string& peer_name) -> long {
        std::vector<std::pair<double, double>> pts;  // (rtol, err), by rtol descending
        for (std::size_t i : fam.rows) pts.push_back({rows[i].tol, rows[i].err_eps});
        std::sort(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.first > b.first; });
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
            auto [r0, e0] = pts[i];
            auto [r1, e1] = pts[i + 1];
            if (!(e0 > target_err && e1 <= target_err && e1 > 0.0)) continue;
            for (int attempt = 0; attempt < 2; ++attempt) {
                const double rtol = std::exp(std::log(r0) + (std::log(target_err) - std::log(e0)) *
                                                                (std::log(r1) - std::log(r0)) / (std::log(e1) - std::log(e0)));
                const OwnRun r = fam.run(rtol);
                add(fam.name, rtol, r, "rtol matched to " + peer_name + "'s error");
                fam.rows.push_back(rows.size() - 1);
                const double e = rows.back().err_eps;
                if (e <= target_err) return static_cast<long>(rows.size() - 1);
                r0 = rtol, e0 = e;  // it missed: the next try from this run and the tighter row
            }
            return -1;
        }
        return -1;
    };
    std::vector<std::pair<Row, Row>> matches;
    for (std::size_t p : peer_rows) {
        const Row peer = rows[p];
        long best = -1;
        auto consider = [&](long i) {
            if (i >= 0 && rows[i].err_eps <= peer.err_eps && (best < 0 || rows[i].wall_s < rows[best].wall_s)) best = i;
        };
        for (const Family& fam : families)
            for (std::size_t i : fam.rows) consider(static_cast<long>(i));
        char name[64];
        std::snprintf(name, sizeof name, "%s %.0e", peer.method.c_str(), peer.tol);
        for (Family& fam : families) {
            bool dominated = false;
            for (std::size_t i : fam.rows)
                dominated = dominated || (rows[i].err_eps <= peer.err_eps && rows[i].wall_s < peer.wall_s);
            if (!dominated) consider(matched_run(fam, peer.err_eps, name));
        }
        matches.push_back({peer, best >= 0 ? rows[best] : Row{}});
    }
    return {rows, matches};
}

// ---- (b), (c): full runs with events --------------------------------------------------------

struct Record final : Observer {
    std::vector<double> eps;
    std::vector<double> phi1;
    std::vector<double> attach_t;
    void on_sample(const Snapshot& s) override { eps.push_back(s.eps_T); }
    void on_attach(double t) override { attach_t.push_back(t); }
    void on_release(double, double phi1_rad) override { phi1.push_back(phi1_rad * 180.0 / M_PI); }
};

struct FullRun {
    Record rec;
    WebState final_state;
    RunResult result;
};

FullRun full_run(Scene scene, const WebState* start = nullptr, bool differenced_jacobian = false) {
    FullRun fr;
    RunOptions opts;
    opts.differenced_jacobian = differenced_jacobian;
    opts.final_state = &fr.final_state;
    opts.initial_state = start;
    fr.result = simulate(scene, {&fr.rec}, opts);
    return fr;
}

Row compare(const std::string& method, double tol, const FullRun& run, const FullRun& ref) {
    Row row{method, tol, run.result.wall_s, run.result.rhs_evaluations, run.result.jacobian_evaluations,
            run.result.steps, 0, 0, -1, ""};
    for (std::size_t i = 0; i < std::min(run.rec.eps.size(), ref.rec.eps.size()); ++i)
        row.err_eps = std::max(row.err_eps, std::abs(run.rec.eps[i] - ref.rec.eps[i]));
    const std::size_t n = std::min(run.rec.phi1.size(), ref.rec.phi1.size());
    for (std::size_t i = 0; i < n; ++i) row.err_phi_deg = std::max(row.err_phi_deg, std::abs(run.rec.phi1[i] - ref.rec.phi1[i]));
    if (run.rec.phi1.size() != ref.rec.phi1.size())
        row.note = "releases " + std::to_string(run.rec.phi1.size()) + " vs " + std::to_string(ref.rec.phi1.size());
    // Attach by attach while the sequences agree in length; a sample between a run's attach time
    // and the reference's sees eps_T's whole jump there (see scenario_events).
    if (run.rec.attach_t.size() == ref.rec.attach_t.size()) {
        row.err_attach_s = 0;
        for (std::size_t i = 0; i < ref.rec.attach_t.size(); ++i)
            row.err_attach_s = std::max(row.err_attach_s, std::abs(run.rec.attach_t[i] - ref.rec.attach_t[i]));
    } else {
        row.note += (row.note.empty() ? "" : "; ") + ("attaches " + std::to_string(run.rec.attach_t.size()) + " vs " +
                                                      std::to_string(ref.rec.attach_t.size()));
    }
    if (run.final_state.nodes() == ref.final_state.nodes()) {
        const int k = ref.final_state.nodes() - 2;
        double e = 0;
        for (int i = 0; i < 2 * k; ++i) e = std::max(e, std::abs(run.final_state.y[2 + i] - ref.final_state.y[2 + i]));
        row.err_pos_m = e;
    }
    return row;
}

// (b)'s scene: the steady state at N nodes to 0.3 s, sampled every 0.1 ms (its runs start at 0.2 s).
Scene events_scene(int nodes) {
    Scene s;
    s.name = "wp_b";
    s.numerics.nodes = nodes;
    s.time.end_s = 0.3;
    s.time.sample_interval_s = 1e-4;
    return s;
}

// Runs every method over [t_start, scene.time.end_s] from one state (the settled web, where
// release and attach are regular; from the straight initial web a node can graze roll 2, and
// whether it touches then hangs on 1e-9 m, which no tolerance study can compare across).
WebState settled_web(Scene scene, double t_start) {
    WebState start;
    scene.time.end_s = t_start;
    RunOptions opts;
    opts.final_state = &start;
    simulate(scene, {}, opts);
    return start;
}

// Reference: gbs with 6 lines (order up to 12) at ref_rtol, explicit and with its events refined
// to its own accuracy.
FullRun events_reference(Scene s, const WebState& start, double ref_rtol) {
    s.numerics.integrator = IntegratorKind::gbs;
    s.numerics.rtol = ref_rtol;
    s.numerics.stages = 6;
    return full_run(s, &start);
}

std::vector<Row> scenario_events(Scene scene, double t_start, const std::vector<double>& rtols, double ref_rtol,
                                 const std::vector<double>& re_step_factors,
                                 [[maybe_unused]] const std::vector<double>& peer_rtols, bool seulex_only = false) {
    std::vector<Row> rows;
    const WebState start = settled_web(scene, t_start);
    // The reference, checked by seulex with 12 lines at 10 ref_rtol.
    const FullRun ref = events_reference(scene, start, ref_rtol);
    Scene s = scene;
    s.numerics.integrator = IntegratorKind::seulex;
    s.numerics.stages = 12;
    s.numerics.rtol = 10 * ref_rtol;
    rows.push_back(compare("reference check: seulex k<=12", s.numerics.rtol, full_run(s, &start), ref));
    // eps_T jumps at every attach (the last bond changes): a run whose attach time is off by more
    // than the attach's distance to the nearest sample instant can see the whole jump there.
    double closest = 1e300;
    for (double ta : ref.rec.attach_t) {
        const double k = std::round((ta - t_start) / scene.time.sample_interval_s);
        closest = std::min(closest, std::abs(ta - (t_start + k * scene.time.sample_interval_s)));
    }
    char closest_note[96];
    std::snprintf(closest_note, sizeof closest_note, "the reference's closest attach to a sample instant: %.2e s", closest);
    rows.back().note += (rows.back().note.empty() ? "" : "; ") + std::string(closest_note);
    s.numerics.stages = 0;
    for (double factor : re_step_factors) {
        Scene r = scene;
        r.numerics.integrator = IntegratorKind::richardson_euler;
        r.numerics.macro_step_s = factor * auto_macro_step(scene);
        const FullRun re = full_run(r, &start);
        rows.push_back(compare("richardson_euler m=2", re.result.macro_step_s, re, ref));
    }
    for (double rtol : rtols) {
        s.numerics.rtol = rtol;
        rows.push_back(compare("seulex k<=10", rtol, full_run(s, &start), ref));
    }
    if (seulex_only) return rows;
    for (double rtol : rtols) {
        s.numerics.rtol = rtol;
        rows.push_back(compare("seulex k<=10, differenced J", rtol, full_run(s, &start, true), ref));
    }
    for (const auto& [kind, name] : {std::pair{IntegratorKind::gbs, "gbs k<=4"}, std::pair{IntegratorKind::dop853, "dop853"},
                                      std::pair{IntegratorKind::rkc, "rkc"}, std::pair{IntegratorKind::rodas, "rodas"}}) {
        Scene e = scene;
        e.numerics.integrator = kind;
        e.numerics.stages = 4;
        for (double rtol : rtols) {
            e.numerics.rtol = rtol;
            const FullRun run = full_run(e, &start);
            Row row = compare(name, rtol, run, ref);
            row.note += (row.note.empty() ? "" : "; ") + ("rejected " + std::to_string(run.result.rejected_steps));
            rows.push_back(row);
        }
    }
#ifdef OPENDRAW_HAVE_PEERS
    for (double rtol : peer_rtols) {
        const EventPeerRun pr = run_cvode_with_events(scene, start, rtol);
        FullRun run;
        run.rec.eps = pr.eps_T;
        run.rec.phi1 = pr.phi1_deg;
        run.rec.attach_t = pr.attach_t_s;
        run.final_state = pr.final_state;
        run.result.wall_s = pr.wall_s;
        run.result.rhs_evaluations = pr.rhs;
        run.result.jacobian_evaluations = pr.jacobians;
        run.result.steps = pr.steps;
        Row row = compare("cvode_bdf_band roots", rtol, run, ref);
        if (!pr.error.empty()) row.note += (row.note.empty() ? "" : "; ") + pr.error;
        if (pr.late_events > 0) row.note += (row.note.empty() ? "" : "; ") + ("missed by root finding " + std::to_string(pr.late_events));
        rows.push_back(row);
    }
#endif
    return rows;
}

// The (b) target's ratio at N = 160 on a machine whose speed drifts: the default (seulex at rtol
// 1e-6) and richardson_euler at the step of its cheapest passing row (1/12 of its stable step),
// alternated `pairs` times from one settled web, each pair's times and errors in a row of their
// own, so that a drift of the host shows as a spread of the pairs' ratios instead of in one.
// seulex's run is about 1 s against richardson_euler's 100 s, so a second's slowdown of the host
// moved one pair's ratio by up to 30 %: each pair times seulex as the mean of kBracket runs
// before and kBracket after richardson_euler's, which spreads its sample over the other's span
// (a mean against a mean: a median would drop seulex's slow runs and not richardson_euler's).
std::vector<Row> scenario_target_pairs(Scene scene, double t_start, int pairs) {
    std::vector<Row> rows;
    const WebState start = settled_web(scene, t_start);
    const FullRun ref = events_reference(scene, start, 1e-11);
    Scene s = scene, r = scene;
    s.numerics.integrator = IntegratorKind::seulex;
    s.numerics.rtol = 1e-6;
    r.numerics.integrator = IntegratorKind::richardson_euler;
    r.numerics.macro_step_s = auto_macro_step(scene) / 12;
    constexpr int kBracket = 4;
    for (int p = 0; p < pairs; ++p) {
        double sum_s = 0.0, min_s = 1e300, max_s = 0.0;
        auto time_seulex = [&] {
            FullRun run = full_run(s, &start);
            sum_s += run.result.wall_s;
            min_s = std::min(min_s, run.result.wall_s);
            max_s = std::max(max_s, run.result.wall_s);
            return run;
        };
        FullRun sr;
        for (int k = 0; k < kBracket; ++k) sr = time_seulex();
        const FullRun re = full_run(r, &start);
        for (int k = 0; k < kBracket; ++k) time_seulex();
        const double mean_s = sum_s / (2 * kBracket);
        Row row = compare("seulex k<=10", s.numerics.rtol, sr, ref);
        row.wall_s = mean_s;
        char note[96];
        std::snprintf(note, sizeof note, "mean of %d runs around the next row's (%.3f-%.3f s)", 2 * kBracket, min_s,
                      max_s);
        row.note += (row.note.empty() ? "" : "; ") + std::string(note);
        rows.push_back(row);
        rows.push_back(compare("richardson_euler m=2", re.result.macro_step_s, re, ref));
        std::snprintf(note, sizeof note, "pair %d: %.1fx", p + 1, re.result.wall_s / mean_s);
        rows.back().note += (rows.back().note.empty() ? "" : "; ") + std::string(note);
    }
    return rows;
}

// (c) the Fig 13 transient: 30 s from the initial web at 1600 m/min, E -15 % for 3 s from t = 5 s.
// Pointwise errors over 30 s mostly measure which attach sequence a run took (P15's history
// dependence); the target's measure is the window mean of eps_T (1 s windows, as the figures'
// running means).
std::vector<Row> scenario_c(bool seulex_only = false) {
    Scene s;
    s.name = "wp_c";
    s.machine.speed_m_per_s = 1600.0 / 60.0;
    s.perturbations.push_back({PerturbedQuantity::youngs_modulus, RampShape::step, 5.0, 3.0, 0.0, 0.85});
    s.time.end_s = 30.0;
    s.time.sample_interval_s = 1e-3;
    auto window_error = [](const FullRun& run, const FullRun& ref) {
        const std::size_t per = 1000, n = std::min(run.rec.eps.size(), ref.rec.eps.size()) / per;
        double worst = 0;
        for (std::size_t w = 0; w < n; ++w) {
            double a = 0, b = 0;
            for (std::size_t i = w * per; i < (w + 1) * per; ++i) a += run.rec.eps[i], b += ref.rec.eps[i];
            worst = std::max(worst, std::abs(a - b) / per);
        }
        return worst;
    };
    auto adaptive = [&](IntegratorKind kind, int stages, double rtol) {
        Scene r = s;
        r.numerics.integrator = kind;
        r.numerics.stages = stages;
        r.numerics.rtol = rtol;
        return r;
    };
    // Reference: gbs with 6 lines at rtol 1e-10; its check, gbs with 4 lines at 1e-9.
    const FullRun ref = full_run(adaptive(IntegratorKind::gbs, 6, 1e-10));
    std::vector<Row> rows;
    auto add = [&](const std::string& name, double tol, const FullRun& run) {
        Row row = compare(name, tol, run, ref);
        row.err_attach_s = -1;  // over 30 s the attach sequences differ (P15's history dependence)
        row.err_window_eps = window_error(run, ref);
        if (run.result.status != "transient" && run.result.status != "steady") row.note += " status " + run.result.status;
        rows.push_back(row);
    };
    if (seulex_only) {
        // The ensembles' question: how loose may seulex's tolerance be on a long transient.
        for (double rtol : {1e-3, 3e-4, 1e-4}) add("seulex k<=10", rtol, full_run(adaptive(IntegratorKind::seulex, 10, rtol)));
        return rows;
    }
    add("reference check: gbs k<=4", 1e-9, full_run(adaptive(IntegratorKind::gbs, 4, 1e-9)));
    {
        Scene r = s;
        r.numerics.integrator = IntegratorKind::richardson_euler;
        const FullRun re = full_run(r);
        add("richardson_euler m=2", re.result.macro_step_s, re);
    }
    for (double rtol : {1e-5, 1e-6, 1e-7}) add("gbs k<=4", rtol, full_run(adaptive(IntegratorKind::gbs, 4, rtol)));
    add("dop853", 1e-5, full_run(adaptive(IntegratorKind::dop853, 4, 1e-5)));  // stability-bound: rtol barely matters
    for (double rtol : {1e-6, 1e-8}) add("rkc", rtol, full_run(adaptive(IntegratorKind::rkc, 4, rtol)));
    for (double rtol : {1e-4, 1e-5, 1e-6}) add("seulex k<=10", rtol, full_run(adaptive(IntegratorKind::seulex, 10, rtol)));
    for (double rtol : {1e-3, 1e-4, 1e-5}) add("rodas", rtol, full_run(adaptive(IntegratorKind::rodas, 0, rtol)));
    return rows;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string which = argc > 1 ? argv[1] : "ab";
    std::printf("opendraw work-precision benchmark (one core; errors against a reference, see bench/work_precision.cpp)\n");
    if (which.find('a') != std::string::npos) {
        for (int n : {40, 160}) {
            if (which.find("40") != std::string::npos && n != 40) continue;
            const ScenarioA a = scenario_a(n);
            print_table("(a) frozen node count, 10 ms, N = " + std::to_string(n), a.rows);
            print_matches("(a) N = " + std::to_string(n) + ": each peer point against the fastest opendraw run at its accuracy or better",
                          a.matches);
            plot("work_precision_a_N" + std::to_string(n) + ".png", "(a) frozen web, 10 ms, N = " + std::to_string(n), a.rows);
        }
    }
    if (which.find('b') != std::string::npos) {
        for (int n : {40, 160}) {
            if (which.find("40") != std::string::npos && n != 40) continue;
            if (which.find("160") != std::string::npos && n != 160) continue;
            const Scene s = events_scene(n);
            // richardson_euler converges at first order through events (they fall on substeps), so
            // its rows span a wide range of steps, down to one that meets the target's accuracy
            // (at N = 160 the last row alone takes minutes).
            const std::vector<double> factors = n == 40 ? std::vector<double>{1.0, 0.25, 1.0 / 16, 1.0 / 64}
                                                        : std::vector<double>{1.0, 0.5, 0.25, 1.0 / 16};
            const auto rows = scenario_events(s, 0.2, {1e-5, 1e-6, 1e-7, 1e-8}, 1e-11, factors, {1e-6, 1e-7, 1e-8, 1e-9, 1e-10});
            print_table("(b) steady state with events, 0.2-0.3 s, N = " + std::to_string(n) +
                            " (reference: gbs 6 lines, rtol 1e-11)", rows);
            plot("work_precision_b_N" + std::to_string(n) + ".png", "(b) steady state with events, 0.1 s, N = " + std::to_string(n), rows);
        }
    }
    if (which.find('q') != std::string::npos) {
        // The quick loop: seulex alone on (b), against the same reference.
        for (int n : {40, 160}) {
            if (which.find("40") != std::string::npos && n != 40) continue;
            if (which.find("160") != std::string::npos && n != 160) continue;
            const auto rows = scenario_events(events_scene(n), 0.2, {1e-5, 1e-6, 1e-7, 1e-8}, 1e-11, {}, {}, true);
            print_table("(b) seulex alone, 0.2-0.3 s, N = " + std::to_string(n) + " (reference: gbs 6 lines, rtol 1e-11)", rows);
        }
    }
    if (which.find('r') != std::string::npos) {
        const Scene s = events_scene(160);
        const auto rows = scenario_events(s, 0.2, {1e-6}, 1e-11, {1.0 / 8, 1.0 / 12, 1.0 / 16}, {});
        print_table("(b) steady state with events, 0.2-0.3 s, N = 160, richardson_euler at fine steps"
                    " (reference: gbs 6 lines, rtol 1e-11)", rows);
    }
    if (which.find('t') != std::string::npos) {
        const Scene s = events_scene(160);
        const auto rows = scenario_target_pairs(s, 0.2, 3);
        print_table("(b) steady state with events, 0.2-0.3 s, N = 160: the default and richardson_euler's cheapest"
                    " passing step, alternated (reference: gbs 6 lines, rtol 1e-11)", rows);
    }
    if (which.find('f') != std::string::npos) {
        // richardson_euler where its attach times all lie within the reference's closest
        // attach-to-sample distance (1.9e-8 s), so that no sample's error turns on which side of
        // an attach it falls: 1e-9 s (about 30 min), beside seulex at rtol 1e-8.
        const Scene s = events_scene(160);
        const auto rows = scenario_events(s, 0.2, {1e-8}, 1e-11, {1e-9 / auto_macro_step(s)}, {});
        print_table("(b) steady state with events, 0.2-0.3 s, N = 160, richardson_euler at 1e-9 s"
                    " (reference: gbs 6 lines, rtol 1e-11)", rows);
    }
    if (which == "cs") {
        const auto rows = scenario_c(true);
        print_table("(c) Fig 13 transient, 30 s, N = 40, seulex alone (reference: gbs 6 lines, rtol 1e-10)", rows);
    } else if (which.find('c') != std::string::npos) {
        const auto rows = scenario_c();
        print_table("(c) Fig 13 transient, 30 s, N = 40 (reference: gbs 6 lines, rtol 1e-10)", rows);
        plot("work_precision_c.png", "(c) Fig 13 transient, 30 s, N = 40", rows, {.wall_s = 2.0, .err = 1e-5});
    }
    return 0;
}
