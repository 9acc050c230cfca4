#include "app/running_mean.hpp"

#include <cstddef>

namespace opendraw {

std::vector<double> running_mean(const std::vector<double>& t, const std::vector<double>& y, double window) {
    std::vector<double> sum(y.size() + 1, 0.0), out(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) sum[i + 1] = sum[i] + y[i];
    std::size_t lo = 0, hi = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        while (t[lo] < t[i] - window / 2) ++lo;
        while (hi < y.size() && t[hi] <= t[i] + window / 2) ++hi;
        out[i] = (sum[hi] - sum[lo]) / static_cast<double>(hi - lo);
    }
    return out;
}

}  // namespace opendraw
