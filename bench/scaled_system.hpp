// A system in the scaled variable z = y / scale, the form every library peer integrates (absolute
// tolerance rtol on z is rtol relative to each component's natural size).
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "integrate/ode_system.hpp"

namespace opendraw::bench {

// An OdeSystem itself, so that banded_fd_jacobian can difference it directly in z.
class Scaled final : public OdeSystem {
public:
    Scaled(OdeSystem& sys, const Eigen::VectorXd& scale, long& rhs)
        : sys_(sys), s_(scale), inv_s_(scale.cwiseInverse()), rhs_(rhs), y_(scale.size()), f_(scale.size()) {}

    int dim() const { return static_cast<int>(s_.size()); }
    const Eigen::VectorXd& scale() const { return s_; }

    // dz = f(t, z * scale) / scale; false if the derivative is not finite (nothing written then).
    bool eval(double t, const double* z, double* dz) {
        y_ = Eigen::Map<const Eigen::VectorXd>(z, dim()).cwiseProduct(s_);
        sys_.derivative(t, y_, f_);
        ++rhs_;
        if (!f_.allFinite()) return false;
        Eigen::Map<Eigen::VectorXd>(dz, dim()) = f_.cwiseProduct(inv_s_);
        return true;
    }
    // For odeint, which has no recoverable-failure path: a NaN error estimate would be accepted.
    void eval_or_throw(double t, const double* z, double* dz) {
        if (!eval(t, z, dz)) throw std::runtime_error("derivative not finite at t = " + std::to_string(t));
    }

    void derivative(double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) override {
        dz.resize(dim());
        eval_or_throw(t, z.data(), dz.data());
    }
    BandStructure band_structure() const override {
        BandStructure b = sys_.band_structure();
        if (static_cast<int>(b.order.size()) != dim()) {  // none declared: one full band in state order
            b.order.resize(dim());
            for (int i = 0; i < dim(); ++i) b.order[i] = i;
            b.lower = b.upper = dim() - 1;
        }
        return b;
    }
    // z is already in natural units.
    Eigen::VectorXd state_scales(const Eigen::VectorXd&) const override { return Eigen::VectorXd::Ones(dim()); }

private:
    OdeSystem& sys_;
    Eigen::VectorXd s_, inv_s_;
    long& rhs_;
    Eigen::VectorXd y_, f_;
};

}  // namespace opendraw::bench
