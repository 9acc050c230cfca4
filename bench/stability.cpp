// Numerical stability report (issue 4, deliverable 5): the stress grid of the `stress` test label,
// longer and wider, with what each run did, as markdown tables.
//   1. every integrator over N = 10 … 640, nu = 1 … 100 m^2/s and 500 … 2500 m/min, from the
//      initial web (its straight start is the hardest part of a run: the first releases and the
//      first touch of roll 2), with status, steps, rejections, the largest bond strain and
//      whether any sample held a non-finite value;
//   2. richardson_euler at fixed steps from below to far past its stability bound: where it
//      really diverges, and the message it ends with.
// The argument picks the parts ("12" by default); "quick" runs 5 ms instead of 20 ms.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "observe/summary.hpp"
#include "sim/simulation.hpp"

using namespace opendraw;

namespace {

// The largest bond strain over the run and whether every sampled value was finite.
struct Watch final : Observer {
    bool finite = true;
    long samples = 0;
    double strain_max = 0;
    void on_sample(const Snapshot& s) override {
        ++samples;
        for (double v : {s.eps_T, s.eps_max, s.phi1_deg, s.takeoff_deg, s.web_length_m}) finite = finite && std::isfinite(v);
        for (double v : s.x_m) finite = finite && std::isfinite(v);
        for (double v : s.y_m) finite = finite && std::isfinite(v);
        if (std::isfinite(s.eps_max)) strain_max = std::max(strain_max, s.eps_max);
    }
};

Scene grid_scene(int nodes, double nu, double speed_m_per_min, double end_s) {
    Scene s;
    s.name = "stability";
    s.numerics.nodes = nodes;
    s.web.viscosity_m2_per_s = nu;
    s.machine.speed_m_per_s = speed_m_per_min / 60.0;
    s.time.end_s = end_s;
    s.time.sample_interval_s = 1e-4;
    s.time.stop_at_break = false;  // a break is physics; this report is about the numerics
    return s;
}

// The explicit schemes' steps at the stiffest grid points are nanoseconds: a run whose steps times
// nodes exceed this (about 10 s of one core) is skipped, and the table says so with the count.
constexpr double kMaxExplicitNodeSteps = 5e7;

// Stability-bound steps of a run, from richardson_euler's automatic step. gbs's and dop853's are of the same
// order: all are set by the chain's fastest decay rate, 4 nu / a0^2 + 2 sqrt(E/rho) / a0.
double explicit_steps_estimate(const Scene& s) { return s.time.end_s / auto_macro_step(s); }

struct Counts {
    int runs = 0, diverged = 0, nonfinite = 0, skipped = 0, rejected_input = 0;
    double wall_max_s = 0;
};

void grid(IntegratorKind kind, double rtol, const std::vector<int>& node_counts, double end_s, Counts& c) {
    if (kind == IntegratorKind::richardson_euler)
        std::printf("\n#### richardson_euler at its automatic step, %g ms\n\n", end_s * 1e3);
    else
        std::printf("\n#### %s at rtol %g, %g ms\n\n", integrator_name(kind).c_str(), rtol, end_s * 1e3);
    std::printf("| N | nu m^2/s | speed m/min | status | steps | rejected | RHS | max bond strain | finite | wall s |\n"
                "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (int n : node_counts)
        for (double nu : {1.0, 10.0, 100.0})
            for (double v : {500.0, 1500.0, 2500.0}) {
                Scene s = grid_scene(n, nu, v, end_s);
                s.numerics.integrator = kind;
                if (kind != IntegratorKind::richardson_euler) s.numerics.rtol = rtol;
                const int needed = min_nodes_to_adhere(s);
                if (n < needed) {
                    ++c.rejected_input;
                    std::printf("| %d | %g | %g | rejected as input: fewer than the %d nodes that adhere | | | | | | |\n", n, nu, v,
                                needed);
                    continue;
                }
                const bool explicit_scheme = kind == IntegratorKind::gbs || kind == IntegratorKind::dop853 ||
                                             kind == IntegratorKind::richardson_euler;
                if (explicit_scheme && explicit_steps_estimate(s) * n > kMaxExplicitNodeSteps) {
                    ++c.skipped;
                    std::printf("| %d | %g | %g | skipped: about %.1e stability-bound steps | | | | | | |\n", n, nu, v,
                                explicit_steps_estimate(s));
                    continue;
                }
                Watch w;
                const RunResult r = simulate(s, {&w});
                ++c.runs;
                c.diverged += r.status == "diverged";
                c.nonfinite += !w.finite;
                c.wall_max_s = std::max(c.wall_max_s, r.wall_s);
                std::printf("| %d | %g | %g | %s | %ld | %ld | %ld | %.4f | %s | %.2f |%s\n", n, nu, v, r.status.c_str(), r.steps,
                            r.rejected_steps, r.rhs_evaluations, w.strain_max, w.finite ? "yes" : "**no**", r.wall_s,
                            r.status == "diverged" ? (" " + r.message).c_str() : "");
                std::fflush(stdout);
            }
}

void past_the_limit(double end_s) {
    std::printf("\n### richardson_euler at fixed steps around its stability bound (nu = 10 m^2/s, 1400 m/min, %g ms)\n\n"
                "The bound is the automatic step over its safety factor (the extrapolated polynomial's real stability\n"
                "limit over the chain's fastest decay rate). A step past the real limit must end the run as\n"
                "`diverged`, naming the time and the node, with no non-finite value in any sample.\n\n"
                "| N | step / bound | step s | status | samples | finite | time of the end s | message |\n"
                "| --- | --- | --- | --- | --- | --- | --- | --- |\n",
                end_s * 1e3);
    for (int n : {10, 40, 160}) {
        const Scene base = grid_scene(n, 10.0, 1400.0, end_s);
        const double bound_s = auto_macro_step(base) / base.numerics.step_safety;
        for (double factor : {0.8, 1.0, 1.1, 1.25, 1.5, 2.0, 4.0, 30.0}) {
            Scene s = base;
            s.numerics.integrator = IntegratorKind::richardson_euler;
            s.numerics.macro_step_s = factor * bound_s;
            // Output instants are step ends: samples a whole number of steps apart, so that no
            // sample shortens a step (at N = 10 the longest steps are longer than 0.1 ms).
            s.time.sample_interval_s = s.numerics.macro_step_s * std::ceil(1e-4 / s.numerics.macro_step_s);
            Watch w;
            const RunResult r = simulate(s, {&w});
            std::printf("| %d | %g | %.3g | %s | %ld | %s | %.6g | %s |\n", n, factor, s.numerics.macro_step_s, r.status.c_str(),
                        w.samples, w.finite ? "yes" : "**no**", r.t_end_s, r.message.c_str());
            std::fflush(stdout);
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    const std::string which = argc > 1 ? argv[1] : "12";
    const double end_s = which.find("quick") != std::string::npos ? 0.005 : 0.02;
    std::printf("opendraw numerical stability report (one core; bench/stability.cpp)\n");
    if (which.find('1') != std::string::npos) {
        std::printf("\n### The grid: N x nu x speed, from the initial web\n");
        const std::vector<int> all = {10, 20, 40, 80, 160, 320, 640};
        struct Case {
            IntegratorKind kind;
            double rtol;
        };
        const std::vector<Case> cases = {{IntegratorKind::seulex, 1e-6},
                                         {IntegratorKind::seulex, 1e-3},
                                         {IntegratorKind::rkc, 1e-5},
                                         {IntegratorKind::gbs, 1e-5},
                                         {IntegratorKind::dop853, 1e-5},
                                         {IntegratorKind::rodas, 1e-6},
                                         {IntegratorKind::richardson_euler, 0}};
        std::vector<std::pair<std::string, Counts>> summary;
        for (const Case& k : cases) {
            Counts c;
            grid(k.kind, k.rtol, all, end_s, c);
            char name[64];
            if (k.kind == IntegratorKind::richardson_euler)
                std::snprintf(name, sizeof name, "richardson_euler (auto step)");
            else
                std::snprintf(name, sizeof name, "%s at rtol %g", integrator_name(k.kind).c_str(), k.rtol);
            summary.emplace_back(name, c);
        }
        std::printf("\n#### Summary of the grid\n\n| integrator | runs | diverged | non-finite samples | skipped (explicit, too many steps) |"
                    " rejected as input | longest run s |\n| --- | --- | --- | --- | --- | --- | --- |\n");
        for (const auto& [name, c] : summary)
            std::printf("| %s | %d | %d | %d | %d | %d | %.1f |\n", name.c_str(), c.runs, c.diverged, c.nonfinite, c.skipped,
                        c.rejected_input, c.wall_max_s);
    }
    if (which.find('2') != std::string::npos) past_the_limit(end_s);
    return 0;
}
