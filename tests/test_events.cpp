// Release and attach (P14, P15), Lagrangian material (P6), perturbation envelopes (Sec 3.3),
// break and divergence handling, and an allocation-free force loop.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <utility>

#include "boundary/events.hpp"
#include "boundary/rolls.hpp"
#include "cli_helpers.hpp"
#include "integrate/richardson_euler.hpp"
#include "model/initial_state.hpp"
#include "model/open_draw_system.hpp"
#include "sim/simulation.hpp"

using namespace opendraw;

// Counts heap allocations so a test can assert that the force loop makes none. (GCC cannot see
// that these replacements pair malloc with free and warns.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
    ++g_allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

TEST(Perturbation, EnvelopesRampInHoldAndRampOut) {
    EXPECT_EQ(envelope(RampShape::step, 5, 3, 0, 4.99), 0.0);
    EXPECT_EQ(envelope(RampShape::step, 5, 3, 0, 5.0), 1.0);
    EXPECT_EQ(envelope(RampShape::step, 5, 3, 0, 8.0), 0.0);
    EXPECT_DOUBLE_EQ(envelope(RampShape::linear, 5, 6, 2, 6.0), 0.5);
    EXPECT_DOUBLE_EQ(envelope(RampShape::linear, 5, 6, 2, 9.0), 1.0);
    EXPECT_DOUBLE_EQ(envelope(RampShape::linear, 5, 6, 2, 12.0), 0.5);
    EXPECT_EQ(envelope(RampShape::linear, 5, 6, 2, 13.0), 0.0);
    // Fig 15: g = g0 e^{tau (t - t_i)} reaching 1.15 g0 at t_f = t_i + 2 s.
    const double tau = std::log(1.15) / 2.0;
    for (double t : {5.0, 5.5, 6.3, 7.0}) {
        const double s = envelope(RampShape::exponential, 5, 6, 2, t);
        EXPECT_NEAR(multiplier_at(RampShape::exponential, 1.15, s), std::exp(tau * (t - 5)), 1e-12);
    }
    EXPECT_DOUBLE_EQ(multiplier_at(RampShape::linear, 0.85, 1.0), 0.85);
}

TEST(Release, NewNodeIsOneChordUpstreamAndTheOldOneLeavesWithTheSurface) {  // P14
    const Scene scene;
    const Model m = make_model(scene);
    WebState s = make_initial_state(m);
    const int n = s.nodes();
    const double phi0 = s.y[kPhi0];
    release_from_roll1(m, s, 0.0);
    ASSERT_EQ(s.nodes(), n + 1);
    EXPECT_NEAR(s.y[kPhi0], phi0 + 2 * std::asin(m.a0 / (2 * m.r1)), 1e-15);
    const PackedLayout lay = s.layout();
    const Vec2 old0 = on_roll1(m.r1, phi0), new0 = on_roll1(m.r1, s.y[kPhi0]);
    EXPECT_NEAR(s.y[lay.x()], old0.x, 1e-15);
    EXPECT_NEAR(std::hypot(new0.x - old0.x, new0.y - old0.y), m.a0, 1e-14);  // unstrained new bond
    const Vec2 v = roll1_surface_velocity(m.v1_at(0.0), phi0);
    EXPECT_NEAR(s.y[lay.vx()], v.x, 1e-12);
    EXPECT_NEAR(s.y[lay.vy()], v.y, 1e-12);
    EXPECT_DOUBLE_EQ(s.phi1_rad, phi0);
    EXPECT_EQ(s.releases, 1);
}

TEST(Material, PerturbedMaterialEntersAtRoll1AndTravelsWithTheWeb) {  // P6
    Scene scene;
    scene.perturbations.push_back({PerturbedQuantity::youngs_modulus, RampShape::step, 0.001, 1.0, 0.0, 0.85});
    scene.perturbations.push_back({PerturbedQuantity::grammage, RampShape::step, 0.001, 1.0, 0.0, 1.15});
    const Model m = make_model(scene);
    WebState s = make_initial_state(m);
    release_from_roll1(m, s, 0.0005);  // before the perturbation
    release_from_roll1(m, s, 0.0015);  // during it
    EXPECT_DOUBLE_EQ(s.bond_modulus[0], 0.85 * 3.5e7);
    EXPECT_DOUBLE_EQ(s.node_density[0], 1.15 * 1176);
    EXPECT_DOUBLE_EQ(s.bond_modulus[1], 3.5e7);
    EXPECT_DOUBLE_EQ(s.node_density[1], 1176);
    for (std::size_t j = 1; j < s.bond_modulus.size(); ++j) EXPECT_DOUBLE_EQ(s.bond_modulus[j], 3.5e7);
}

TEST(Attach, NodeInsideRoll2BecomesTheEndNodeAndDownstreamNodesAreDropped) {  // P15
    const Scene scene;
    const Model m = make_model(scene);
    WebState s = make_initial_state(m);
    OpenDrawSystem sys(m, s);
    const int n = s.nodes();
    const PackedLayout lay = s.layout();
    const int node = n - 4;  // push a free node just inside roll 2
    const double dx = s.y[lay.x() + node - 1] - m.L, dy = s.y[lay.y() + node - 1];
    const double d = std::hypot(dx, dy);
    s.y[lay.x() + node - 1] = m.L + dx * 0.999 * m.r2 / d;
    s.y[lay.y() + node - 1] = dy * 0.999 * m.r2 / d;
    Eigen::VectorXd f;
    sys.derivative(0.0, s.y, f);
    ASSERT_EQ(sys.probe().attach_node, node);
    ASSERT_TRUE(sys.apply_events(0.0));
    EXPECT_EQ(s.nodes(), node + 1);
    EXPECT_NEAR(s.y[kPsiEnd], std::atan2(dy, dx), 1e-12);
    EXPECT_EQ(s.attachments, 1);
    EXPECT_EQ(static_cast<int>(s.bond_modulus.size()), node);
}

// P15 under boundary.take_up: last_node (issue 24): a free node inside roll 2 that is not the last
// one stays free (no event, and its graze is not sought), and when the last free node comes within
// r2 it attaches and exactly one node is dropped (the previously attached one).
TEST(Attach, UnderLastNodeOnlyTheLastFreeNodeAttachesAndOneNodeIsDropped) {  // P15
    Scene scene;
    scene.boundary.take_up = TakeUp::last_node;
    const Model m = make_model(scene);
    WebState s = make_initial_state(m);
    OpenDrawSystem sys(m, s);
    const int n = s.nodes();
    const PackedLayout lay = s.layout();
    auto push_inside = [&](int node) {
        const double dx = s.y[lay.x() + node - 1] - m.L, dy = s.y[lay.y() + node - 1];
        const double d = std::hypot(dx, dy);
        s.y[lay.x() + node - 1] = m.L + dx * 0.999 * m.r2 / d;
        s.y[lay.y() + node - 1] = dy * 0.999 * m.r2 / d;
        return std::atan2(dy, dx);
    };
    push_inside(n - 4);
    Eigen::VectorXd f;
    sys.derivative(0.0, s.y, f);
    EXPECT_EQ(sys.probe().attach_node, -1);
    EXPECT_FALSE(sys.event_pending());
    EXPECT_LT(sys.event_margin(), 0.0);
    EXPECT_FALSE(sys.apply_events(0.0));
    EXPECT_EQ(s.nodes(), n);
    const double psi = push_inside(n - 2);
    sys.derivative(0.0, s.y, f);
    ASSERT_EQ(sys.probe().attach_node, n - 2);
    ASSERT_TRUE(sys.apply_events(0.0));
    EXPECT_EQ(s.nodes(), n - 1);
    EXPECT_NEAR(s.y[kPsiEnd], psi, 1e-12);
    EXPECT_EQ(s.attachments, 1);
    // The node pushed inside roll 2 earlier is still free (now next to the last free node).
    sys.derivative(0.0, s.y, f);
    EXPECT_EQ(sys.probe().attach_node, -1);
}

// A node that grazes roll 2 between two step ends, outside at both (P15 inside a step): its
// path is the chord between two points 0.1 mm outside the roll, at angles 0.05 rad apart (the
// chord's middle is 0.11 mm inside) or 0.02 rad apart (the whole chord stays outside).
TEST(Attach, AGrazeBetweenStepEndsIsFoundOnTheNodesPath) {
    const Scene scene;
    const Model m = make_model(scene);
    WebState s = make_initial_state(m);
    const OpenDrawSystem sys(m, s);
    const PackedLayout lay = s.layout();
    const int i = lay.free_nodes - 3;
    const double H = 1e-4, R = m.r2 + 1e-4;
    for (auto [spread, inside] : {std::pair{0.05, true}, std::pair{0.02, false}}) {
        Eigen::VectorXd y0 = s.y, y1 = s.y;
        const double a = 2.0 - 0.5 * spread, b = 2.0 + 0.5 * spread;
        y0[lay.x() + i] = m.L + R * std::cos(a), y0[lay.y() + i] = R * std::sin(a);
        y1[lay.x() + i] = m.L + R * std::cos(b), y1[lay.y() + i] = R * std::sin(b);
        // Velocities along the chord: the Hermite path is the chord itself.
        for (Eigen::VectorXd* y : {&y0, &y1}) {
            (*y)[lay.vx() + i] = (y1[lay.x() + i] - y0[lay.x() + i]) / H;
            (*y)[lay.vy() + i] = (y1[lay.y() + i] - y0[lay.y() + i]) / H;
        }
        const double s_in = sys.event_inside_step(H, y0, y1);
        if (inside) {
            EXPECT_NEAR(s_in, 0.5, 1e-6);  // the deepest point, the chord's middle
        } else {
            EXPECT_EQ(s_in, -1.0);
        }
    }
}

// The web's derivative depends on t only through the roll speeds and the gust (seulex skips
// df/dt otherwise): a modulus drop travels with the material, a speed ramp and a gust do not.
TEST(System, DependsOnTimeOnlyThroughSpeedDrawAndGust) {
    auto depends = [](const Scene& scene) {
        const Model m = make_model(scene);
        WebState s = make_initial_state(m);
        return OpenDrawSystem(m, s).depends_on_time();
    };
    Scene scene;
    EXPECT_FALSE(depends(scene));
    scene.perturbations.push_back({PerturbedQuantity::youngs_modulus, RampShape::step, 0.001, 0.01, 0.0, 0.85});
    EXPECT_FALSE(depends(scene));
    for (PerturbedQuantity q : {PerturbedQuantity::machine_speed, PerturbedQuantity::draw}) {
        Scene ramped = scene;
        ramped.perturbations.push_back({q, RampShape::linear, 0.001, 0.01, 0.002, 1.05});
        EXPECT_TRUE(depends(ramped));
    }
    Scene gusty = scene;
    gusty.forces.air_gust.speed_m_per_s = 10.0;
    EXPECT_TRUE(depends(gusty));
}

// Root finding on an interpolant asks the margins alone (event_margin_at): computed from the end
// nodes' three-node frames, they must be those of the whole derivative to the bit, or located
// events would move. States of a settled run whose first free node is pulled off roll 1 and
// whose last is pushed towards roll 2's centre by steps, so that every condition is seen both
// short of and past its threshold.
TEST(System, MarginsFromTheEndNodesEqualThoseOfTheWholeDerivative) {
    Scene scene;
    scene.numerics.nodes = 40;
    scene.time.end_s = 0.02;
    scene.adhesion.roll2_N_per_m = 40.0;  // finite: roll 2's release condition is live too
    const Model m = make_model(scene);
    WebState s;
    RunOptions opts;
    opts.final_state = &s;
    simulate(scene, {}, opts);
    OpenDrawSystem sys(m, s);
    const int k = s.nodes() - 2;
    const PackedLayout lay{k};
    Eigen::VectorXd f, work;
    int past[2] = {0, 0};  // states with an event pending, and without
    for (double d : {0.0, 2e-6, 1e-5, 5e-5, 2e-4, 1e-3}) {
        Eigen::VectorXd y = s.y;
        const double x1 = y[lay.x()], y1 = y[lay.y()], r1 = std::hypot(x1, y1);
        y[lay.x()] += d * x1 / r1, y[lay.y()] += d * y1 / r1;  // radially off roll 1
        const int last = k - 1;
        const double ex = y[lay.x() + last] - m.L, ey = y[lay.y() + last], re = std::hypot(ex, ey);
        y[lay.x() + last] -= d * ex / re, y[lay.y() + last] -= d * ey / re;  // towards roll 2's centre
        sys.derivative(0.02, y, f);
        const double whole = sys.event_margin();
        const bool whole_pending = sys.event_pending();
        EXPECT_EQ(sys.event_margin_at(0.02, y, work), whole) << "shift " << d;
        EXPECT_EQ(sys.event_pending(), whole_pending) << "shift " << d;
        ++past[whole_pending ? 0 : 1];
    }
    EXPECT_GT(past[0], 0);
    EXPECT_GT(past[1], 0);
}

TEST(System, ForceLoopAndStepperAllocateNothingPerStep) {
    const Scene scene;
    const Model m = make_model(scene);
    WebState s = make_initial_state(m);
    OpenDrawSystem sys(m, s);
    RichardsonEuler stepper(3);
    Eigen::VectorXd f;
    sys.derivative(0.0, s.y, f);
    stepper.step(sys, 0.0, s.y, f, 1e-7);  // sizes its buffers once
    sys.derivative(1e-7, s.y, f);
    const long before = g_allocations.load();
    double t = 1e-7;
    for (int i = 0; i < 200; ++i) {
        stepper.step(sys, t, s.y, f, 1e-7);
        t += 1e-7;
        sys.derivative(t, s.y, f);
    }
    EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(Run, BreakStrainSetsStatusAndTimeAndCanStopTheRun) {
    Scene scene;
    scene.web.break_strain = 0.02;  // crossed within the first milliseconds as the draw builds up
    scene.time.end_s = 0.02;
    scene.time.sample_interval_s = 1e-3;
    RunResult r = simulate(scene, {});
    EXPECT_EQ(r.status, "break");
    EXPECT_GT(r.break_time_s, 0.0);
    EXPECT_LT(r.t_end_s, 0.02);
    EXPECT_NEAR(r.t_end_s, r.break_time_s, 1e-12);
    scene.time.stop_at_break = false;
    r = simulate(scene, {});
    EXPECT_EQ(r.status, "break");
    EXPECT_DOUBLE_EQ(r.t_end_s, 0.02);
}

TEST(Run, DivergenceEndsWithExitThreeNamingTimeAndNodeAndNoNaNWritten) {
    using namespace opendraw::testing;
    const auto dir = scratch_dir("diverge");
    // A macro step 20x past the stability limit. The break check is switched off: an unstable
    // mode first shows as a strain above the break strain, and the run would stop there.
    write_text(dir / "s.yaml",
               "name: d\nnumerics:\n  integrator: richardson_euler\n  macro_step_s: 2.0e-5\ntime:\n  end_s: 0.01\n  sample_interval_s: 1.0e-4\n"
               "  stop_at_break: false\n");
    const CommandResult r = run_opendraw(dir, "run s.yaml --out o");
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("numerical divergence at t = "), std::string::npos) << r.output;
    EXPECT_TRUE(r.output.find("node") != std::string::npos) << r.output;
    const std::string ts = read_text(dir / "o" / "timeseries.csv");
    for (const char* bad : {"nan", "inf"}) EXPECT_EQ(ts.find(bad), std::string::npos);
    EXPECT_NE(read_text(dir / "o" / "summary.json").find("\"status\": \"diverged\""), std::string::npos);
    std::filesystem::remove_all(dir);
}
