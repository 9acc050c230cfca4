// Runs of the shipped sweep files' cases for the Section 3 figure checks (tests/long_figures.cpp,
// tests/medium_figures.cpp), and the measures they share: a run's trace, and whether it recovered.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/loader.hpp"
#include "scene/sweep_loader.hpp"
#include "sim/simulation.hpp"

namespace opendraw::testing {

class Trace final : public Observer {
public:
    void on_sample(const Snapshot& s) override {
        t.push_back(s.t_s);
        eps_T.push_back(s.eps_T);
        phi1.push_back(s.phi1_deg);
        length.push_back(s.web_length_m);
    }
    double mean(const std::vector<double>& v, double t0, double t1) const {
        double sum = 0;
        int n = 0;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] >= t0 && t[i] <= t1) sum += v[i], ++n;
        return n ? sum / n : NAN;
    }
    double max(const std::vector<double>& v, double t0, double t1) const {
        double m = -1e300;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] >= t0 && t[i] <= t1) m = std::max(m, v[i]);
        return m;
    }
    std::vector<double> t, eps_T, phi1, length;
};

struct Outcome {
    RunResult result;
    Trace trace;
};

// Runs case `index` of scenes/<sweep>.sweep.yaml once, noiseless, under the paper's scheme: these
// checks show that it reproduces the paper's numbers (the shipped sweeps run the default integrator,
// the threshold figures as ensembles). `extra` overrides come after the sweep's own.
inline Outcome run_sweep_case(const std::string& sweep, int index, const std::vector<std::string>& extra = {}) {
    namespace fs = std::filesystem;
    const Sweep s = load_sweep((fs::path(OPENDRAW_SOURCE_DIR) / "scenes" / (sweep + ".sweep.yaml")).string());
    const auto run = std::find_if(s.runs.begin(), s.runs.end(), [&](const SweepRun& r) { return r.cell == index; });
    std::vector<std::string> sets;
    for (const std::string& set : run->sets)
        if (!set.starts_with("ensemble.")) sets.push_back(set);
    sets.insert(sets.end(), {"numerics.integrator=richardson_euler", "numerics.rtol=1e-6", "ensemble.members=1",
                             "ensemble.formation.cv=0", "ensemble.stop_at_verdict=false"});
    sets.insert(sets.end(), extra.begin(), extra.end());
    const Scene scene = load_scene(s.scene_path, sets);
    Outcome out;
    out.result = simulate(scene, {&out.trace});
    EXPECT_NE(out.result.status, "diverged") << out.result.message;
    return out;
}

// "Recovered": a steady state at the draw again. eps_T averaged over the run's last second is the
// draw to within 0.05 % strain (the 3 % +- 0.05 %; the release cycle moves eps_T by about
// +-0.1 % within a cycle, which the one-second mean removes), and the release point has settled:
// its means over the last two seconds agree within 0.2 deg. Whether it settled where it sat
// before the perturbation is a separate claim (`returned`): at 1600 m/min the model has a second
// steady state, at phi1 = -0.7 deg instead of 0.94 deg (docs/figures.md, "differs from the paper").
struct Recovery {
    double eps_tail, phi1_tail, phi1_prev, phi1_before, eps_peak;
    bool recovered() const { return std::abs(eps_tail - 0.03) <= 5e-4 && std::abs(phi1_tail - phi1_prev) < 0.2; }
    bool returned() const { return recovered() && std::abs(phi1_tail - phi1_before) < 0.2; }
};

inline Recovery recovery(const Outcome& o, double perturbation_start_s) {
    const double end = o.trace.t.back();
    Recovery r{o.trace.mean(o.trace.eps_T, end - 1, end), o.trace.mean(o.trace.phi1, end - 1, end),
               o.trace.mean(o.trace.phi1, end - 2, end - 1),
               o.trace.mean(o.trace.phi1, perturbation_start_s - 1, perturbation_start_s),
               o.trace.max(o.trace.eps_T, 0.1, end)};
    std::printf("end %.3g s: mean eps_T (last 1 s) %.5f, mean phi1 %.2f deg (second before %.2f, before the "
                "perturbation %.2f deg), peak eps_T %.4f, web %.3f m, %ld steps, %.0f s wall\n",
                end, r.eps_tail, r.phi1_tail, r.phi1_prev, r.phi1_before, r.eps_peak, o.trace.length.back(),
                o.result.steps, o.result.wall_s);
    return r;
}

}  // namespace opendraw::testing
