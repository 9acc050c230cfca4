// Banded matrices for the implicit steppers: the chain's Jacobian couples each node to its two
// neighbours on either side, so in node-interleaved order it is banded and LU costs O(n b^2).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "integrate/ode_system.hpp"

namespace opendraw {

class BandMatrix {
public:
    void resize(int n, int lower, int upper);
    int size() const { return n_; }
    int lower() const { return ml_; }
    int upper() const { return mu_; }
    double& at(int i, int j) { return a_[static_cast<std::size_t>(i) * w_ + (j - i + ml_)]; }
    double at(int i, int j) const { return a_[static_cast<std::size_t>(i) * w_ + (j - i + ml_)]; }
    void set_zero();
    // this = I - c * J (same band).
    void assign_identity_minus(double c, const BandMatrix& J);
    // this = I - a * A - b * B (A and B of the same band).
    void assign_identity_minus(double a, const BandMatrix& A, double b, const BandMatrix& B);
    // y += alpha * this * x
    void multiply_add(double alpha, const double* x, double* y) const;
    // In-place LU without pivoting (I - hJ of a dissipative mechanical system keeps its pivots
    // away from zero); false if a pivot falls below 1e-12 of its row's size.
    bool factor();
    void solve(double* b) const;  // after factor(): b <- A^{-1} b

    // The checkpoint's field list (observe/archive.hpp): every member that a resumed run needs.
    template <class Ar>
    void fields(Ar& ar) {
        ar(n_), ar(ml_), ar(mu_), ar(w_), ar(a_), ar(inv_pivot_);
    }

private:
    int n_ = 0, ml_ = 0, mu_ = 0, w_ = 1;
    std::vector<double> a_;
    std::vector<double> inv_pivot_;  // of the last factor()
};

// Forward-difference Jacobian of sys at (t, y) in the banded order of `band`, with
// lower + upper + 1 derivative calls (columns further apart than the band share a call).
// Returns the number of derivative calls.
int banded_fd_jacobian(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                       const BandStructure& band, const Eigen::VectorXd& scales, BandMatrix& J,
                       Eigen::VectorXd& work_y, Eigen::VectorXd& work_f);

// Forward-difference blocks of a second-order system at (t, y): K = d(v')/dq, C = d(v')/dv in
// the structure's order, and one column d(v')/d(other_j) per other component. Returns the
// number of derivative calls: 2 (lower + upper + 1) + others.
int second_order_fd_jacobian(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                             const SecondOrderStructure& s, const Eigen::VectorXd& scales, BandMatrix& K,
                             BandMatrix& C, std::vector<Eigen::VectorXd>& other_columns, Eigen::VectorXd& work_y,
                             Eigen::VectorXd& work_f);

}  // namespace opendraw
