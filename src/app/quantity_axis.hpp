// How a quantity of the outputs is shown on a plot axis: its label (plot markup) and the factor
// from its stored unit (eps_T is stored as a fraction and shown in %). The sweep figures and the
// movie's plot panels read the one table.
#pragma once

#include <string>

namespace opendraw {

struct Axis {
    std::string label;
    double scale = 1;
};

// Unknown names get themselves as label and scale 1.
Axis axis_of(const std::string& name);

}  // namespace opendraw
