#include "plot/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <tuple>

#include "plot/plot.hpp"

namespace opendraw::plot {

namespace {

constexpr double kSlack = 1e-9;  // relative to the range: a tick at hi·(1 + 1e-16) still counts
constexpr double kPadding = 0.04;

// A step m × 10^e with m in {1, 2, 5}. Values are computed as integer / 10^-e when e < 0, so that
// the fifth tick at step 0.005 is the double nearest 0.025, not 5 × 0.005000000000000001.
struct Step {
    int mantissa;
    int exponent;
    double size() const { return value(1); }
    double value(long i) const {
        const double n = static_cast<double>(i) * mantissa;
        return exponent >= 0 ? n * std::pow(10.0, exponent) : n / std::pow(10.0, -exponent);
    }
};

std::pair<long, long> index_range(double lo, double hi, const Step& s) {
    const double slack = kSlack * (hi - lo) / s.size();
    return {static_cast<long>(std::ceil(lo / s.size() - slack)), static_cast<long>(std::floor(hi / s.size() + slack))};
}

std::pair<double, double> widen_degenerate(double lo, double hi) {
    if (lo != hi) return {lo, hi};
    const double d = lo == 0 ? 1.0 : 0.1 * std::abs(lo);
    return {lo - d, hi + d};
}

std::pair<double, double> checked_range(double lo, double hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("plot: non-finite axis range");
    if (lo > hi) std::swap(lo, hi);
    return widen_degenerate(lo, hi);
}

// The 1-2-5 step whose tick count in [lo, hi] is nearest target (ties: fewer ticks).
Step nice_step(double lo, double hi, int target) {
    target = std::max(target, 2);
    const int e0 = static_cast<int>(std::floor(std::log10((hi - lo) / target)));
    Step best{1, e0};
    long best_miss = -1;
    for (int e = e0 - 1; e <= e0 + 1; ++e) {
        for (int m : {1, 2, 5}) {
            const Step s{m, e};
            const auto [first, last] = index_range(lo, hi, s);
            const long miss = std::abs(last - first + 1 - target);
            if (best_miss < 0 || miss <= best_miss) {
                best = s;
                best_miss = miss;
            }
        }
    }
    return best;
}

// Decimal places needed to write multiples of step exactly.
int decimals_for(double step) {
    for (int d = 0; d < 17; ++d) {
        const double scaled = step * std::pow(10.0, d);
        if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) return d;
    }
    return 17;
}

// Tick labels set negative numbers with a true minus sign (U+2212), as print does.
std::string with_minus_sign(const std::string& s) {
    std::string out;
    for (char c : s) out += c == '-' ? std::string("\u2212") : std::string(1, c);
    return out;
}

void strip_trailing_zeros(std::string& s) {
    if (s.find('.') == std::string::npos) return;
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target_count) {
    std::tie(lo, hi) = checked_range(lo, hi);
    const Step s = nice_step(lo, hi, target_count);
    const auto [first, last] = index_range(lo, hi, s);
    std::vector<double> ticks;
    for (long i = first; i <= last; ++i) ticks.push_back(s.value(i));
    return ticks;
}

std::string format_tick(double v, double step) {
    step = std::abs(step);
    if (!std::isfinite(v) || !std::isfinite(step) || step == 0) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        return buf;
    }
    if (std::abs(v) < 1e-9 * step) return "0";  // also turns -0 and 1e-17 round-off into "0"
    const int d = decimals_for(step);
    char buf[64];
    // Scientific when fixed notation would need more than four zeros before the digits that
    // matter, or five after them.
    if ((step < 1e-4 && std::abs(v) < 1e-2) || step >= 1e5) {
        const int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
        std::snprintf(buf, sizeof buf, "%.*e", std::max(0, d + e), v);
        std::string s = buf;
        const auto epos = s.find('e');
        std::string mantissa = s.substr(0, epos);
        strip_trailing_zeros(mantissa);
        return mantissa + s.substr(epos);
    }
    std::snprintf(buf, sizeof buf, "%.*f", d, v);
    std::string s = buf;
    strip_trailing_zeros(s);
    return s;
}

AxisTicks linear_axis_ticks(double lo, double hi) {
    std::tie(lo, hi) = checked_range(lo, hi);
    const double step = nice_step(lo, hi, 6).size();
    AxisTicks t;
    for (double v : nice_ticks(lo, hi)) t.major.push_back({v, with_minus_sign(format_tick(v, step))});
    return t;
}

AxisTicks log_axis_ticks(double lo, double hi) {
    const int d_lo = static_cast<int>(std::ceil(std::log10(lo) - kSlack));
    const int d_hi = static_cast<int>(std::floor(std::log10(hi) + kSlack));
    // Less than two decades inside: plain numbers read better than a lone 10^k.
    if (d_hi - d_lo < 1) return linear_axis_ticks(lo, hi);
    const int decades = d_hi - d_lo;
    const int stride = 1 + decades / 9;  // at most ~9 labelled decades
    AxisTicks t;
    for (int k = d_lo; k <= d_hi; ++k) {
        if ((k - d_lo) % stride == 0)
            t.major.push_back({std::pow(10.0, k), "10^{" + with_minus_sign(std::to_string(k)) + "}"});
        else
            t.minor.push_back(std::pow(10.0, k));
    }
    if (decades <= 8) {  // 2..9 × 10^k, unless that would be a grey smear
        for (int k = d_lo - 1; k <= d_hi; ++k) {
            for (int m = 2; m <= 9; ++m) {
                const double v = m * std::pow(10.0, k);
                if (v >= lo * (1 - kSlack) && v <= hi * (1 + kSlack)) t.minor.push_back(v);
            }
        }
    }
    return t;
}

std::pair<double, double> auto_range(double min, double max, bool log) {
    if (log) {
        int d_lo = static_cast<int>(std::floor(std::log10(min) + kSlack));
        int d_hi = static_cast<int>(std::ceil(std::log10(max) - kSlack));
        if (d_lo == d_hi) {
            --d_lo;
            ++d_hi;
        }
        const double pad = kPadding * (d_hi - d_lo);
        return {std::pow(10.0, d_lo - pad), std::pow(10.0, d_hi + pad)};
    }
    std::tie(min, max) = checked_range(min, max);
    const Step s = nice_step(min, max, 6);
    const double slack = kSlack * (max - min) / s.size();
    const double lo = s.value(static_cast<long>(std::floor(min / s.size() + slack)));
    const double hi = s.value(static_cast<long>(std::ceil(max / s.size() - slack)));
    const double pad = kPadding * (hi - lo);
    return {lo - pad, hi + pad};
}

}  // namespace opendraw::plot
