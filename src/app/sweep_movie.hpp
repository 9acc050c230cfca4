// A sweep's movie plot (kind: movie): the draw views of its runs on one clock, stacked or side by
// side and each labelled, beside one plot of a timeseries column overlaid for every run with a
// cursor at the frame's instant. Composed from the frames the runs kept as web states
// (observe/frame_store) when the sweep ran with --render, so --plots-only and --merge redraw it.
#pragma once

#include <filesystem>
#include <vector>

#include "app/sweep_table.hpp"
#include "scene/sweep.hpp"

namespace opendraw {

// Writes <name>.mp4 and a still, <name>.png (the frame at still_at_s, else the last), into `dir`;
// returns their paths. `progress`: a progress line on stderr. Throws std::runtime_error naming the
// file when a run's frames are missing or the runs do not share a clock.
std::vector<std::filesystem::path> draw_sweep_movie(const Sweep& sweep, const SweepPlot& plot,
                                                    const std::filesystem::path& dir, const Table& table, bool progress);

}  // namespace opendraw
