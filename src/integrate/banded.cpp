#include "integrate/banded.hpp"

#include <algorithm>
#include <cmath>

namespace opendraw {

void BandMatrix::resize(int n, int lower, int upper) {
    n_ = n, ml_ = lower, mu_ = upper, w_ = lower + upper + 1;
    a_.assign(static_cast<std::size_t>(n) * w_, 0.0);
}

void BandMatrix::set_zero() { std::fill(a_.begin(), a_.end(), 0.0); }

void BandMatrix::assign_identity_minus(double c, const BandMatrix& J) {
    if (J.n_ != n_ || J.ml_ != ml_ || J.mu_ != mu_) resize(J.n_, J.ml_, J.mu_);
    for (std::size_t k = 0; k < a_.size(); ++k) a_[k] = -c * J.a_[k];
    for (int i = 0; i < n_; ++i) at(i, i) += 1.0;
}

void BandMatrix::assign_identity_minus(double a, const BandMatrix& A, double b, const BandMatrix& B) {
    if (A.n_ != n_ || A.ml_ != ml_ || A.mu_ != mu_) resize(A.n_, A.ml_, A.mu_);
    for (std::size_t k = 0; k < a_.size(); ++k) a_[k] = -a * A.a_[k] - b * B.a_[k];
    for (int i = 0; i < n_; ++i) at(i, i) += 1.0;
}

namespace {

// y += alpha A x over rows first .. last - 1 of a band known at compile time (the web's 5 and 11),
// whose rows all have their full reach: the loop bounds are constants, the sums in the same order.
// x's entries are carried in a window of registers: each row would otherwise load all w of them
// again beside its w matrix entries.
template <int ML, int MU>
void multiply_band_rows(const double* __restrict a, double alpha, const double* __restrict x, double* __restrict y,
                        int first, int last) {
    constexpr int w = ML + MU + 1;
    if (first >= last) return;
    double xs[w];  // xs[k] = x[i - ML + k]
    for (int k = 0; k + 1 < w; ++k) xs[k + 1] = x[first - ML + k];
    for (int i = first; i < last; ++i) {
        for (int k = 0; k + 1 < w; ++k) xs[k] = xs[k + 1];
        xs[w - 1] = x[i + MU];
        const double* ri = a + static_cast<std::size_t>(i) * w;
        double s = 0.0;
        for (int k = 0; k < w; ++k) s += ri[k] * xs[k];
        y[i] += alpha * s;
    }
}

}  // namespace

void BandMatrix::multiply_add(double alpha, const double* x, double* y) const {
    auto rows = [&](int first, int last) {
        for (int i = first; i < last; ++i) {
            const double* ri = &a_[static_cast<std::size_t>(i) * w_ + ml_];
            double s = 0.0;
            for (int d = -std::min(i, ml_); d <= std::min(n_ - 1 - i, mu_); ++d) s += ri[d] * x[i + d];
            y[i] += alpha * s;
        }
    };
    const int inner_first = std::min(ml_, n_), inner_last = std::max(inner_first, n_ - mu_);
    if ((ml_ == 5 && mu_ == 5) || (ml_ == 11 && mu_ == 11)) {
        rows(0, inner_first);
        if (ml_ == 5) multiply_band_rows<5, 5>(a_.data(), alpha, x, y, inner_first, inner_last);
        else multiply_band_rows<11, 11>(a_.data(), alpha, x, y, inner_first, inner_last);
        rows(inner_last, n_);
        return;
    }
    rows(0, n_);
}

namespace {

// Elimination step k of factor(): row k's pivot checked against its size, then the rows below.
// With ML, MU > 0 known at compile time (the web's 5 and 11) for the steps where the band's
// reach is whole; the same operations in the same order as the general step.
template <int ML, int MU>
bool eliminate_full(double* a, double* inv_pivot, int k) {
    constexpr int w = ML + MU + 1;
    double* rk = a + static_cast<std::size_t>(k) * w + ML;
    const double pivot = rk[0];
    double row = 0.0;
    for (int d = -ML; d <= MU; ++d) row = std::max(row, std::abs(rk[d]));
    if (!(std::abs(pivot) > 1e-12 * row)) return false;
    const double inv = 1.0 / pivot;
    inv_pivot[k] = inv;
    // Row k's reach in registers: the rows below are then free of aliasing with it, and their
    // updates vectorise.
    double u[MU];
    for (int d = 0; d < MU; ++d) u[d] = rk[d + 1];
    for (int i = k + 1; i <= k + ML; ++i) {
        double* ri = a + static_cast<std::size_t>(i) * w + ML + (k - i);
        const double l = ri[0] * inv;
        ri[0] = l;
        if (l == 0.0) continue;
        for (int d = 0; d < MU; ++d) ri[d + 1] -= l * u[d];
    }
    for (int d = 0; d < MU; ++d) rk[d + 1] = u[d] * inv;
    return true;
}

}  // namespace

bool BandMatrix::factor() {
    // Row i keeps A(i, j) at a_[i * w + j - i + ml]: moving one row down and one column right
    // is the same offset, so the elimination runs on contiguous slices.
    inv_pivot_.resize(n_);
    auto eliminate = [&](int k) {
        double* rk = &a_[static_cast<std::size_t>(k) * w_ + ml_];  // rk[d] = A(k, k + d)
        const double pivot = rk[0];
        double row = 0.0;
        for (int d = -std::min(k, ml_); d <= std::min(n_ - 1 - k, mu_); ++d) row = std::max(row, std::abs(rk[d]));
        if (!(std::abs(pivot) > 1e-12 * row)) return false;
        const double inv = 1.0 / pivot;
        inv_pivot_[k] = inv;  // solve() multiplies: a division is on its recurrence's critical path
        const int last_row = std::min(n_ - 1, k + ml_), span = std::min(n_ - 1 - k, mu_);
        for (int i = k + 1; i <= last_row; ++i) {
            double* ri = &a_[static_cast<std::size_t>(i) * w_ + ml_ + (k - i)];  // ri[d] = A(i, k + d)
            const double l = ri[0] * inv;
            ri[0] = l;
            if (l == 0.0) continue;
            for (int d = 1; d <= span; ++d) ri[d] -= l * rk[d];
        }
        for (int d = 1; d <= span; ++d) rk[d] *= inv;  // U's row over its pivot (see solve())
        return true;
    };
    // Steps ml .. n - 1 - max(ml, mu) see the whole band: row k reaches ml left and mu right, and
    // ml rows lie below it.
    const int inner_first = std::min(ml_, n_), inner_last = std::max(inner_first, n_ - std::max(ml_, mu_));
    const bool fixed = (ml_ == 5 && mu_ == 5) || (ml_ == 11 && mu_ == 11);
    for (int k = 0; k < n_; ++k) {
        const bool ok = !fixed || k < inner_first || k >= inner_last ? eliminate(k)
                        : ml_ == 5 ? eliminate_full<5, 5>(a_.data(), inv_pivot_.data(), k)
                                   : eliminate_full<11, 11>(a_.data(), inv_pivot_.data(), k);
        if (!ok) return false;
    }
    return true;
}

namespace {

// The two sweeps of solve() for a band known at compile time (the web's 5 and 11) and n above it:
// interior rows unrolled, the first and last rows of each sweep with their shorter reach. The
// unknowns a row needs are carried in a window of registers: read back from memory, each would
// wait on the store just made (store-to-load forwarding, about as long as the multiply-add).
template <int ML, int MU>
void solve_band(const double* __restrict a, const double* __restrict inv_pivot, int n, double* __restrict b) {
    constexpr int w = ML + MU + 1;
    for (int i = 0; i < ML; ++i) {
        const double* ri = a + static_cast<std::size_t>(i) * w + ML;
        double s = b[i];
        for (int d = -i; d < 0; ++d) s -= ri[d] * b[i + d];
        b[i] = s;
    }
    double lo[ML];  // lo[k] = b[i - ML + k]
    for (int k = 0; k < ML; ++k) lo[k] = b[k];
    for (int i = ML; i < n; ++i) {
        const double* ri = a + static_cast<std::size_t>(i) * w + ML;
        double s = b[i];
        for (int d = -ML; d < 0; ++d) s -= ri[d] * lo[ML + d];
        b[i] = s;
        for (int k = 0; k + 1 < ML; ++k) lo[k] = lo[k + 1];
        lo[ML - 1] = s;
    }
    for (int i = n - 1; i >= n - MU; --i) {
        const double* ri = a + static_cast<std::size_t>(i) * w + ML;
        double s = b[i] * inv_pivot[i];
        for (int d = n - 1 - i; d >= 1; --d) s -= ri[d] * b[i + d];
        b[i] = s;
    }
    double hi[MU];  // hi[k] = b[i + 1 + k]
    for (int k = 0; k < MU; ++k) hi[k] = b[n - MU + k];
    for (int i = n - MU - 1; i >= 0; --i) {
        const double* ri = a + static_cast<std::size_t>(i) * w + ML;
        double s = b[i] * inv_pivot[i];
        for (int d = MU; d >= 1; --d) s -= ri[d] * hi[d - 1];
        b[i] = s;
        for (int k = MU - 1; k > 0; --k) hi[k] = hi[k - 1];
        hi[0] = s;
    }
}

}  // namespace

void BandMatrix::solve(double* b) const {
    // Both sweeps are recurrences. Each row sums its terms from the farthest to the nearest
    // unknown, so that only the last multiply-add waits for the unknown just computed. U's rows
    // are stored over their pivots (factor()), so the back sweep's scaling by the inverse pivot
    // comes first, off that path: one multiply-add per row on it, not a multiply-add and a multiply.
    if (n_ > std::max(ml_, mu_)) {
        if (ml_ == 5 && mu_ == 5) return solve_band<5, 5>(a_.data(), inv_pivot_.data(), n_, b);
        if (ml_ == 11 && mu_ == 11) return solve_band<11, 11>(a_.data(), inv_pivot_.data(), n_, b);
    }
    for (int i = 0; i < n_; ++i) {
        const double* ri = &a_[static_cast<std::size_t>(i) * w_ + ml_];
        double s = b[i];
        for (int d = -std::min(i, ml_); d < 0; ++d) s -= ri[d] * b[i + d];
        b[i] = s;
    }
    for (int i = n_ - 1; i >= 0; --i) {
        const double* ri = &a_[static_cast<std::size_t>(i) * w_ + ml_];
        double s = b[i] * inv_pivot_[i];
        for (int d = std::min(n_ - 1 - i, mu_); d >= 1; --d) s -= ri[d] * b[i + d];
        b[i] = s;
    }
}

int banded_fd_jacobian(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                       const BandStructure& band, const Eigen::VectorXd& scales, BandMatrix& J,
                       Eigen::VectorXd& work_y, Eigen::VectorXd& work_f) {
    const int n = static_cast<int>(band.order.size());
    const int colors = band.lower + band.upper + 1;
    if (J.size() != n || J.lower() != band.lower || J.upper() != band.upper) J.resize(n, band.lower, band.upper);
    J.set_zero();
    std::vector<double> delta(n);
    int calls = 0;
    for (int c = 0; c < std::min(colors, n); ++c) {
        work_y = y;
        for (int b = c; b < n; b += colors) {
            const int j = band.order[b];
            // sqrt(eps) of the component's natural size: truncation and rounding balanced.
            delta[b] = 1.5e-8 * std::max(std::abs(y[j]), scales[j]);
            work_y[j] += delta[b];
        }
        sys.derivative(t, work_y, work_f);
        ++calls;
        for (int b = c; b < n; b += colors) {
            for (int r = std::max(0, b - band.upper); r <= std::min(n - 1, b + band.lower); ++r) {
                const int i = band.order[r];
                J.at(r, b) = (work_f[i] - f0[i]) / delta[b];
            }
        }
    }
    return calls;
}

int second_order_fd_jacobian(OdeSystem& sys, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0,
                             const SecondOrderStructure& s, const Eigen::VectorXd& scales, BandMatrix& K,
                             BandMatrix& C, std::vector<Eigen::VectorXd>& other_columns, Eigen::VectorXd& work_y,
                             Eigen::VectorXd& work_f) {
    const int n = static_cast<int>(s.v.size());
    const int colors = s.lower + s.upper + 1;
    int calls = 0;
    std::vector<double> delta(n);
    for (auto [block, columns] : {std::pair<BandMatrix*, const std::vector<int>*>{&K, &s.q}, {&C, &s.v}}) {
        if (block->size() != n || block->lower() != s.lower || block->upper() != s.upper) block->resize(n, s.lower, s.upper);
        block->set_zero();
        for (int c = 0; c < std::min(colors, n); ++c) {
            work_y = y;
            for (int b = c; b < n; b += colors) {
                const int j = (*columns)[b];
                delta[b] = 1.5e-8 * std::max(std::abs(y[j]), scales[j]);
                work_y[j] += delta[b];
            }
            sys.derivative(t, work_y, work_f);
            ++calls;
            for (int b = c; b < n; b += colors)
                for (int r = std::max(0, b - s.upper); r <= std::min(n - 1, b + s.lower); ++r)
                    block->at(r, b) = (work_f[s.v[r]] - f0[s.v[r]]) / delta[b];
        }
    }
    other_columns.resize(s.other.size());
    for (std::size_t o = 0; o < s.other.size(); ++o) {
        const int j = s.other[o];
        work_y = y;
        const double d = 1.5e-8 * std::max(std::abs(y[j]), scales[j]);
        work_y[j] += d;
        sys.derivative(t, work_y, work_f);
        ++calls;
        other_columns[o].resize(n);
        for (int r = 0; r < n; ++r) other_columns[o][r] = (work_f[s.v[r]] - f0[s.v[r]]) / d;
    }
    return calls;
}

}  // namespace opendraw
