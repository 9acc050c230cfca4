#pragma once

#include <filesystem>
#include <string>

#include "app/cli.hpp"
#include "scene/sweep.hpp"

namespace opendraw {

// opendraw sweep (docs/sweeps.md). Exit codes as for run; 3 if any run diverged.
int sweep_command(const CliArgs& args);
// The runs of a loaded sweep with the command line's flags (--out, --jobs, --shard, --merge, ...):
// what sweep_command does after loading, and what `opendraw run` does with an ensemble.
int run_sweep(Sweep sweep, const CliArgs& args);

// The folder of one run inside the sweep's output folder: runs/007.
std::filesystem::path sweep_run_dir(const Sweep& sweep, const std::filesystem::path& dir, int index);

}  // namespace opendraw
