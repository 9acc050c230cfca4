#include "integrate/event_location.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace opendraw {

void hermite_state(double s, double H, const Eigen::VectorXd& y0, const Eigen::VectorXd& f0, const Eigen::VectorXd& y1,
                   const Eigen::VectorXd& f1, Eigen::VectorXd& out) {
    const double s2 = s * s, s3 = s2 * s;
    out = (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * H * f0 + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * H * f1;
}

double event_in_step(OdeSystem& sys, double t, double H, const Eigen::VectorXd& y0, const Eigen::VectorXd& f0,
                     const Eigen::VectorXd& y1, const Eigen::VectorXd& f1, Eigen::VectorXd& y_inside,
                     Eigen::VectorXd& work, long& rhs) {
    if (sys.event_pending()) return 1.0;
    const double s = sys.event_inside_step(H, y0, y1);
    if (!(s > 0.0 && s < 1.0)) return 0.0;
    hermite_state(s, H, y0, f0, y1, f1, y_inside);
    sys.derivative(t + s * H, y_inside, work);
    ++rhs;
    return sys.event_pending() ? s : 0.0;
}

double locate_event_on_hermite(OdeSystem& sys, double t, double H, const Eigen::VectorXd& y0,
                               const Eigen::VectorXd& f0, const Eigen::VectorXd& y1, const Eigen::VectorXd& f1,
                               Eigen::VectorXd& y_at, Eigen::VectorXd& work, double* margin_slope,
                               double s_end) {
    auto hermite = [&](double s) { hermite_state(s, H, y0, f0, y1, f1, y_at); };
    auto margin = [&](double s) {
        hermite(s);
        return sys.event_margin_at(t + s * H, y_at, work);
    };
    // Illinois (regula falsi halving the stale end's value) on the event margin over s in [0, s_end],
    // to 1e-12 s or 1e-6 of the step: the interpolant is no more accurate than that on the stiff
    // components, and its crossing is only the start of refine_event_by_steps.
    double a = 0.0, b = s_end;
    double ga = margin(0.0), gb = margin(s_end);
    if (!(ga < 0.0) || !(gb > 0.0)) return s_end;
    const double s_tol = std::max(1e-6, 1e-12 / H);
    int side = 0;
    for (int it = 0; it < 60 && b - a > s_tol; ++it) {
        const double s = (a * gb - b * ga) / (gb - ga);
        const double gs = margin(s);
        if (gs > 0.0) {
            b = s, gb = gs;
            if (side == -1) ga *= 0.5;
            side = -1;
        } else {
            a = s, ga = gs;
            if (side == 1) gb *= 0.5;
            side = 1;
        }
    }
    if (margin_slope) *margin_slope = (gb - ga) / (b - a);
    hermite(b);
    return b;
}

RefinedEvent refine_event_by_steps(double H, double s_guess, double slope,
                                   const std::function<double(double)>& margin_after_step,
                                   const std::function<void()>& keep, double s_end, double margin_tol) {
    // Crossing times are resolved to 1e-13 s, about 2e-8 of a step at N = 40, or the margin to
    // margin_tol past its zero, whichever comes first.
    const double s_tol = 1e-13 / H;
    double a = 0.0, b = s_end;  // the margin is <= 0 at a and > 0 at b
    bool kept = false;
    double s = std::clamp(s_guess, s_tol, s_end), s_prev = 0.0, g_prev = 0.0;
    // Most crossings take a few iterations; a flat one (a near-tangential touch) converges only
    // linearly. The cap is a guard, not a tolerance (docs/results/integrators-record.md).
    constexpr int kMaxIterations = 60;
    for (int it = 0; it < kMaxIterations; ++it) {
        const double g = margin_after_step(s);
        // Never an event state from a failed step: the run ends as a numerical failure instead.
        if (std::isnan(g)) throw std::runtime_error("event location: an accurate step to the crossing failed (a singular matrix or a non-finite state)");
        if (g > 0.0) {
            b = s;
            keep();
            kept = true;
        } else {
            a = s;
        }
        if (b - a <= s_tol) break;
        if (g > 0.0 && g <= margin_tol) break;
        // Secant on the last two accurate points (the interpolant's slope for the first), aimed
        // half a tolerance past the crossing (in margin, or else in time), so that a converged
        // iterate holds the event. A margin at its rounding noise (exactly 0, say) only moves the
        // next point past it.
        const double dg = it == 0 ? slope : (g - g_prev) / (s - s_prev);
        double s_new = 0.5 * (a + b);
        if (dg > 0.0 && std::isfinite(dg)) {
            const double correction = g / dg;
            if (g > 0.0 && std::abs(correction) <= s_tol) break;
            s_new = margin_tol > 0.0 ? s - (g - 0.5 * margin_tol) / dg : s - correction + 0.5 * s_tol;
            if (!(s_new > a && s_new < b)) s_new = 0.5 * (a + b);
        }
        s_prev = s, g_prev = g, s = s_new;
    }
    if (kept) return {b, true};
    if (s_end >= 1.0) return {s_end, true};
    // A point inside the step that held on the interpolant only: accurate steps see no event
    // there, so the whole step is taken (its end, stepped to afresh, decides).
    const double g_end = margin_after_step(1.0);
    if (std::isnan(g_end)) throw std::runtime_error("event location: an accurate step over the whole step failed");
    const bool holds = g_end > 0.0;
    keep();
    return {1.0, holds};
}

std::optional<RefinedEvent> event_in_accepted_step(OdeSystem& sys, double t, double H, const Eigen::VectorXd& y0,
                                                   const Eigen::VectorXd& f0, const Eigen::VectorXd& y1,
                                                   const Eigen::VectorXd& f1,
                                                   const std::function<const Eigen::VectorXd*(double)>& step_from_start,
                                                   EventScratch& scratch, Eigen::VectorXd& work, long& rhs,
                                                   Eigen::VectorXd& y_event, double margin_tol) {
    const double s_end = event_in_step(sys, t, H, y0, f0, y1, f1, scratch.inside, work, rhs);
    if (!(s_end > 0.0)) return std::nullopt;
    double slope = 0.0;
    const double s_h = locate_event_on_hermite(sys, t, H, y0, f0, y1, f1, scratch.interp, work, &slope, s_end);
    scratch.interp = s_end < 1.0 ? scratch.inside : y1;  // where the event holds, should no refined state be kept
    const Eigen::VectorXd* reached = nullptr;
    auto margin_after_step = [&](double s) {
        reached = step_from_start(s);
        if (!reached) return std::numeric_limits<double>::quiet_NaN();
        sys.derivative(t + s * H, *reached, work);
        ++rhs;
        return sys.event_margin();
    };
    const RefinedEvent e =
        refine_event_by_steps(H, s_h, slope, margin_after_step, [&] { scratch.interp = *reached; }, s_end, margin_tol);
    y_event = scratch.interp;
    return e;
}

}  // namespace opendraw
