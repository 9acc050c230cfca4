// Signed angle atan2(cross, dot) between two bond vectors, the hot spot of the bending term.
#pragma once

#include <cmath>

namespace opendraw {

// In a running web the turn at a node is a few hundredths of a radian, where atan(z), z = cross/dot,
// is its odd series to z^17: for |z| <= 0.1 the first omitted term, z^19/19, is below 1e-20, i.e.
// under double rounding. Larger turns (the buckled beam) take std::atan2.
inline double turn_angle(double cross, double dot) {
    if (dot > 0.0 && std::abs(cross) <= 0.1 * dot) {
        const double z = cross / dot, z2 = z * z;
        double p = 1.0 / 17.0;
        p = p * z2 - 1.0 / 15.0;
        p = p * z2 + 1.0 / 13.0;
        p = p * z2 - 1.0 / 11.0;
        p = p * z2 + 1.0 / 9.0;
        p = p * z2 - 1.0 / 7.0;
        p = p * z2 + 1.0 / 5.0;
        p = p * z2 - 1.0 / 3.0;
        p = p * z2 + 1.0;
        return z * p;
    }
    return std::atan2(cross, dot);
}

}  // namespace opendraw
