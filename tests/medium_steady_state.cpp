#include "steady_state_analysis.hpp"

// Fig 8 (bottom) and Fig 9 at N = 160 through the implicit stepper, whose step is set by accuracy,
// not by a0^2 / nu: seconds where the paper's scheme takes minutes (long_steady_state.cpp).
TEST(SteadyStateN160, Fig8_Seulex) { opendraw::testing::check_fig8_steady_state(160, opendraw::IntegratorKind::seulex); }
