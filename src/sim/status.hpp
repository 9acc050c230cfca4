#pragma once

#include <limits>
#include <string>
#include <vector>

namespace opendraw {

// Classifies a finished run from its sampled eps_T(t) and phi1(t) (docs/outputs.md, "Run status"):
// the last 40% of the run is split in two halves; "steady" when the half-means of eps_T agree
// within 1e-4 and sit within 1e-3 of the final draw and those of phi1 within 0.5 degrees,
// "transient" otherwise, "completed" when the run is shorter than 50 ms or has fewer than 20 samples.
std::string classify_run(const std::vector<double>& t_s, const std::vector<double>& eps_T,
                         const std::vector<double>& phi1_deg, double final_draw);

// The stricter test of ensemble.stop_at_verdict over the samples of one settle window: the means
// of its first and last fifths agree within 1e-4 in eps_T and 0.5 degrees in phi1, and the last
// fifth's eps_T lies within 5e-4 of the draw (steady states lie within 1.5e-4; the plateau of
// Fig 13's drops near phi1 = -33 to -40 deg, which can still recover or run away, at 1.1e-3). Over a 2 s window a drift of phi1 faster than
// 0.31 deg/s fails it (classify_run over a 3 s run lets up to 0.83 deg/s pass).
// The web length's fifths must agree within 5 % too: on that plateau the web grows (0.69 to 0.77 m
// over 1.8 s in one member of the 3 s drop, whose phi1 held within 0.5 deg). The last fifth's mean
// web must also be shorter than web_length_max_m (verdict.steady_web_length_max_m).
bool settled_over_window(const std::vector<double>& t_s, const std::vector<double>& eps_T,
                         const std::vector<double>& phi1_deg, const std::vector<double>& web_length_m,
                         double final_draw,
                         double web_length_max_m = std::numeric_limits<double>::infinity());

}  // namespace opendraw
