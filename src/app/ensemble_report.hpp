// The ensemble report of a sweep whose cells are ensembles (P20-P22; docs/ensembles.md):
// ensemble.csv, per cell the members per verdict with 95 % Wilson intervals, and bands.csv, per
// cell and sample instant the members' 10, 50 and 90 % points of eps_T and phi1. Both are made
// from table.csv and the members' timeseries, so merged shards give the same bytes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/sweep_table.hpp"
#include "scene/sweep.hpp"

namespace opendraw {

struct Interval {
    double low = 0, high = 1;
};
// The Wilson score interval of `successes` out of n at z (95 %: 1.96), for n >= 1.
Interval wilson_interval(long successes, long n, double z = 1.959963984540054);

// The q-quantile (0..1) of values by linear interpolation between order statistics (type 7).
double quantile(std::vector<double> values, double q);

// The verdicts the report counts, in its column order; others (diverged, undecided,
// interrupted) are counted as "other".
inline constexpr const char* kVerdicts[] = {"steady", "runaway", "break"};

std::string ensemble_table(const Sweep& sweep, const Table& table);
std::string ensemble_bands(const Sweep& sweep, const std::filesystem::path& dir);

// Writes dir/ensemble.csv and dir/bands.csv (atomically); returns their paths.
std::vector<std::filesystem::path> write_ensemble_report(const Sweep& sweep, const std::filesystem::path& dir,
                                                         const Table& table);

}  // namespace opendraw
