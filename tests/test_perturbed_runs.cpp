// Perturbations in whole runs (Sec 3.3): each acts on the web the way the paper describes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "sim/simulation.hpp"

using namespace opendraw;

namespace {

struct EpsTRecorder final : Observer {
    std::vector<double> t, eps, y_mid;
    void on_sample(const Snapshot& s) override {
        t.push_back(s.t_s);
        eps.push_back(s.eps_T);
        y_mid.push_back(s.y_m[s.nodes / 2]);
    }
    double mean(double t0, double t1) const {
        double sum = 0;
        int n = 0;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] >= t0 && t[i] <= t1) sum += eps[i], ++n;
        return sum / n;
    }
    double max(double t0, double t1) const {
        double m = -1;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] >= t0 && t[i] <= t1) m = std::max(m, eps[i]);
        return m;
    }
};

Scene base(double end_s) {
    Scene s;
    s.web.viscosity_m2_per_s = 30.0;  // settles within ~0.1 s (Fig 8)
    s.time.end_s = end_s;
    s.time.sample_interval_s = 1e-4;
    return s;
}

}  // namespace

TEST(PerturbedRun, SofterWebEnteringAtRoll1RaisesTheStrainOnceItArrives) {
    // Fig 13: a 15% softer web enters at t = 0.15 s; it needs the transfer time (~10 ms) to reach roll 2.
    Scene s = base(0.2);
    s.perturbations.push_back({PerturbedQuantity::youngs_modulus, RampShape::step, 0.15, 1.0, 0.0, 0.85});
    EpsTRecorder rec;
    simulate(s, {&rec});
    const double before = rec.mean(0.12, 0.15), early = rec.max(0.15, 0.152), after = rec.max(0.16, 0.2);
    std::printf("eps_T: mean before %.5f, max in the first 2 ms %.5f, max after 10 ms %.5f\n", before, early, after);
    EXPECT_NEAR(before, 0.03, 3e-4);
    EXPECT_LT(early, before + 5e-4);  // the soft material has not reached roll 2 yet
    EXPECT_GT(after, before + 2e-3);  // the surge of Fig 13
}

TEST(PerturbedRun, RaisedDrawRaisesTheSteadyStrainToTheNewDraw) {
    // Fig 16: the steady strain follows the draw (mass continuity, Eq. 17).
    Scene s = base(0.35);
    s.perturbations.push_back({PerturbedQuantity::draw, RampShape::step, 0.15, 1.0, 0.0, 0.035 / 0.03});
    EpsTRecorder rec;
    simulate(s, {&rec});
    std::printf("eps_T: mean 0.1-0.15 s %.5f, mean 0.3-0.35 s %.5f\n", rec.mean(0.1, 0.15), rec.mean(0.3, 0.35));
    EXPECT_NEAR(rec.mean(0.1, 0.15), 0.03, 3e-4);
    EXPECT_NEAR(rec.mean(0.3, 0.35), 0.035, 3e-4);
}

TEST(PerturbedRun, AirGustAcrossTheWebDeflectsIt) {
    // P12: a steady 20 m/s gust blowing in +y pushes the middle of the web up.
    Scene s = base(0.12);
    s.forces.air_gust.speed_m_per_s = 20.0;
    s.forces.air_gust.direction_deg = 90.0;
    s.forces.air_gust.start_s = 0.1;
    EpsTRecorder calm, gust;
    Scene c = s;
    c.forces.air_gust.speed_m_per_s = 0.0;
    simulate(c, {&calm});
    simulate(s, {&gust});
    // t = 0.0999 s, before the gust: the same web to rounding. Not to the bit: the gust's input
    // in time takes the integrator's df/dt path, whose rounding differs with -march=native's
    // fused multiply-adds (1 ulp apart at 11 ms, 3.5e-12 m here; a calm run given a no-op
    // perturbation in time matches the gust run to the bit). The gust moves the mid-web 1.6e-2 m.
    EXPECT_NEAR(gust.y_mid[999], calm.y_mid[999], 1e-9);
    std::printf("mid-web y at 0.12 s: calm %.6f m, gust %.6f m\n", calm.y_mid.back(), gust.y_mid.back());
    EXPECT_GT(gust.y_mid.back(), calm.y_mid.back() + 1e-4);
}
