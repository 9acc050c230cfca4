#include "integrate/spectral_radius.hpp"

#include <cmath>

namespace opendraw {

namespace {

// Perturbation size in the scaled norm: small against the state, large against rounding.
constexpr double kPerturbation = 1e-7;

}  // namespace

double scaled_rms(const Eigen::VectorXd& x, const Eigen::VectorXd& scales) {
    return std::sqrt((x.array() / scales.array()).square().mean());
}

double SpectralRadius::update(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                              const Eigen::VectorXd& scales, int iterations, long& rhs) {
    // v <- f(y + d v / |v|) - f(y) tends to J v, and |f(y + d v / |v|) - f(y)| / d to the spectral radius.
    for (int it = 0; it < iterations; ++it) {
        double norm = direction_.size() == y.size() ? scaled_rms(direction_, scales) : 0.0;
        if (!(norm > 0.0)) {
            // Start (or restart after J v = 0) from alternating signs: a chain's stiffest pattern.
            direction_ = scales;
            for (Eigen::Index i = 1; i < direction_.size(); i += 2) direction_[i] = -direction_[i];
            norm = scaled_rms(direction_, scales);
        }
        probe_ = y + (kPerturbation / norm) * direction_;
        sys.derivative(t, probe_, direction_);
        ++rhs;
        direction_ -= f0;
        const double rho = scaled_rms(direction_, scales) / kPerturbation;
        const bool settled = std::abs(rho - rho_) <= 0.01 * rho;
        rho_ = rho;
        if (settled) break;
    }
    return rho_;
}

}  // namespace opendraw
