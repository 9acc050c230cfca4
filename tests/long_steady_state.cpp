#include "steady_state_analysis.hpp"

// Fig 8 (bottom) and Fig 9 at N = 160: minutes with the paper's explicit scheme (label "long").
TEST(SteadyStateLong, Fig8_N160) { opendraw::testing::check_fig8_steady_state(160); }

// The same at N = 160 through the implicit stepper: its step is set by accuracy, not by a0^2 / nu.
TEST(SteadyStateLong, Fig8_N160_Seulex) {
    opendraw::testing::check_fig8_steady_state(160, opendraw::IntegratorKind::seulex);
}
