// Sweep files (docs/sweeps.md): YAML in, a checked Sweep out. Every run's scene is loaded and
// validated here, before anything runs, so a bad override fails the whole sweep at once.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "scene/sweep.hpp"

namespace opendraw {

// Numeric columns of a sweep table that plots may use (app/sweep_table.cpp writes them). "peak"
// and "max" are over the run's samples; "tail_mean" is the mean over its last second (or last
// tenth, if shorter).
inline constexpr std::array<std::string_view, 13> kSweepValueColumns = {
    "t_end_s",          "eps_T_final",       "eps_T_max",          "eps_T_tail_mean", "eps_max_peak",
    "phi1_deg_final",   "phi1_deg_tail_mean", "takeoff_deg_final", "web_length_m_final",
    "web_length_m_max", "nodes_final",        "releases",          "break_time_s"};

// Columns of timeseries.csv that an overlay may draw.
inline constexpr std::array<std::string_view, 6> kOverlayColumns = {"eps_T",        "eps_max", "phi1_deg",
                                                                    "takeoff_deg", "web_length_m", "nodes"};

// Throws SceneError "<sweep file>:<line>:<key>: problem; valid: ..." for any bad input, including
// a run whose scene (with its overrides) does not load. `extra_sets` (the command line's --set)
// apply to every run, after the sweep's own.
Sweep load_sweep(const std::string& path, const std::vector<std::string>& extra_sets = {});

// `opendraw run` of a scene whose ensemble has several members: one cell, a run per member, and
// overlays of eps_T and phi1 (the members' median and band). `scene` is the scene at scene_path
// loaded with `sets`.
struct Scene;
Sweep ensemble_sweep(const std::string& scene_path, const std::vector<std::string>& sets, const Scene& scene);

}  // namespace opendraw
