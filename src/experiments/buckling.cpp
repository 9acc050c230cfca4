#include "experiments/buckling.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <vector>

#include "forces/forces.hpp"

namespace opendraw {

namespace {

// Static forces (P7 at rest + P8; P9 vanishes at rest) for node positions r = r_guess + delta.
// Bond vectors are formed as (guess difference) + (delta difference): absolute positions of
// ~0.1 m carry 1e-17 m of rounding, which times the bond stiffness (2e7 N/m at N = 81) is a
// force floor of ~3e-10 N, above the 1e-10 N that P19 asks for.
class BeamForces {
public:
    BeamForces(const Scene& s, const std::vector<double>& gx, const std::vector<double>& gy, double a0)
        : n_(static_cast<int>(gx.size())), a0_(a0), x_(gx), y_(gy), zero_(n_, 0.0), moment_(n_), fx_(n_), fy_(n_), dx_(n_),
          dy_(n_), len_(n_), guess_dx_(n_), guess_dy_(n_),
          lambda_(n_, s.web.youngs_modulus_Pa * s.web.width_m * s.web.thickness_m / a0), damping_(n_, 0.0),
          kappa_num_(n_, s.web.youngs_modulus_Pa * std::pow(s.web.thickness_m, 3) * s.web.width_m / 6.0),
          bending_(s.forces.bending) {
        for (int j = 0; j + 1 < n_; ++j) guess_dx_[j] = gx[j + 1] - gx[j], guess_dy_[j] = gy[j + 1] - gy[j];
    }

    // delta = [dx_1..dx_k, dy_1..dy_k] for the free nodes; the ends stay where they are.
    void evaluate(const Eigen::VectorXd& delta) {
        const int k = n_ - 2;
        auto dxi = [&](int i) { return (i == 0 || i == n_ - 1) ? 0.0 : delta[i - 1]; };
        auto dyi = [&](int i) { return (i == 0 || i == n_ - 1) ? 0.0 : delta[k + i - 1]; };
        for (int j = 0; j + 1 < n_; ++j) {
            dx_[j] = guess_dx_[j] + (dxi(j + 1) - dxi(j));
            dy_[j] = guess_dy_[j] + (dyi(j + 1) - dyi(j));
            len_[j] = std::sqrt(dx_[j] * dx_[j] + dy_[j] * dy_[j]);
        }
        std::fill(fx_.begin(), fx_.end(), 0.0);
        std::fill(fy_.begin(), fy_.end(), 0.0);
        const WebFrame f{n_,         x_.data(),  y_.data(),   zero_.data(), zero_.data(),
                         dx_.data(), dy_.data(), len_.data(), fx_.data(),   fy_.data(), moment_.data()};
        add_kelvin_voigt(f, lambda_.data(), damping_.data(), a0_);
        if (bending_) add_bending(f, kappa_num_.data(), nullptr, true, false);
        ++evaluations;
    }
    Eigen::VectorXd residual() const {
        const int k = n_ - 2;
        Eigen::VectorXd r(2 * k);
        for (int i = 0; i < k; ++i) r[i] = fx_[i + 1], r[k + i] = fy_[i + 1];
        return r;
    }
    double node0_fx() const { return fx_[0]; }
    double turn_at(int c) const {
        return std::atan2(dx_[c - 1] * dy_[c] - dy_[c - 1] * dx_[c], dx_[c - 1] * dx_[c] + dy_[c - 1] * dy_[c]);
    }
    double bond_len(int j) const { return len_[j]; }
    long evaluations = 0;

private:
    int n_;
    double a0_;
    std::vector<double> x_, y_, zero_, moment_, fx_, fy_, dx_, dy_, len_, guess_dx_, guess_dy_, lambda_, damping_, kappa_num_;
    bool bending_;
};

}  // namespace

BucklingResult solve_buckling(const Scene& s) {
    const Buckling& b = s.buckling;
    const int n = b.nodes, k = n - 2, c = n / 2;
    const double a0 = b.length_m / (n - 1);
    const double chord = (n - 1) * (1.0 - b.compression) * a0;

    // Start on the buckled branch that the 1e-14 m nudge of P19 relaxes into (bulging towards +y):
    // bonds of length a0 at angles beta_max cos(pi s / L), the small-amplitude elastica, with
    // beta_max set by bisection so that the ends sit `chord` apart. From there Newton converges;
    // from a straight or sine-shaped start its basin on this stiff problem is too narrow.
    std::vector<double> beta(n - 1);
    auto end_x = [&](double beta_max) {
        double x = 0.0;
        for (int j = 0; j + 1 < n; ++j) {
            beta[j] = beta_max * std::cos(std::numbers::pi * (j + 0.5) / (n - 1));
            x += a0 * std::cos(beta[j]);
        }
        return x;
    };
    double lo = 0.0, hi = 0.5 * std::numbers::pi;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (end_x(mid) > chord ? lo : hi) = mid;
    }
    const double x_scale = chord / end_x(0.5 * (lo + hi));
    std::vector<double> gx(n, 0.0), gy(n, 0.0);
    for (int i = 1; i < n; ++i) {
        gx[i] = gx[i - 1] + a0 * std::cos(beta[i - 1]) * x_scale;
        gy[i] = gy[i - 1] + a0 * std::sin(beta[i - 1]);
    }
    gx[n - 1] = chord, gy[n - 1] = 0.0;
    gy[c] += 1e-14;

    // Newton on the force balance, central-difference Jacobian, backtracking on |F|.
    BeamForces beam(s, gx, gy, a0);
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(2 * k);
    beam.evaluate(delta);
    Eigen::VectorXd r = beam.residual();
    const double h = 1e-7 * a0;
    Eigen::MatrixXd J(2 * k, 2 * k);
    BucklingResult out;
    for (int it = 0; it < 60 && r.cwiseAbs().maxCoeff() >= b.residual_N; ++it) {
        for (int j = 0; j < 2 * k; ++j) {
            Eigen::VectorXd dp = delta, dm = delta;
            dp[j] += h, dm[j] -= h;
            beam.evaluate(dp);
            const Eigen::VectorXd rp = beam.residual();
            beam.evaluate(dm);
            J.col(j) = (rp - beam.residual()) / (2.0 * h);
        }
        const Eigen::VectorXd step = J.partialPivLu().solve(-r);
        const double r0 = r.norm();
        double scale = 1.0;
        for (int ls = 0; ls < 30; ++ls, scale *= 0.5) {
            beam.evaluate(delta + scale * step);
            if (beam.residual().norm() < r0) break;
        }
        delta += scale * step;
        beam.evaluate(delta);
        r = beam.residual();
        out.newton_iterations = it + 1;
    }
    out.residual_N = r.cwiseAbs().maxCoeff();
    out.converged = out.residual_N < b.residual_N;
    out.Fx_N = -beam.node0_fx();
    out.centre_offset_m = gy[c] + delta[k + c - 1];
    // Radius at the centre node, R = a0 / (2 cos(gamma/2)): the paper's definition (Eq. 8's
    // law of cosines with a0, Fig 10's kappa = 2 cos(gamma/2) / a0). With the actual arm length
    // instead, R is smaller by the axial compression F/(EWT) ~ 1e-6 (docs/model.md).
    const double half_turn = 0.5 * std::abs(beam.turn_at(c));
    out.yR_m2 = out.centre_offset_m * a0 / (2.0 * std::sin(half_turn));
    out.yR_actual_arm_m2 =
        out.centre_offset_m * 0.5 * (beam.bond_len(c - 1) + beam.bond_len(c)) / (2.0 * std::sin(half_turn));
    out.force_evaluations = beam.evaluations;
    return out;
}

}  // namespace opendraw
