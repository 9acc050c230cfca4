// Axis ranges and tick marks (internal to src/plot).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace opendraw::plot {

struct Tick {
    double value;
    std::string label;  // markup, e.g. "0.5" or "10^{-6}"
};

struct AxisTicks {
    std::vector<Tick> major;    // grid line, tick mark and label
    std::vector<double> minor;  // short tick mark only (log axes: 2..9 × 10^k)
};

// Major ticks inside [lo, hi] (lo > 0 for a log axis).
AxisTicks linear_axis_ticks(double lo, double hi);
AxisTicks log_axis_ticks(double lo, double hi);

// The axis range for data spanning [min, max]: snapped outwards to nice ticks (whole decades on a
// log axis, min > 0), then padded by 4 % so that no point sits on the frame.
std::pair<double, double> auto_range(double min, double max, bool log);

}  // namespace opendraw::plot
