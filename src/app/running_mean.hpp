// The centred running mean that smooths plotted timeseries (a sweep plot's smooth_s): the sweep
// figures and the sweep's movie plot share it.
#pragma once

#include <vector>

namespace opendraw {

// Centred running mean over `window` seconds of t (samples need not be uniform).
std::vector<double> running_mean(const std::vector<double>& t, const std::vector<double>& y, double window);

}  // namespace opendraw
