// The Appendix buckling experiment (P19) against the paper's Tables 1-2 and the closed-form
// pinned-pinned inextensible elastica.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "experiments/buckling.hpp"

using namespace opendraw;

namespace {

// Complete elliptic integrals K(m), E(m) (parameter m = k^2) by the arithmetic-geometric mean.
void elliptic_KE(double m, double& K, double& E) {
    double a = 1.0, g = std::sqrt(1.0 - m), c_sum = 0.5 * m, pow2 = 0.5;
    for (int i = 0; i < 40 && std::abs(a - g) > 4e-16 * a; ++i) {
        const double an = 0.5 * (a + g), c = 0.5 * (a - g);
        g = std::sqrt(a * g);
        a = an;
        pow2 *= 2.0;
        c_sum += pow2 * c * c;
    }
    K = std::numbers::pi / (2.0 * a);
    E = K * (1.0 - c_sum);
}

// Elastica load P = EI (2K(m)/L)^2 with 2 (1 - E(m)/K(m)) = eps (end shortening), EI = E T^3 W / 12.
double elastica_load(double eps, double E_mod, double T, double W, double L) {
    double lo = 0.0, hi = 1.0 - 1e-15;
    for (int i = 0; i < 200; ++i) {
        const double m = 0.5 * (lo + hi);
        double K, E;
        elliptic_KE(m, K, E);
        (2.0 * (1.0 - E / K) < eps ? lo : hi) = m;
    }
    double K, E;
    elliptic_KE(0.5 * (lo + hi), K, E);
    const double EI = E_mod * T * T * T * W / 12.0;
    return EI * std::pow(2.0 * K / L, 2);
}

BucklingResult run(int nodes, double eps) {
    Scene s;
    s.experiment = Experiment::buckling;
    s.buckling.nodes = nodes;
    s.buckling.compression = eps;
    const BucklingResult r = solve_buckling(s);
    EXPECT_TRUE(r.converged) << "N = " << nodes << ", residual " << r.residual_N;
    EXPECT_LT(r.residual_N, 1e-10);  // P19's relaxation criterion
    return r;
}

}  // namespace

TEST(Elastica, ClosedFormMatchesTheIssueValues) {
    // The reference numbers quoted in the issue, recomputed here from K and E.
    EXPECT_NEAR(elastica_load(0.25, 3.5e7, 1e-4, 8.6, 0.1), 0.0283604430, 1e-10);
    EXPECT_NEAR(elastica_load(0.05, 3.5e7, 1e-4, 8.6, 0.1), 0.0253930941, 1e-10);
}

// Table 2, eps = 0.25. The table's N = 81 entry (8.84632e-4) contradicts its own difference
// column: Delta/3 = -1.775e-7 there means K(81) = 8.85158e-4 - 3 * 1.775e-7 = 8.846255e-4, and
// our N = 11, 21, 41 values reproduce every other digit of the table. We test N = 81 against the
// value the column implies, and show the distance to the printed entry (docs/validation.md).
TEST(Buckling, Table2_yR) {
    const struct {
        int n;
        double yR;
    } rows[] = {{11, 8.958637e-4}, {21, 8.87291e-4}, {41, 8.85158e-4}, {81, 8.85158e-4 - 3 * 1.775e-7}};
    for (const auto& row : rows) {
        const BucklingResult r = run(row.n, 0.25);
        const double rel = std::abs(r.yR_m2 / row.yR - 1.0);
        std::printf("N=%d yR = %.7e m^2 (paper %.7e, rel %.2e)\n", row.n, r.yR_m2, row.yR, rel);
        EXPECT_LT(rel, 1e-6) << "N = " << row.n;
    }
    std::printf("N=81 against the printed 8.84632e-4: rel %.2e\n", std::abs(run(81, 0.25).yR_m2 / 8.84632e-4 - 1));
}

TEST(Buckling, Table1_Fx) {
    const struct {
        int n;
        double fx;
    } rows[] = {{11, 0.028125722}, {21, 0.028301356}, {41, 0.028345385}, {81, 0.028356400}};
    for (const auto& row : rows) {
        const BucklingResult r = run(row.n, 0.25);
        const double rel = std::abs(r.Fx_N / row.fx - 1.0);
        std::printf("N=%d Fx = %.10f N (paper %.9f, rel %.2e)\n", row.n, r.Fx_N, row.fx, rel);
        EXPECT_LT(rel, 3e-5) << "N = " << row.n;
    }
}

TEST(Buckling, ExtrapolatesToTheElasticaAtSecondOrder) {
    for (double eps : {0.25, 0.05}) {
        const double f21 = run(21, eps).Fx_N, f41 = run(41, eps).Fx_N, f81 = run(81, eps).Fx_N;
        const double order = std::log2((f41 - f21) / (f81 - f41));  // a0 halves with each row
        const double extrapolated = f81 + (f81 - f41) / (std::pow(2.0, 2) - 1.0);
        const double exact = elastica_load(eps, 3.5e7, 1e-4, 8.6, 0.1);
        const double rel = std::abs(extrapolated / exact - 1.0);
        std::printf("eps=%.2f: Richardson Fx(0) = %.10f N, elastica %.10f N, rel %.2e, order in a0 %.4f\n", eps,
                    extrapolated, exact, rel, order);
        EXPECT_LT(rel, 2e-5);
        EXPECT_GE(order, 1.9);
        EXPECT_LE(order, 2.1);
    }
}
