#include "steady_state_analysis.hpp"

// Fig 8 (bottom) and Fig 9 at N = 160: minutes with the paper's explicit scheme (label "long").
TEST(SteadyStateLong, Fig8_N160) { opendraw::testing::check_fig8_steady_state(160); }
