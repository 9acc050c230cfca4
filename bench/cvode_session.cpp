#include "cvode_session.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <stdexcept>
#include <utility>
#include <vector>

namespace opendraw::bench {

// Every SUNDIALS object of one session, freed in reverse order even when the constructor throws.
struct CvodeSession::Impl {
    Scaled* sc = nullptr;
    BandStructure band;
    Eigen::VectorXd z, dz, y_roots;  // state order
    RootFn roots;
    std::string failure;  // exception text from the user's functions (never unwound through C)
    std::string message;  // CVODE's last error message
    SUNContext ctx = nullptr;
    N_Vector zb = nullptr;
    SUNMatrix A = nullptr;
    SUNLinearSolver LS = nullptr;
    void* mem = nullptr;

    ~Impl() {
        if (mem) CVodeFree(&mem);
        if (LS) SUNLinSolFree(LS);
        if (A) SUNMatDestroy(A);
        if (zb) N_VDestroy(zb);
        if (ctx) SUNContext_Free(&ctx);
    }
    // Banded order (CVODE's vector) to state order: the band matrix is only right in the former.
    void to_state_order(N_Vector v, Eigen::VectorXd& out) const {
        const double* in = N_VGetArrayPointer(v);
        for (std::size_t b = 0; b < band.order.size(); ++b) out[band.order[b]] = in[b];
    }
    void check(int flag, const char* what) const {
        if (flag >= 0) return;
        std::string text = std::string(what) + " failed: " + CVodeGetReturnFlagName(flag);
        if (!message.empty()) text += " (" + message + ")";
        if (!failure.empty()) text += " (" + failure + ")";
        throw std::runtime_error(text);
    }
};

namespace {

using Impl = CvodeSession::Impl;

int rhs_fn(sunrealtype t, N_Vector zb, N_Vector dzb, void* user) {
    auto& d = *static_cast<Impl*>(user);
    d.to_state_order(zb, d.z);
    try {
        if (!d.sc->eval(t, d.z.data(), d.dz.data())) return 1;  // recoverable: CVODE cuts the step
    } catch (const std::exception& e) {
        d.failure = std::string("derivative: ") + e.what();
        return -1;
    }
    double* out = N_VGetArrayPointer(dzb);
    for (std::size_t b = 0; b < d.band.order.size(); ++b) out[b] = d.dz[d.band.order[b]];
    return 0;
}

int root_fn(sunrealtype t, N_Vector zb, sunrealtype* g, void* user) {
    auto& d = *static_cast<Impl*>(user);
    d.to_state_order(zb, d.y_roots);
    d.y_roots = d.y_roots.cwiseProduct(d.sc->scale());
    try {
        d.roots(t, d.y_roots, g);
    } catch (const std::exception& e) {
        d.failure = std::string("root function: ") + e.what();
        return -1;
    }
    return 0;
}

void error_handler(int, const char* module, const char* function, char* msg, void* user) {
    auto& text = *static_cast<std::string*>(user);  // keep the last message instead of printing it
    text = std::string(module) + "/" + function + ": " + msg;
}

void need(const void* p, const char* what) {
    if (!p) throw std::runtime_error(std::string(what) + " failed");
}

}  // namespace

CvodeSession::CvodeSession(Scaled& sc, double t0, const Eigen::VectorXd& z0, double rtol, int n_roots, RootFn roots)
    : impl_(std::make_unique<Impl>()) {
    Impl& d = *impl_;
    d.sc = &sc;
    d.band = sc.band_structure();
    const int n = sc.dim();
    d.z.resize(n);
    d.dz.resize(n);
    d.y_roots.resize(n);
    d.roots = std::move(roots);
    if (SUNContext_Create(nullptr, &d.ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
    d.zb = N_VNew_Serial(n, d.ctx);
    need(d.zb, "N_VNew_Serial");
    double* zb = N_VGetArrayPointer(d.zb);
    for (int b = 0; b < n; ++b) zb[b] = z0[d.band.order[b]];
    d.mem = CVodeCreate(CV_BDF, d.ctx);
    need(d.mem, "CVodeCreate");
    d.check(CVodeSetErrHandlerFn(d.mem, error_handler, &d.message), "CVodeSetErrHandlerFn");
    d.check(CVodeInit(d.mem, rhs_fn, t0, d.zb), "CVodeInit");
    d.check(CVodeSetUserData(d.mem, &d), "CVodeSetUserData");
    d.check(CVodeSStolerances(d.mem, 0.0, rtol), "CVodeSStolerances");
    d.A = SUNBandMatrix(n, d.band.upper, d.band.lower, d.ctx);  // (N, mu, ml); storage for LU fill-in included
    need(d.A, "SUNBandMatrix");
    d.LS = SUNLinSol_Band(d.zb, d.A, d.ctx);
    need(d.LS, "SUNLinSol_Band");
    d.check(CVodeSetLinearSolver(d.mem, d.LS, d.A), "CVodeSetLinearSolver");  // no Jacobian fn: band DQ
    d.check(CVodeSetMaxNumSteps(d.mem, 10'000'000), "CVodeSetMaxNumSteps");
    if (n_roots > 0) {
        d.check(CVodeRootInit(d.mem, n_roots, root_fn), "CVodeRootInit");
        std::vector<int> upwards(n_roots, 1);
        d.check(CVodeSetRootDirection(d.mem, upwards.data()), "CVodeSetRootDirection");
        // A root function that stays at its floor (e.g. no adhesion on roll 2) is not a failure.
        d.check(CVodeSetNoInactiveRootWarn(d.mem), "CVodeSetNoInactiveRootWarn");
    }
}

CvodeSession::~CvodeSession() = default;

bool CvodeSession::advance(double t_out, double& t_reached) {
    const int flag = CVode(impl_->mem, t_out, impl_->zb, &t_reached, CV_NORMAL);
    impl_->check(flag, "CVode");
    return flag == CV_ROOT_RETURN;
}

Eigen::VectorXd CvodeSession::state() const {
    Eigen::VectorXd y(impl_->sc->dim());
    impl_->to_state_order(impl_->zb, y);
    return y.cwiseProduct(impl_->sc->scale());
}

CvodeCounts CvodeSession::counts() const {
    CvodeCounts c;
    long nfe = 0, nfe_ls = 0;
    CVodeGetNumRhsEvals(impl_->mem, &nfe);
    CVodeGetNumLinRhsEvals(impl_->mem, &nfe_ls);  // difference quotients of the band Jacobian
    CVodeGetNumJacEvals(impl_->mem, &c.jacobians);
    CVodeGetNumSteps(impl_->mem, &c.steps);
    CVodeGetNumGEvals(impl_->mem, &c.root_evals);
    c.rhs = nfe + nfe_ls;
    return c;
}

}  // namespace opendraw::bench
