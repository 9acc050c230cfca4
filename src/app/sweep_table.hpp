// The sweep table (docs/sweeps.md): one CSV row per run, written identically by a whole sweep
// and by its shards, so that merged shards equal the unsharded table byte for byte.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "observe/run_stats.hpp"
#include "scene/sweep.hpp"
#include "sim/simulation.hpp"

namespace opendraw {

// run,label,<swept keys...>,[cell,member,member_seed,]status,verdict,<kSweepValueColumns...> (the
// ensemble columns when the sweep's cells are ensembles)
std::string sweep_table_header(const Sweep& sweep);
// One line with its newline.
std::string sweep_table_row(const Sweep& sweep, const SweepRun& run, const RunResult& result, const RunStats& stats);

std::filesystem::path shard_table_path(const std::filesystem::path& dir, int index, int count);

// A parsed CSV table (RFC 4180 quoting), for merging and plotting.
struct Table {
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
    int column(const std::string& name) const;  // -1 if absent
    // The cell as a number; nullopt when empty or not a number.
    std::optional<double> number(std::size_t row, const std::string& name) const;
};
// Throws std::runtime_error "<path>:<line>: ..." on a malformed table. Lines starting with '#'
// before the header (profile files) are skipped.
Table read_table(const std::filesystem::path& path);

// Combines the shard tables found in `dir` into the unsharded table's text. Throws
// std::runtime_error naming what is missing, duplicated or inconsistent.
std::string merge_shard_tables(const Sweep& sweep, const std::filesystem::path& dir);

}  // namespace opendraw
