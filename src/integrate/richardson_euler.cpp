#include "integrate/richardson_euler.hpp"

#include <cmath>
#include <complex>

namespace opendraw {

RichardsonEuler::RichardsonEuler(int extrapolations, double macro_step_s)
    : m_(extrapolations), macro_step_s_(macro_step_s), table_(extrapolations + 1) {}

int RichardsonEuler::euler_sequence(OdeSystem& sys, double t, const Eigen::VectorXd& y,
                                    const Eigen::VectorXd& f0, double dt, int level, bool watch_events,
                                    Eigen::VectorXd& out) {
    const int substeps = 1 << level;
    const double h = dt / substeps;
    out = y + h * f0;  // Eq. (3); f0 is shared by every sequence
    for (int s = 1; s < substeps; ++s) {
        sys.derivative(t + s * h, out, f_);
        ++rhs_;
        if (watch_events && sys.event_pending()) return s;
        out += h * f_;
    }
    return substeps;
}

RichardsonEuler::Result RichardsonEuler::step(OdeSystem& sys, double t, Eigen::VectorXd& y,
                                              const Eigen::VectorXd& f0, double dt) {
    if (macro_step_s_ > 0.0 && macro_step_s_ < dt) dt = macro_step_s_;
    // The finest sequence goes first, so a crossed event shortens the step before the coarse work.
    const int substeps = 1 << m_;
    const int done = euler_sequence(sys, t, y, f0, dt, m_, m_ > 0, table_[m_]);
    bool cut = false;
    if (done < substeps) {
        dt *= static_cast<double>(done) / substeps;
        cut = true;
        euler_sequence(sys, t, y, f0, dt, m_, false, table_[m_]);
    }
    for (int level = 0; level < m_; ++level) euler_sequence(sys, t, y, f0, dt, level, false, table_[level]);
    for (int n = 1; n <= m_; ++n) {
        const double denom = static_cast<double>((1 << n) - 1);
        for (int j = m_; j >= n; --j) table_[j] += (table_[j] - table_[j - 1]) / denom;
    }
    y = table_[m_];
    return {dt, cut};
}

double RichardsonEuler::real_stability_limit(int m) {
    // Apply the scheme to y' = z y with dt = 1 (exact arithmetic on polynomials evaluated at z).
    auto amplification = [m](double z) {
        std::vector<double> A(m + 1);
        for (int j = 0; j <= m; ++j) A[j] = std::pow(1.0 + z / (1 << j), 1 << j);
        for (int n = 1; n <= m; ++n)
            for (int j = m; j >= n; --j) A[j] += (A[j] - A[j - 1]) / ((1 << n) - 1);
        return A[m];
    };
    const double ds = 1e-4;
    double s = 0.0;
    while (s < 100.0 && std::abs(amplification(-(s + ds))) <= 1.0) s += ds;
    return s;
}

}  // namespace opendraw
