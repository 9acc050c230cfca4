// The figures of a sweep (its `plots:`), drawn from the sweep table and the runs' own files, so a
// merged sharded sweep draws exactly what an unsharded one does.
#pragma once

#include <filesystem>
#include <vector>

#include "app/sweep_table.hpp"
#include "scene/sweep.hpp"

namespace opendraw {

// Writes <name>.svg and <name>.png for each plot into `dir`; returns the PNG paths.
std::vector<std::filesystem::path> draw_sweep_figures(const Sweep& sweep, const std::filesystem::path& dir,
                                                      const Table& table);

}  // namespace opendraw
