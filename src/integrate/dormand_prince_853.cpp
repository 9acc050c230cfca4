#include "integrate/dormand_prince_853.hpp"

#include "integrate/event_location.hpp"
#include "integrate/step_control.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace opendraw {

namespace {

constexpr int S = DormandPrince853::kStages;

// The DOP853 tableau (Hairer, Norsett & Wanner I, Sec II.10; the coefficients of Hairer's dop853.f).
constexpr double kC[S] = {0.0,
                          0.526001519587677318785587544488e-01,
                          0.789002279381515978178381316732e-01,
                          0.118350341907227396726757197510,
                          0.281649658092772603273242802490,
                          0.333333333333333333333333333333,
                          0.25,
                          0.307692307692307692307692307692,
                          0.651282051282051282051282051282,
                          0.6,
                          0.857142857142857142857142857142,
                          1.0};

constexpr double kA[S][S] = {
    {},
    {5.26001519587677318785587544488e-2},
    {1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2},
    {2.95875854768068491816892993775e-2, 0.0, 8.87627564304205475450678981324e-2},
    {2.41365134159266685502369798665e-1, 0.0, -8.84549479328286085344864962717e-1, 9.24834003261792003115737966543e-1},
    {3.7037037037037037037037037037e-2, 0.0, 0.0, 1.70828608729473871279604482173e-1,
     1.25467687566822425016691814123e-1},
    {3.7109375e-2, 0.0, 0.0, 1.70252211019544039314978060272e-1, 6.02165389804559606850219397283e-2, -1.7578125e-2},
    {3.70920001185047927108779319836e-2, 0.0, 0.0, 1.70383925712239993810214054705e-1,
     1.07262030446373284651809199168e-1, -1.53194377486244017527936158236e-2, 8.27378916381402288758473766002e-3},
    {6.24110958716075717114429577812e-1, 0.0, 0.0, -3.36089262944694129406857109825,
     -8.68219346841726006818189891453e-1, 2.75920996994467083049415600797e1, 2.01540675504778934086186788979e1,
     -4.34898841810699588477366255144e1},
    {4.77662536438264365890433908527e-1, 0.0, 0.0, -2.48811461997166764192642586468,
     -5.90290826836842996371446475743e-1, 2.12300514481811942347288949897e1, 1.52792336328824235832596922938e1,
     -3.32882109689848629194453265587e1, -2.03312017085086261358222928593e-2},
    {-9.3714243008598732571704021658e-1, 0.0, 0.0, 5.18637242884406370830023853209, 1.09143734899672957818500254654,
     -8.14978701074692612513997267357, -1.85200656599969598641566180701e1, 2.27394870993505042818970056734e1,
     2.49360555267965238987089396762, -3.0467644718982195003823669022},
    {2.27331014751653820792359768449, 0.0, 0.0, -1.05344954667372501984066689879e1, -2.00087205822486249909675718444,
     -1.79589318631187989172765950534e1, 2.79488845294199600508499808837e1, -2.85899827713502369474065508674,
     -8.87285693353062954433549289258, 1.23605671757943030647266201528e1, 6.43392746015763530355970484046e-1}};

// The 8th-order weights.
constexpr double kB[S] = {5.42937341165687622380535766363e-2, 0.0, 0.0, 0.0, 0.0, 4.45031289275240888144113950566,
                          1.89151789931450038304281599044, -5.8012039600105847814672114227,
                          3.1116436695781989440891606237e-1, -1.52160949662516078556178806805e-1,
                          2.01365400804030348374776537501e-1, 4.47106157277725905176885569043e-2};

// The embedded 5th-order solution's error weights, and the 3rd-order one's differences from kB
// at stages 1, 9 and 12 (bhh).
constexpr double kE5[S] = {0.1312004499419488073250102996e-1, 0.0, 0.0, 0.0, 0.0,
                           -0.1225156446376204440720569753e1, -0.4957589496572501915214079952,
                           0.1664377182454986536961530415e1, -0.3503288487499736816886487290,
                           0.3341791187130174790297318841, 0.8192320648511571246570742613e-1,
                           -0.2235530786388629525884427845e-1};
constexpr double kBhh0 = 0.244094488188976377952755905512, kBhh8 = 0.733846688281611857341361741547,
                 kBhh11 = 0.220588235294117647058823529412e-1;

// dop853.f's step control: h_new = h / clamp(err^(1/8) / 0.9, 1 / 6, 1 / 0.333).
constexpr StepControl kControl{.exponent = 1.0 / 8.0, .safe = 0.9, .fac_min = 0.333, .fac_max = 6.0};
// Fraction of the real stability interval used, as in gbs: the power method approaches rho from below.
constexpr double kStabilitySafety = 0.9;
constexpr int kPowerRestartIterations = 20;
constexpr int kMaxRejections = 100;

}  // namespace

double DormandPrince853::real_stability_limit() {
    // The stages on y' = z y with h = 1: k_s = z (1 + sum_j a_sj k_j), R = 1 + sum_j b_j k_j.
    auto amplification = [](double z) {
        double k[S];
        double R = 1.0;
        for (int s = 0; s < S; ++s) {
            double stage = 1.0;
            for (int j = 0; j < s; ++j) stage += kA[s][j] * k[j];
            k[s] = z * stage;
            R += kB[s] * k[s];
        }
        return R;
    };
    const double ds = 1e-3;
    double s = 0.0;
    while (s < 100.0 && std::abs(amplification(-(s + ds))) <= 1.0) s += ds;
    return s;
}

DormandPrince853::DormandPrince853(const Options& options)
    : opt_(options), h_next_(options.first_step_s), stability_limit_(real_stability_limit()) {}

bool DormandPrince853::stages(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                              double h) {
    // Each stage's state and the solution in one pass over the components (the stages' weights
    // fused, not one vector sweep per weight: on the web the sweeps cost as much as the derivative).
    const Eigen::Index n = y.size();
    const double* k[S];
    k[0] = f0.data();
    stage_y_.resize(n);
    for (int s = 1; s < S; ++s) {
        double w[S];
        int nonzero[S], m = 0;
        for (int j = 0; j < s; ++j)
            if (kA[s][j] != 0.0) w[m] = h * kA[s][j], nonzero[m++] = j;
        const double* yp = y.data();
        double* out = stage_y_.data();
        for (Eigen::Index i = 0; i < n; ++i) {
            double acc = yp[i];
            for (int q = 0; q < m; ++q) acc += w[q] * k[nonzero[q]][i];
            out[i] = acc;
        }
        sys.derivative(t + kC[s] * h, stage_y_, stage_f_[s]);
        ++rhs_;
        k[s] = stage_f_[s].data();
    }
    // The 8th-order solution and, per unit h, the 5th- and 3rd-order error estimates.
    y_new_.resize(n);
    err5_.resize(n);
    err3_.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        double b = 0.0, e5 = 0.0;
        for (int j = 0; j < S; ++j) {
            b += kB[j] * k[j][i];
            e5 += kE5[j] * k[j][i];
        }
        y_new_[i] = y[i] + h * b;
        err5_[i] = e5;
        err3_[i] = b - kBhh0 * k[0][i] - kBhh8 * k[8][i] - kBhh11 * k[11][i];
    }
    return y_new_.allFinite();
}

double DormandPrince853::error_norm(double h) const {
    // dop853.f: err = |h| e5^2 / sqrt(n (e5^2 + 0.01 e3^2)), e5 and e3 the scaled 2-norms of the
    // 5th- and 3rd-order error estimates (per unit h). The blend follows the 5th-order estimate
    // where it is the larger and damps it by the 3rd-order one where that is (HNW II.10).
    const Eigen::Index n = y_new_.size();
    double sum5 = 0.0, sum3 = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const double inv = 1.0 / (opt_.rtol * scales_[i]);
        sum5 += (err5_[i] * inv) * (err5_[i] * inv);
        sum3 += (err3_[i] * inv) * (err3_[i] * inv);
    }
    const double deno = sum5 + 0.01 * sum3;
    return deno > 0.0 ? std::abs(h) * sum5 / std::sqrt(static_cast<double>(n) * deno) : 0.0;
}

double DormandPrince853::stable_step() const {
    return rho_ > 0.0 ? kStabilitySafety * stability_limit_ / rho_ : std::numeric_limits<double>::infinity();
}

Stepper::Result DormandPrince853::step(OdeSystem& sys, double t, Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                                       double dt_max) {
    end_derivative_ = false;
    // The scales change only with the layout (the state's size), as in gbs.
    const bool new_layout = scales_.size() != y.size();
    if (new_layout) scales_ = sys.state_scales(y);
    rho_ = spectral_radius_.update(sys, t, y, f0, scales_, new_layout ? kPowerRestartIterations : 1, rhs_);
    dt_max = std::min(dt_max, sys.max_step_s());  // the system's events' resolution
    const double h_stable = stable_step();
    double H = std::min({h_next_, dt_max, h_stable});
    bool rejected = false;
    for (int attempt = 0;; ++attempt) {
        if (attempt > kMaxRejections)
            throw std::runtime_error("dop853: step rejected " + std::to_string(kMaxRejections) + " times at H = " +
                                     std::to_string(H) + " s");
        // Only a step shrunk by rejections has collapsed: dt_max itself can be tiny (an event
        // located just before an output instant).
        if (rejected && H < 1e-14) throw std::runtime_error("dop853: step size underflow");
        const bool finite = stages(sys, t, y, f0, H);
        const double err = finite ? error_norm(H) : std::numeric_limits<double>::infinity();
        if (!(err <= 1.0)) {
            ++rejected_;
            rejected = true;
            H = finite ? kControl.after_rejection(H, err) : 0.25 * H;
            continue;
        }
        // The next step from this one's error, no longer after a rejection, and within the
        // stability interval (applied at the next step, with its own estimate of rho).
        h_next_ = kControl.after_acceptance(H, err, rejected, H >= dt_max, h_next_);
        sys.derivative(t + H, y_new_, f1_);
        const long rhs_at_end = ++rhs_;
        // An event in the step: located on the interpolant, then refined with steps of the method
        // itself from the step's start (each one is shorter than H, so within its tolerance).
        const auto event = event_in_accepted_step(
            sys, t, H, y, f0, y_new_, f1_, [&](double s) { return stages(sys, t, y, f0, s * H) ? &y_new_ : nullptr; },
            events_, work_f_, rhs_, y);
        if (event) return {event->s * H, event->holds};
        y = y_new_;
        end_derivative_ = rhs_ == rhs_at_end;  // no derivative call inside the step since f1 (event_in_step)
        return {H, false};
    }
}

}  // namespace opendraw
