// ODEX's order and step selection after an accepted step (HNW II.9), shared by the extrapolation
// steppers gbs and seulex: lower the target line if that costs less per unit step, raise it if the
// gain in step size outweighs the work of one more line.
#pragma once

#include <algorithm>
#include <vector>

namespace opendraw {

inline constexpr double kLowerOrderIf = 0.8, kRaiseOrderIf = 0.9;

struct OrderChoice {
    int line;
    double step_s;
};

// Accepted at line kc with target k over H; w[j] = work[j] / hh[j] per unit step, hh[j] line j's
// step proposal, work[j] its cost A_j. may_raise(j): whether line j may become the target.
// max_step(j): a bound on a raised line's step (its stability interval, or none).
template <class MayRaise, class MaxStep>
OrderChoice select_order(int kc, int k, int k_top, bool rejected, double H, const std::vector<double>& w,
                         const std::vector<double>& hh, const std::vector<double>& work, MayRaise may_raise,
                         MaxStep max_step) {
    int k_new;
    if (kc == 2) {
        k_new = !rejected && may_raise(3) ? 3 : 2;
    } else if (kc <= k) {
        k_new = kc;
        if (w[kc - 1] < kLowerOrderIf * w[kc]) k_new = kc - 1;
        if (w[kc] < kRaiseOrderIf * w[kc - 1] && may_raise(kc + 1)) k_new = kc + 1;
    } else {
        k_new = kc - 1;
        if (kc > 3 && w[kc - 2] < kLowerOrderIf * w[kc - 1]) k_new = kc - 2;
        if (w[kc] < kRaiseOrderIf * w[k_new]) k_new = std::min(kc, k_top);
    }
    if (rejected) {
        // No growth right after a rejection.
        k_new = std::min(k_new, kc);
        return {k_new, std::min(H, hh[k_new])};
    }
    if (k_new <= kc) return {k_new, hh[k_new]};
    // H_{k+1} ~ H_k A_{k+1} / A_k
    return {k_new, std::min(hh[kc] * work[k_new] / work[kc], max_step(k_new))};
}

}  // namespace opendraw
