#include "integrate/banded_jacobian.hpp"

#include <stdexcept>
#include <string>

namespace opendraw {

bool BandedJacobian::update_structure(const OdeSystem& sys, const Eigen::VectorXd& y, const char* stepper) {
    // Only a new layout can bring a new structure (OdeSystem): asking every step would build the
    // web's index lists anew each time.
    if (y.size() == dim_) return false;
    dim_ = y.size();
    SecondOrderStructure s = sys.second_order_structure();
    if (!s.empty()) {
        second_ = std::move(s);
        return true;
    }
    BandStructure b = sys.band_structure();
    if (b.order.empty()) throw std::logic_error(std::string(stepper) + " needs a banded system");
    second_ = {};
    band_ = std::move(b);
    return true;
}

int BandedJacobian::compute(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                            const Eigen::VectorXd& scales, bool differences_only) {
    if (!reduced()) {
        analytic_ = false;
        return banded_fd_jacobian(sys, t, y, f0, band_, scales, J_, work_y_, work_f_);
    }
    analytic_ = !differences_only && sys.second_order_jacobian(t, y, K_, C_, other_columns_);
    if (analytic_) return 0;
    return second_order_fd_jacobian(sys, t, y, f0, second_, scales, K_, C_, other_columns_, work_y_, work_f_);
}

void BandedJacobian::assemble(double a, BandMatrix& M) const {
    if (reduced()) M.assign_identity_minus(a, C_, a * a, K_);
    else M.assign_identity_minus(a, J_);
}

}  // namespace opendraw
