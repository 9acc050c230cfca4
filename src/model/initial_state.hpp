#pragma once

#include "model/model.hpp"
#include "model/web_state.hpp"

namespace opendraw {

// P3 (Sec 2.2): straight web on the internal common tangent, velocities linear from v1 to v2,
// material entering at t = 0 everywhere.
WebState make_initial_state(const Model& model);

}  // namespace opendraw
