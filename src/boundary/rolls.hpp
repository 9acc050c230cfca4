// Roll kinematics (P1, P2, P4): where a node riding on a roll is and how fast it moves.
// Roll 1 (centre (0,0)) turns clockwise, roll 2 (centre (L,0)) counter-clockwise.
#pragma once

#include <cmath>

namespace opendraw {

struct Vec2 {
    double x, y;
};

inline Vec2 on_roll1(double r1, double phi) { return {r1 * std::cos(phi), r1 * std::sin(phi)}; }
inline Vec2 roll1_surface_velocity(double v1, double phi) { return {v1 * std::sin(phi), -v1 * std::cos(phi)}; }
inline Vec2 on_roll2(double L, double r2, double psi) { return {L + r2 * std::cos(psi), r2 * std::sin(psi)}; }
inline Vec2 roll2_surface_velocity(double v2, double psi) { return {-v2 * std::sin(psi), v2 * std::cos(psi)}; }

}  // namespace opendraw
