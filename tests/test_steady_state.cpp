#include "steady_state_analysis.hpp"

// Fig 8 (top) and Fig 9 at N = 40; N = 160 is in the long suite (long_steady_state.cpp).
TEST(SteadyState, Fig8_N40) { opendraw::testing::check_fig8_steady_state(40); }
