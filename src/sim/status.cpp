#include "sim/status.hpp"

#include <cmath>
#include <cstddef>

namespace opendraw {

std::string classify_run(const std::vector<double>& t, const std::vector<double>& eps,
                         const std::vector<double>& phi, double draw) {
    const std::size_t n = t.size();
    if (n < 20 || t.back() < 0.05) return "completed";
    const double t_start = t.back() - 0.4 * (t.back() - t.front());
    const double t_mid = t.back() - 0.2 * (t.back() - t.front());
    double e1 = 0, e2 = 0, p1 = 0, p2 = 0;
    int c1 = 0, c2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (t[i] < t_start) continue;
        if (t[i] < t_mid) e1 += eps[i], p1 += phi[i], ++c1;
        else e2 += eps[i], p2 += phi[i], ++c2;
    }
    if (c1 == 0 || c2 == 0) return "completed";
    e1 /= c1, e2 /= c2, p1 /= c1, p2 /= c2;
    const bool steady = std::abs(e2 - e1) < 1e-4 && std::abs(e2 - draw) < 1e-3 && std::abs(p2 - p1) < 0.5;
    return steady ? "steady" : "transient";
}

bool settled_over_window(const std::vector<double>& t, const std::vector<double>& eps,
                         const std::vector<double>& phi, const std::vector<double>& length, double draw,
                         double web_length_max_m) {
    if (t.size() < 50) return false;
    const double span = t.back() - t.front(), early_end = t.front() + 0.2 * span, late_start = t.back() - 0.2 * span;
    double e1 = 0, e2 = 0, p1 = 0, p2 = 0, l1 = 0, l2 = 0;
    int c1 = 0, c2 = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] <= early_end) e1 += eps[i], p1 += phi[i], l1 += length[i], ++c1;
        if (t[i] >= late_start) e2 += eps[i], p2 += phi[i], l2 += length[i], ++c2;
    }
    if (c1 == 0 || c2 == 0) return false;
    e1 /= c1, e2 /= c2, p1 /= c1, p2 /= c2, l1 /= c1, l2 /= c2;
    return std::abs(e2 - e1) < 1e-4 && std::abs(e2 - draw) < 5e-4 && std::abs(p2 - p1) < 0.5 &&
           std::abs(l2 - l1) < 0.05 * l1 && l2 < web_length_max_m;
}

}  // namespace opendraw
