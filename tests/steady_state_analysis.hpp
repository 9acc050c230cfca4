// Fig 8-9 steady state (nu = 30 m^2/s, 1400 m/min, draw 3%) against the continuum law P18 and
// the mass-continuity invariants P16. Shared by the fast (N = 40) and long (N = 160) suites.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "model/continuum_law.hpp"
#include "model/model.hpp"
#include "sim/simulation.hpp"

namespace opendraw::testing {

// Time averages over [t0, t1] of the bond strain and strain rate at fixed arc distance x from the
// release point. In the particle model the web leaves roll 1 at node 0 (it rides on the roll and
// the bond to node 1 is the first free span), so x is the arc length from node 0; each snapshot's
// per-bond values sit at the bond midpoints and are interpolated linearly onto a fixed grid.
// (Measuring from the last release angle phi1 instead shifts the discrete profile by up to a0:
// the first bond is born unstrained when its downstream node leaves the roll.)
class SteadyStateAverager final : public Observer {
public:
    SteadyStateAverager(double t0, double t1, double dx, int points)
        : t0_(t0), t1_(t1), dx_(dx), strain_(points, 0.0), rate_(points, 0.0), count_(points, 0) {}

    void on_sample(const Snapshot& s) override {
        if (s.t_s < t0_ || s.t_s > t1_) return;
        eps_T_sum_ += s.eps_T;
        length_sum_ += s.web_length_m;
        ++samples_;
        std::vector<double> xs, es, rs;
        for (int j = 0; j + 1 < s.nodes; ++j) {
            xs.push_back(0.5 * (s.arc_m[j] + s.arc_m[j + 1]));
            es.push_back(s.strain[j]);
            rs.push_back(s.strain_rate_per_s[j]);
        }
        for (std::size_t k = 0; k < strain_.size(); ++k) {
            const double x = k * dx_;
            if (x < xs.front() || x > xs.back()) continue;
            const auto it = std::upper_bound(xs.begin(), xs.end(), x);
            const std::size_t hi = std::min<std::size_t>(it - xs.begin(), xs.size() - 1), lo = hi - 1;
            const double w = (x - xs[lo]) / (xs[hi] - xs[lo]);
            strain_[k] += es[lo] + w * (es[hi] - es[lo]);
            rate_[k] += rs[lo] + w * (rs[hi] - rs[lo]);
            ++count_[k];
        }
    }
    void on_release(double t, double) override {
        if (t < t0_ || t > t1_) return;
        if (releases_ == 0) first_release_ = t;
        last_release_ = t;
        ++releases_;
    }
    void on_attach(double t) override {
        if (t >= t0_ && t <= t1_) ++attachments_;
    }

    double mean_eps_T() const { return eps_T_sum_ / samples_; }
    double mean_length() const { return length_sum_ / samples_; }
    double mean_release_interval() const { return (last_release_ - first_release_) / (releases_ - 1); }
    long releases() const { return releases_; }
    long attachments() const { return attachments_; }
    // Grid points covered by every sample (the ends of the web move a little with the phase).
    bool covered(std::size_t k) const { return count_[k] == samples_; }
    double strain_at(std::size_t k) const { return strain_[k] / count_[k]; }
    double rate_at(std::size_t k) const { return rate_[k] / count_[k]; }
    std::size_t points() const { return strain_.size(); }
    double dx() const { return dx_; }

private:
    double t0_, t1_, dx_;
    std::vector<double> strain_, rate_;
    std::vector<long> count_;
    double eps_T_sum_ = 0, length_sum_ = 0;
    long samples_ = 0, releases_ = 0, attachments_ = 0;
    double first_release_ = 0, last_release_ = 0;
};

inline Scene fig8_scene(int nodes, IntegratorKind integrator = IntegratorKind::richardson_euler) {
    Scene s;
    s.name = "fig8";
    s.web.viscosity_m2_per_s = 30.0;
    s.machine.speed_m_per_s = 1400.0 / 60.0;
    s.machine.draw = 0.03;
    s.numerics.nodes = nodes;
    s.numerics.integrator = integrator;
    s.numerics.rtol = 1e-6;
    s.time.end_s = 1.0;
    s.time.sample_interval_s = 2e-5;  // ~16 samples per release interval at N = 40
    return s;
}


// The checks on any steady-state scene that runs to 1 s (averages over 0.5-1 s).
inline void check_fig8_steady_state(const Scene& scene) {
    const int nodes = scene.numerics.nodes;
    const Model model = make_model(scene);
    SteadyStateAverager avg(0.5, 1.0, 0.5e-3, 700);
    const RunResult r = simulate(scene, {&avg});
    ASSERT_NE(r.status, "diverged") << r.message;

    const double v2 = model.speed_m_per_s, v1 = v2 / (1 + model.draw);
    const double k = (model.youngs_modulus_Pa / model.density_kg_per_m3 - v2 * v2) / (model.viscosity_m2_per_s * v2);
    const ContinuumLaw c = ContinuumLaw::of(scene, avg.mean_length());  // P18
    std::printf("N=%d: %ld steps, %.1f s wall; mean eps_T %.6f, mean web length %.4f m, k = %.2f 1/m\n", nodes,
                r.steps, r.wall_s, avg.mean_eps_T(), avg.mean_length(), k);

    // Mean total strain equals the draw (Sec 2.8, Eq. 17 with a stationary node count).
    EXPECT_NEAR(avg.mean_eps_T(), model.draw, 2e-4);

    // Strain profile against P18 over the whole span the web covers at every instant.
    double worst = 0, worst_x = 0, worst_rate = 0, worst_rate_x = 0;
    int compared = 0;
    for (std::size_t i = 0; i < avg.points(); ++i) {
        if (!avg.covered(i)) continue;
        const double x = i * avg.dx();
        const double err = std::abs(avg.strain_at(i) - c.strain(x));
        if (err > worst) worst = err, worst_x = x;
        const double rate_err = std::abs(avg.rate_at(i) - c.strain_rate_per_s(x));
        if (rate_err > worst_rate) worst_rate = rate_err, worst_rate_x = x;
        ++compared;
    }
    std::printf("N=%d: strain vs P18 at %d points: max |diff| %.2e at x = %.4f m\n", nodes, compared, worst, worst_x);
    std::printf("N=%d: strain rate vs continuum: max |diff| %.3f 1/s at x = %.4f m (peak rate %.2f 1/s, %.1f%%)\n",
                nodes, worst_rate, worst_rate_x, c.strain_rate_per_s(0), 100 * worst_rate / c.strain_rate_per_s(0));
    EXPECT_GT(compared, 300);
    EXPECT_LT(worst, 6e-4);
    // Strain-rate tolerance: the continuum form takes the material speed as v1 where it is
    // v1 (1 + eps), a relative error up to the draw; linear interpolation between bond midpoints
    // adds (k a0)^2 / 8 of the peak (second derivative of k e^{-kx} times a0^2 / 8).
    const double rate_tolerance = (model.draw + std::pow(k * model.a0, 2) / 8.0) * c.strain_rate_per_s(0);
    std::printf("N=%d: strain-rate tolerance %.3f 1/s\n", nodes, rate_tolerance);
    EXPECT_LT(worst_rate, rate_tolerance);

    // P16: release interval a0 / v1 and releases balancing attachments.
    const double expected_interval = model.a0 / v1;
    const double rel_interval = std::abs(avg.mean_release_interval() / expected_interval - 1);
    std::printf("N=%d: mean release interval %.6e s vs a0/v1 %.6e s (rel %.2e); releases %ld, attachments %ld\n",
                nodes, avg.mean_release_interval(), expected_interval, rel_interval, avg.releases(),
                avg.attachments());
    EXPECT_LT(rel_interval, 2e-3);
    EXPECT_LT(std::abs(avg.releases() - avg.attachments()), 0.01 * avg.releases());
}

inline void check_fig8_steady_state(int nodes, IntegratorKind integrator = IntegratorKind::richardson_euler) {
    check_fig8_steady_state(fig8_scene(nodes, integrator));
}

}  // namespace opendraw::testing
