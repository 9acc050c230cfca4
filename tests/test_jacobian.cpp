// The web's analytic Jacobian (OpenDrawSystem::second_order_jacobian, which seulex uses): against
// central differences of the derivative on a running web, and seulex with it against seulex with
// the differenced one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <vector>

#include "integrate/banded.hpp"
#include "model/model.hpp"
#include "model/open_draw_system.hpp"
#include "sim/simulation.hpp"

using namespace opendraw;

namespace {

// A web 20 ms into the Fig 8 run, with a pulsating gust on, so that every term has a part.
struct RunningWeb {
    Scene scene;
    Model model;
    WebState state;
    RunningWeb() {
        scene.numerics.nodes = 40;
        scene.forces.air_gust.speed_m_per_s = 20.0;
        scene.forces.air_gust.frequency_Hz = 30.0;
        scene.forces.air_gust.direction_deg = 70.0;
        scene.time.end_s = 0.02;
        scene.time.sample_interval_s = 0.01;
        RunOptions opts;
        opts.final_state = &state;
        simulate(scene, {}, opts);
        model = make_model(scene);
    }
};

}  // namespace

// Central differences over every q, v and roll angle, 1e-7 of each component's scale (a0, v2, the
// angle of a0 of arc). Truncation is then ~1e-14 of an entry and rounding ~1e-16 |a| / step; the
// differences are held to 1e-6 of each block's largest entry, where a missing term would show:
// the smallest ones (bending, air, gust) are 1e-4 to 1e-2 of the Kelvin-Voigt entries in K, and
// checked alone at 1e-7 in test_forces.cpp.
TEST(WebJacobian, MatchesCentralDifferencesOfTheDerivative) {
    RunningWeb web;
    OpenDrawSystem sys(web.model, web.state);
    const double t = web.state.t;
    const Eigen::VectorXd y = web.state.y;
    const SecondOrderStructure s = sys.second_order_structure();
    BandMatrix K, C;
    std::vector<Eigen::VectorXd> other;
    ASSERT_TRUE(sys.second_order_jacobian(t, y, K, C, other));
    const int n = static_cast<int>(s.v.size());
    ASSERT_EQ(K.size(), n);
    ASSERT_EQ(other.size(), s.other.size());
    const Eigen::VectorXd scales = sys.state_scales(y);
    auto column = [&](int j) {
        const double h = 1e-7 * scales[j];
        Eigen::VectorXd yp = y, ym = y, fp, fm;
        yp[j] += h, ym[j] -= h;
        sys.derivative(t, yp, fp);
        sys.derivative(t, ym, fm);
        Eigen::VectorXd col(n);
        for (int r = 0; r < n; ++r) col[r] = (fp[s.v[r]] - fm[s.v[r]]) / (2 * h);
        return col;
    };
    for (auto [block, columns, name] : {std::tuple{&K, &s.q, "K"}, std::tuple{&C, &s.v, "C"}}) {
        std::vector<Eigen::VectorXd> fd(n);
        double largest = 0;
        for (int b = 0; b < n; ++b) fd[b] = column((*columns)[b]), largest = std::max(largest, fd[b].cwiseAbs().maxCoeff());
        double worst = 0;
        for (int b = 0; b < n; ++b)
            for (int r = 0; r < n; ++r) {
                const bool in_band = r - b <= block->lower() && b - r <= block->upper();
                const double an = in_band ? block->at(r, b) : 0.0;
                if (!in_band) {
                    EXPECT_EQ(fd[b][r], 0.0) << name << " outside the band at " << r << ", " << b;
                }
                worst = std::max(worst, std::abs(an - fd[b][r]));
                EXPECT_NEAR(an, fd[b][r], 1e-6 * largest) << name << "(" << r << ", " << b << ")";
            }
        std::printf("%s: largest entry %.3e, worst difference %.2e\n", name, largest, worst);
    }
    for (std::size_t o = 0; o < s.other.size(); ++o) {
        const Eigen::VectorXd fd = column(s.other[o]);
        const double largest = fd.cwiseAbs().maxCoeff();
        ASSERT_GT(largest, 0.0);
        EXPECT_LT((other[o] - fd).cwiseAbs().maxCoeff(), 1e-6 * largest) << "roll angle column " << o;
        std::printf("roll angle %zu: largest entry %.3e, worst difference %.2e\n", o, largest,
                    (other[o] - fd).cwiseAbs().maxCoeff());
    }
}

// The Jacobian replaces 24 derivative calls (the banded differences) with one pass of the force
// terms. Through releases and attaches seulex must then reach the same solution (within its
// tolerance) with fewer derivative calls.
TEST(WebJacobian, SeulexWithItMatchesTheDifferencedRunThroughEvents) {
    RunningWeb web;
    Scene s = web.scene;
    s.forces.air_gust.speed_m_per_s = 0.0;
    s.numerics.integrator = IntegratorKind::seulex;
    s.numerics.rtol = 1e-7;
    s.time.end_s = 0.01;
    s.time.sample_interval_s = 1e-4;
    struct Eps final : Observer {
        std::vector<double> eps;
        void on_sample(const Snapshot& snap) override { eps.push_back(snap.eps_T); }
    } analytic, differenced;
    const RunResult a = simulate(s, {&analytic});
    RunOptions opts;
    opts.differenced_jacobian = true;
    const RunResult d = simulate(s, {&differenced}, opts);
    ASSERT_EQ(analytic.eps.size(), differenced.eps.size());
    double worst = 0;
    for (std::size_t i = 0; i < analytic.eps.size(); ++i) worst = std::max(worst, std::abs(analytic.eps[i] - differenced.eps[i]));
    std::printf("analytic: %ld steps, %ld derivative calls, %ld Jacobians; differenced: %ld steps, %ld calls, %ld "
                "Jacobians; max |eps_T difference| %.2e; releases %ld / %ld\n",
                a.steps, a.rhs_evaluations, a.jacobian_evaluations, d.steps, d.rhs_evaluations, d.jacobian_evaluations,
                worst, a.final_state.releases, d.final_state.releases);
    EXPECT_EQ(a.final_state.releases, d.final_state.releases);
    EXPECT_EQ(a.final_state.attachments, d.final_state.attachments);
    EXPECT_GT(a.final_state.releases, 10);
    // Both runs meet rtol 1e-7 in eps_T (its error is ~3e-8 on (b)); 1e-7 between them.
    EXPECT_LT(worst, 1e-7);
    // seulex renews an analytic Jacobian (it costs no derivative call) at every step but over
    // runs of steps of one length, for at most 3 of them; it keeps a differenced one (24 calls)
    // longer: with the analytic one, fewer calls in all.
    EXPECT_LE(a.jacobian_evaluations, a.steps);
    EXPECT_GE(3 * a.jacobian_evaluations, a.steps);
    EXPECT_LT(d.jacobian_evaluations, a.jacobian_evaluations);
    EXPECT_LT(a.rhs_evaluations, d.rhs_evaluations);
}

// The web's q and v are its x and y runs interleaved, which lets seulex gather and scatter them
// without index loads (SecondOrderStructure::interleaved); a layout that is not falls back to the
// indexed loops.
TEST(WebJacobian, TheWebsOrderInterleavesItsTwoRuns) {
    RunningWeb web;
    const OpenDrawSystem sys(web.model, web.state);
    EXPECT_TRUE(sys.second_order_structure().interleaved());
    SecondOrderStructure s{{2, 5, 3, 6, 4, 7}, {8, 11, 9, 12, 10, 13}, {0, 1}, 5, 5};
    EXPECT_TRUE(s.interleaved());
    s.q = {2, 3, 4, 5, 6, 7};  // node-major, x and y side by side
    EXPECT_FALSE(s.interleaved());
    s = {{2, 5, 3, 6, 4, 7}, {8, 11, 9, 12, 13, 10}, {}, 5, 5};  // v out of order
    EXPECT_FALSE(s.interleaved());
    s = {{0}, {1}, {}, 0, 0};  // one degree of freedom
    EXPECT_FALSE(s.interleaved());
    s = {{2, 4, 3, 5}, {6, 8, 7, 9}, {}, 3, 3};  // runs (2, 3), (4, 5), (6, 7), (8, 9): apart
    EXPECT_TRUE(s.interleaved());
    s = {{2, 3, 3, 4}, {6, 8, 7, 9}, {}, 3, 3};  // x's run (2, 3) and y's (3, 4) overlap
    EXPECT_FALSE(s.interleaved());
}
