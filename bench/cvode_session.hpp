// One SUNDIALS CVODE integration (BDF, banded Newton with difference-quotient Jacobian) of a
// scaled system in its banded order, optionally with root functions (CVodeRootInit). Used by the
// frozen-web peer and by the peer run with release and attach events, which starts a new session
// at every event because the state size changes.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "scaled_system.hpp"

namespace opendraw::bench {

struct CvodeCounts {
    long rhs = 0;        // derivative calls, those of the banded difference quotients included
    long jacobians = 0;
    long steps = 0;
    long root_evals = 0;
};

class CvodeSession {
public:
    // g(t, y, out): the root functions at the unscaled state y (state order); CVODE stops where
    // one of them crosses zero upwards.
    using RootFn = std::function<void(double t, const Eigen::VectorXd& y, double* out)>;

    // Absolute tolerance rtol on z = y / sc.scale(), as run_peer documents.
    CvodeSession(Scaled& sc, double t0, const Eigen::VectorXd& z0, double rtol, int n_roots = 0, RootFn roots = {});
    ~CvodeSession();
    CvodeSession(const CvodeSession&) = delete;
    CvodeSession& operator=(const CvodeSession&) = delete;

    // Integrates towards t_out; returns true if it stopped at a root before it. t_reached is
    // where it stopped. Throws std::runtime_error with CVODE's message on failure.
    bool advance(double t_out, double& t_reached);
    // The unscaled state (state order) where the last advance stopped.
    Eigen::VectorXd state() const;
    CvodeCounts counts() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace opendraw::bench
