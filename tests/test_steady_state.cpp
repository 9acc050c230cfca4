#include "steady_state_analysis.hpp"

// Fig 8 (top) and Fig 9 at N = 40; N = 160 is in the long suite (long_steady_state.cpp).
TEST(SteadyState, Fig8_N40) { opendraw::testing::check_fig8_steady_state(40); }

// The same checks through the implicit stepper (rtol 1e-6), events located on its interpolant.
TEST(SteadyState, Fig8_N40_Seulex) { opendraw::testing::check_fig8_steady_state(40, opendraw::IntegratorKind::seulex); }
