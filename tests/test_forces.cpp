// Force model checks (P7-P13): gradients of the potentials, momentum balance, dissipation,
// rotation invariance, and "a zero coefficient is not evaluated".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "forces/forces.hpp"
#include "model/model.hpp"

using namespace opendraw;

namespace {

// A small chain with its own buffers, bent and stretched a little, as in the draw.
struct Chain {
    int n;
    std::vector<double> x, y, vx, vy, fx, fy, dx, dy, len, moment;
    std::vector<double> lambda, damping, kappa_num, cvb, mass;
    double a0 = 0.01;

    explicit Chain(int n_, unsigned seed = 1) : n(n_), x(n), y(n), vx(n), vy(n), fx(n), fy(n), dx(n), dy(n), len(n), moment(n),
                                                 lambda(n), damping(n), kappa_num(n), cvb(n), mass(n) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        double ang = 0.3;
        for (int i = 0; i < n; ++i) {
            if (i > 0) {
                ang += 0.15 * u(rng);
                const double l = a0 * (1.0 + 0.02 * u(rng));
                x[i] = x[i - 1] + l * std::cos(ang);
                y[i] = y[i - 1] + l * std::sin(ang);
            }
            vx[i] = 20.0 + u(rng);
            vy[i] = u(rng);
            lambda[i] = 3.0e6 * (1.0 + 0.2 * u(rng));
            damping[i] = 1.0e3 * (1.0 + 0.2 * u(rng));
            kappa_num[i] = 5.0e-5 * (1.0 + 0.2 * u(rng));
            cvb[i] = 1.0e-6 * (1.0 + 0.2 * u(rng));
            mass[i] = 7e-3;
        }
    }
    WebFrame frame() {
        return WebFrame{n, x.data(), y.data(), vx.data(), vy.data(), dx.data(), dy.data(), len.data(), fx.data(), fy.data(), moment.data()};
    }
    void clear() {
        std::fill(fx.begin(), fx.end(), 0.0);
        std::fill(fy.begin(), fy.end(), 0.0);
    }
    // Internal forces (P7-P9) on all nodes.
    void internal(bool elastic = true, bool viscous = true) {
        clear();
        const WebFrame f = frame();
        compute_bond_geometry(f);
        add_kelvin_voigt(f, lambda.data(), damping.data(), a0);
        add_bending(f, kappa_num.data(), cvb.data(), elastic, viscous);
    }
};

double turn_angle(const Chain& c, int k) {
    const double d1x = c.x[k] - c.x[k - 1], d1y = c.y[k] - c.y[k - 1];
    const double d2x = c.x[k + 1] - c.x[k], d2y = c.y[k + 1] - c.y[k];
    return std::atan2(d1x * d2y - d1y * d2x, d1x * d2x + d1y * d2y);
}

// Central differences of V with respect to every coordinate; returns -grad V.
void check_against_potential(Chain& c, const std::function<double(Chain&)>& V, double rel_tol) {
    const std::vector<double> fx = c.fx, fy = c.fy;
    double scale = 0.0;
    for (int i = 0; i < c.n; ++i) scale = std::max({scale, std::abs(fx[i]), std::abs(fy[i])});
    const double h = 1e-7 * c.a0;
    for (int i = 0; i < c.n; ++i) {
        for (double* coord : {&c.x[i], &c.y[i]}) {
            const double keep = *coord;
            *coord = keep + h;
            const double vp = V(c);
            *coord = keep - h;
            const double vm = V(c);
            *coord = keep;
            const double minus_grad = -(vp - vm) / (2 * h);
            const double f = coord == &c.x[i] ? fx[i] : fy[i];
            EXPECT_NEAR(f, minus_grad, rel_tol * scale) << "node " << i;
        }
    }
}

}  // namespace

TEST(KelvinVoigt, ElasticPartIsMinusGradientOfSpringPotential) {  // P7, Eq. 5
    Chain c(7);
    std::fill(c.vx.begin(), c.vx.end(), 0.0);
    std::fill(c.vy.begin(), c.vy.end(), 0.0);
    c.internal(false, false);
    check_against_potential(c, [](Chain& ch) {
        double v = 0;
        for (int j = 0; j + 1 < ch.n; ++j) {
            const double l = std::hypot(ch.x[j + 1] - ch.x[j], ch.y[j + 1] - ch.y[j]);
            v += 0.5 * ch.lambda[j] * (l - ch.a0) * (l - ch.a0);
        }
        return v;
    }, 1e-6);
}

TEST(Bending, IsMinusGradientOfHalfKappaThetaSquaredAtFixedKappa) {  // P8, Eq. 7-8
    Chain c(8, 3);
    std::fill(c.lambda.begin(), c.lambda.end(), 0.0);  // bending alone
    std::fill(c.damping.begin(), c.damping.end(), 0.0);
    c.internal(true, false);
    // kappa_c = kappa_num / (l1 + l2) frozen at the base configuration.
    std::vector<double> kappa(c.n, 0.0);
    for (int k = 1; k + 1 < c.n; ++k) kappa[k] = c.kappa_num[k] / (c.len[k - 1] + c.len[k]);
    check_against_potential(c, [&](Chain& ch) {
        double v = 0;
        for (int k = 1; k + 1 < ch.n; ++k) v += 0.5 * kappa[k] * std::pow(turn_angle(ch, k), 2);
        return v;
    }, 1e-6);
}

TEST(Bending, KappaCarriesTheStrainOfEquation8) {  // kappa_c = E_c T^3 W / (12 a0 (1 + eps_c))
    const double E = 3.5e7, T = 1e-4, W = 8.6, a0 = 0.01, eps = 0.03;
    const double kappa_num = E * T * T * T * W / 6.0;  // as the system builds it
    const double l = a0 * (1 + eps);
    EXPECT_NEAR(kappa_num / (l + l), E * T * T * T * W / (12 * a0 * (1 + eps)), 1e-15);
}

TEST(InternalForces, SumToZeroAndCarryNoNetTorque) {
    Chain c(12, 5);
    c.internal();
    double sx = 0, sy = 0, torque = 0, scale = 0;
    for (int i = 0; i < c.n; ++i) {
        sx += c.fx[i], sy += c.fy[i];
        torque += c.x[i] * c.fy[i] - c.y[i] * c.fx[i];
        scale = std::max(scale, std::hypot(c.fx[i], c.fy[i]));
    }
    EXPECT_NEAR(sx, 0.0, 1e-12 * scale);
    EXPECT_NEAR(sy, 0.0, 1e-12 * scale);
    EXPECT_NEAR(torque, 0.0, 1e-12 * scale * 0.2);
}

TEST(Damping, NeverAddsEnergy) {  // P7 damping and P9 viscous bending dissipate
    std::mt19937 rng(11);
    std::normal_distribution<double> g(0.0, 5.0);
    for (int trial = 0; trial < 200; ++trial) {
        Chain c(9, trial + 100);
        for (int i = 0; i < c.n; ++i) c.vx[i] = g(rng), c.vy[i] = g(rng);
        std::fill(c.lambda.begin(), c.lambda.end(), 0.0);
        c.internal(false, true);  // damping and viscous bending only
        double power = 0;
        for (int i = 0; i < c.n; ++i) power += c.fx[i] * c.vx[i] + c.fy[i] * c.vy[i];
        EXPECT_LE(power, 1e-12);
    }
}

TEST(Damping, RigidMotionIsNotDamped) {  // P9: a web carried round a curve without deforming
    Chain c(10, 7);
    const double omega = 35.0, ux = 22.0, uy = -3.0;
    for (int i = 0; i < c.n; ++i) c.vx[i] = ux - omega * c.y[i], c.vy[i] = uy + omega * c.x[i];
    std::fill(c.lambda.begin(), c.lambda.end(), 0.0);
    c.internal(false, true);
    // Terms of b |v| ~ 1e3 N s/m * 20 m/s = 2e4 N cancel here; 1e-10 N is 5e-15 of that, i.e. rounding.
    for (int i = 0; i < c.n; ++i) {
        EXPECT_NEAR(c.fx[i], 0.0, 1e-10);
        EXPECT_NEAR(c.fy[i], 0.0, 1e-10);
    }
    // A deformation rate of only 1e-3 m/s on one node is seen at once.
    c.vy[4] += 1e-3;
    c.internal(false, true);
    EXPECT_GT(std::abs(c.fy[4]), 1e-4);
}

TEST(InternalForces, InvariantUnderRigidRotation) {
    Chain a(11, 9), b = a;
    const double q = 1.234, cq = std::cos(q), sq = std::sin(q);
    for (int i = 0; i < b.n; ++i) {
        b.x[i] = cq * a.x[i] - sq * a.y[i], b.y[i] = sq * a.x[i] + cq * a.y[i];
        b.vx[i] = cq * a.vx[i] - sq * a.vy[i], b.vy[i] = sq * a.vx[i] + cq * a.vy[i];
    }
    a.internal();
    b.internal();
    for (int i = 0; i < a.n; ++i) {
        const double scale = std::hypot(a.fx[i], a.fy[i]) + 1e-9;
        EXPECT_NEAR(b.fx[i], cq * a.fx[i] - sq * a.fy[i], 1e-10 * scale + 1e-12);
        EXPECT_NEAR(b.fy[i], sq * a.fx[i] + cq * a.fy[i], 1e-10 * scale + 1e-12);
    }
}

TEST(Contact, ActsOnlyInsideTheContactRadius) {  // P13
    Chain c(3);
    c.clear();
    const double r = 0.675, A = 1000.0;
    c.x = {0.0, 0.995 * r, 0.0};
    c.y = {0.0, 0.0, 0.0};
    add_roll_contact(c.frame(), 0.0, 0.0, r, A, 0.99);
    EXPECT_EQ(c.fx[1], 0.0);
    c.x[1] = 0.98 * r;
    add_roll_contact(c.frame(), 0.0, 0.0, r, A, 0.99);
    EXPECT_NEAR(c.fx[1], A / r * std::exp(-0.98), 1e-9);  // radial, outward, Eq. 13
    EXPECT_EQ(c.fy[1], 0.0);
}

TEST(AirFriction, OpposesTheTangentWithEquation15Magnitude) {  // P11
    Chain c(3);
    c.clear();
    c.x = {0.0, 0.01, 0.02};
    c.y = {0.0, 0.0, 0.0};
    add_air_friction(c.frame(), 0.5);
    EXPECT_NEAR(c.fx[1], -0.5, 1e-15);
    EXPECT_EQ(c.fx[0], 0.0);  // ends are on the rolls
}

TEST(Gravity, FollowsEquation14) {  // P10
    Scene s;
    s.geometry.machine_angle_rad = 0.3;
    const Model m = make_model(s);
    EXPECT_NEAR(m.gravity_x, -9.81 * std::sin(0.3), 1e-12);
    EXPECT_NEAR(m.gravity_y, -9.81 * std::cos(0.3), 1e-12);
}

TEST(Model, ZeroCoefficientsSwitchTermsOff) {
    Scene s;
    EXPECT_TRUE(make_model(s).gravity);
    EXPECT_TRUE(make_model(s).air_friction);
    EXPECT_TRUE(make_model(s).contact);
    EXPECT_FALSE(make_model(s).gust_on);
    s.forces.gravity_m_per_s2 = 0.0;
    s.forces.air_viscosity_Pa_s = 0.0;
    s.machine.draw = 0.0;  // A of Eq. 13 is proportional to the draw
    s.forces.air_gust.speed_m_per_s = 0.0;
    const Model m = make_model(s);
    EXPECT_FALSE(m.gravity);
    EXPECT_FALSE(m.air_friction);
    EXPECT_FALSE(m.contact);
    EXPECT_FALSE(m.gust_on);
    s = Scene{};
    s.forces.bending = false;
    EXPECT_FALSE(make_model(s).bending);
}

// ---- Analytic Jacobians (forces/*_jacobian), term by term against central differences ----------

namespace {

// Compares J with central differences of the forces `apply` adds, over every node's x, y, vx, vy.
// Steps: 1e-7 a0 in position, 1e-6 of the speed in velocity. The truncation error is then about
// (1e-7)^2 of an entry, and rounding about 1e-16 |F| / step, under 1e-8 of the largest entry here;
// a sign or factor wrong in any one part of a term moves entries by at least 1 % of its largest
// (the smallest parts, e.g. the geometric stiffness T/l, are 2-8 % of it in this chain). Entries
// further than two nodes apart must be exactly zero (the band the steppers assume).
void check_jacobian(Chain& c, const std::function<void(const WebFrame&)>& apply,
                    const std::function<void(const WebFrame&, ForceJacobian&)>& jacobian, const char* what) {
    auto forces = [&]() {
        c.clear();
        const WebFrame f = c.frame();
        compute_bond_geometry(f);
        apply(f);
        std::vector<double> out(2 * c.n);
        for (int i = 0; i < c.n; ++i) out[2 * i] = c.fx[i], out[2 * i + 1] = c.fy[i];
        return out;
    };
    ForceJacobian J;
    J.reset(c.n);
    {
        c.clear();
        const WebFrame f = c.frame();
        compute_bond_geometry(f);
        jacobian(f, J);
    }
    double largest = 0.0;
    for (double e : J.dq) largest = std::max(largest, std::abs(e));
    for (double e : J.dv) largest = std::max(largest, std::abs(e));
    ASSERT_GT(largest, 0.0) << what;
    double worst = 0.0;
    for (int m = 0; m < c.n; ++m)
        for (int comp = 0; comp < 4; ++comp) {
            double* coord = comp == 0 ? &c.x[m] : comp == 1 ? &c.y[m] : comp == 2 ? &c.vx[m] : &c.vy[m];
            const double h = comp < 2 ? 1e-7 * c.a0 : 1e-6 * 20.0;
            const double keep = *coord;
            *coord = keep + h;
            const auto fp = forces();
            *coord = keep - h;
            const auto fm = forces();
            *coord = keep;
            for (int i = 0; i < c.n; ++i)
                for (int a = 0; a < 2; ++a) {
                    const double fd = (fp[2 * i + a] - fm[2 * i + a]) / (2 * h);
                    if (std::abs(i - m) > ForceJacobian::kReach) {
                        EXPECT_EQ(fd, 0.0) << what << ": node " << i << " feels node " << m;
                        continue;
                    }
                    const double* block = comp < 2 ? J.q(i, m) : J.v(i, m);
                    const double an = block[2 * a + comp % 2];
                    worst = std::max(worst, std::abs(an - fd));
                    EXPECT_NEAR(an, fd, 1e-7 * largest) << what << ": dF" << (a ? "y" : "x") << "_" << i << "/d"
                                                        << (comp < 2 ? "" : "v") << (comp % 2 ? "y" : "x") << "_" << m;
                }
        }
    std::printf("%s: largest entry %.3e, worst difference %.2e\n", what, largest, worst);
}

}  // namespace

TEST(ForceJacobian, KelvinVoigtMatchesCentralDifferences) {  // P7
    Chain c(9, 5);
    check_jacobian(c, [&](const WebFrame& f) { add_kelvin_voigt(f, c.lambda.data(), c.damping.data(), c.a0); },
                   [&](const WebFrame& f, ForceJacobian& J) {
                       add_kelvin_voigt_jacobian(f, c.lambda.data(), c.damping.data(), c.a0, J);
                   },
                   "Kelvin-Voigt");
}

TEST(ForceJacobian, BendingMatchesCentralDifferences) {  // P8, P9
    for (const auto& terms : {std::pair{true, false}, std::pair{false, true}, std::pair{true, true}}) {
        const bool elastic = terms.first, viscous = terms.second;  // named copies: clang 14 lambdas capture no bindings
        Chain c(9, 7);
        const std::string what = std::string("bending") + (elastic ? " elastic" : "") + (viscous ? " viscous" : "");
        check_jacobian(c, [&](const WebFrame& f) { add_bending(f, c.kappa_num.data(), c.cvb.data(), elastic, viscous); },
                       [&](const WebFrame& f, ForceJacobian& J) {
                           add_bending_jacobian(f, c.kappa_num.data(), c.cvb.data(), elastic, viscous, J);
                       },
                       what.c_str());
    }
}

TEST(ForceJacobian, AirFrictionGustAndContactMatchCentralDifferences) {  // P11, P12, P13
    Chain c(9, 11);
    check_jacobian(c, [&](const WebFrame& f) { add_air_friction(f, 0.3); },
                   [&](const WebFrame& f, ForceJacobian& J) { add_air_friction_jacobian(f, 0.3, J); }, "air friction");
    const double ux = std::cos(0.4), uy = std::sin(0.4);
    check_jacobian(c, [&](const WebFrame& f) { add_air_gust(f, 0.05, ux, uy); },
                   [&](const WebFrame& f, ForceJacobian& J) { add_air_gust_jacobian(f, 0.05, ux, uy, J); }, "air gust");
    // A roll centred just off the chain's middle, so that several nodes are inside its radius.
    const double cx = c.x[4] + 0.004, cy = c.y[4] - 0.03, r = 0.03;
    check_jacobian(c, [&](const WebFrame& f) { add_roll_contact(f, cx, cy, r, 2.0, 1.5); },
                   [&](const WebFrame& f, ForceJacobian& J) { add_roll_contact_jacobian(f, cx, cy, r, 2.0, 1.5, J); },
                   "roll contact");
}
