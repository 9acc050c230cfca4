// Command-line parsing (docs/outputs.md). Parsing only: no file is touched here.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace opendraw {

struct CliError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// tty: a progress line on a terminal (none in a pipe); log: a line every progress_log_s (30 s
// unless log:SECONDS), for batch logs; off: none.
enum class ProgressMode { tty, log, off };

struct CliArgs {
    std::string command;  // run | validate | sweep
    std::string scene_path;  // the sweep file for sweep
    std::optional<std::string> out_dir;
    std::vector<std::string> sets;
    bool no_render = false;
    bool quiet = false;
    bool resume = false;  // run only: continue from the checkpoint in the output folder
    ProgressMode progress = ProgressMode::tty;
    double progress_log_s = 30.0;
    // sweep only
    bool render = false;
    bool merge = false;
    bool plots_only = false;  // redraw the plots from an existing table.csv and run folders
    std::optional<int> jobs;
    int shard_index = 0, shard_count = 0;  // shard_count 0: the whole sweep
};

CliArgs parse_cli(int argc, const char* const* argv);
extern const char* const kUsage;

}  // namespace opendraw
