#include "steady_state_analysis.hpp"

#include <string>

#include "scene/loader.hpp"

// Fig 8 (top) and Fig 9 at N = 40; N = 160 is in the long suite (long_steady_state.cpp).
TEST(SteadyState, Fig8_N40) { opendraw::testing::check_fig8_steady_state(40); }

// The same checks through the implicit stepper (rtol 1e-6), events located on its interpolant.
TEST(SteadyState, Fig8_N40_Seulex) { opendraw::testing::check_fig8_steady_state(40, opendraw::IntegratorKind::seulex); }

// The shipped Fig 8-10 scene (the figure calibration E = 3.0e7 Pa), run to 1 s with the same
// sampling, meets the same checks against P18 (issue 5: the plotted profiles match the law).
TEST(SteadyState, Fig8SceneUnderTheCalibration_N40) {
    const opendraw::Scene scene = opendraw::load_scene(
        std::string(OPENDRAW_SOURCE_DIR) + "/scenes/fig08_steady.yaml",
        {"time.end_s=1.0", "time.sample_interval_s=2e-5", "outputs.profiles_at_s=[]"});
    ASSERT_DOUBLE_EQ(scene.web.youngs_modulus_Pa, 3.0e7);
    opendraw::testing::check_fig8_steady_state(scene);
}
