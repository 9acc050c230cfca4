// summary.json (docs/outputs.md): one JSON object describing a finished run.
#pragma once

#include <string>

#include "experiments/buckling.hpp"
#include "scene/scene.hpp"
#include "sim/simulation.hpp"

namespace opendraw {

std::string integrator_name(IntegratorKind kind);
std::string open_draw_summary_json(const Scene& scene, const RunResult& r);
std::string buckling_summary_json(const Scene& scene, const BucklingResult& r, double wall_s);

}  // namespace opendraw
