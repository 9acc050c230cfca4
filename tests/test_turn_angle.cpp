// The bending term's turn angle against std::atan2 on either side of each of its branches.
#include <gtest/gtest.h>

#include <cmath>

#include "forces/turn_angle.hpp"

using namespace opendraw;

// Relative error within 1e-15 (4.5 ulp; measured 2.2e-16): the series is exact to rounding for
// |z| <= 0.1, past it std::atan2 itself. A wrong series coefficient up to z^13's shows (1/13 as
// 1/12: 6e-15 at z = 0.1), and so does the series bound raised to 0.2 (its omitted z^19/19 is
// 1.4e-14 of atan there).
TEST(TurnAngle, MatchesAtan2OnEveryBranch) {
    double worst = 0.0, worst_z = 0.0;
    for (double dot : {1e-3, 0.7, 1.0, 42.0}) {
        for (int i = -40000; i <= 40000; ++i) {
            const double z = i * 1e-5;  // -0.4 .. 0.4: series and atan2
            const double expected = std::atan2(z * dot, dot);
            const double got = turn_angle(z * dot, dot);
            const double rel = expected == 0.0 ? std::abs(got) : std::abs(got - expected) / std::abs(expected);
            if (rel > worst) worst = rel, worst_z = z;
        }
    }
    std::printf("worst relative error %.2e at z = %.5f\n", worst, worst_z);
    EXPECT_LE(worst, 1e-15);
    // Turns of a right angle and more take atan2 itself.
    EXPECT_DOUBLE_EQ(turn_angle(1.0, -1.0), std::atan2(1.0, -1.0));
    EXPECT_DOUBLE_EQ(turn_angle(-1.0, 0.0), std::atan2(-1.0, 0.0));
}
