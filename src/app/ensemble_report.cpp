#include "app/ensemble_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "app/sweep.hpp"
#include "observe/atomic_file.hpp"

namespace opendraw {

namespace fs = std::filesystem;

Interval wilson_interval(long successes, long n, double z) {
    const double p = static_cast<double>(successes) / n, z2 = z * z, nn = static_cast<double>(n);
    const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
    const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
    // At 0 of n (n of n) the bound is exactly 0 (1); rounding left 2.8e-17 in the table.
    return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == n ? 1.0 : std::min(1.0, centre + half)};
}

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const double h = (static_cast<double>(v.size()) - 1) * q;
    const std::size_t lo = static_cast<std::size_t>(std::floor(h));
    if (lo + 1 >= v.size()) return v.back();
    return v[lo] + (h - static_cast<double>(lo)) * (v[lo + 1] - v[lo]);
}

namespace {

std::string row_of(const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i) out += ',';
        const bool quote = cells[i].find_first_of(",\"\n") != std::string::npos;
        if (!quote) {
            out += cells[i];
            continue;
        }
        out += '"';
        for (char c : cells[i]) out += c == '"' ? std::string("\"\"") : std::string(1, c);
        out += '"';
    }
    return out + "\n";
}

// The runs of each cell, in member order.
std::vector<std::vector<const SweepRun*>> runs_by_cell(const Sweep& sweep) {
    std::vector<std::vector<const SweepRun*>> cells(sweep.cells);
    for (const SweepRun& r : sweep.runs) cells[r.cell].push_back(&r);
    return cells;
}

}  // namespace

std::string ensemble_table(const Sweep& sweep, const Table& table) {
    std::vector<std::string> header = {"cell", "label"};
    header.insert(header.end(), sweep.keys.begin(), sweep.keys.end());
    header.insert(header.end(), {"members", "ensemble_seed"});
    for (const char* v : kVerdicts) header.emplace_back(v);
    header.emplace_back("other");
    for (const char* v : kVerdicts)
        for (const char* part : {"p_", "p_low_", "p_high_"}) header.push_back(part + std::string(v));
    header.insert(header.end(), {"p_runaway_or_break", "p_low_runaway_or_break", "p_high_runaway_or_break",
                                 "interval_straddles_half"});
    std::string out = row_of(header);
    // The table's own cell column buckets its rows (a shard's rows are the members it ran).
    const int verdict_col = table.column("verdict"), cell_col = table.column("cell");
    std::vector<std::array<long, 4>> tally(sweep.cells, {0, 0, 0, 0});  // steady, runaway, break, other
    for (const auto& row : table.rows) {
        const int c = std::stoi(row[cell_col]);
        if (c < 0 || c >= sweep.cells) continue;
        const auto it = std::find_if(std::begin(kVerdicts), std::end(kVerdicts), [&](const char* v) { return row[verdict_col] == v; });
        ++tally[c][it - std::begin(kVerdicts)];
    }
    const std::vector<std::vector<const SweepRun*>> cells = runs_by_cell(sweep);
    for (int c = 0; c < sweep.cells; ++c) {
        if (cells[c].empty()) continue;
        const long counts[3] = {tally[c][0], tally[c][1], tally[c][2]}, other = tally[c][3];
        const long n = counts[0] + counts[1] + counts[2] + other;
        if (n == 0) continue;
        std::vector<std::string> cells_out = {std::to_string(c), cells[c].front()->label};
        cells_out.insert(cells_out.end(), cells[c].front()->values.begin(), cells[c].front()->values.end());
        cells_out.push_back(std::to_string(n));
        cells_out.push_back(std::to_string(sweep.ensemble_seed));
        for (long k : counts) cells_out.push_back(std::to_string(k));
        cells_out.push_back(std::to_string(other));
        for (long k : counts) {
            const Interval w = wilson_interval(k, n);
            cells_out.push_back(format_number(static_cast<double>(k) / n));
            cells_out.push_back(format_number(w.low));
            cells_out.push_back(format_number(w.high));
        }
        const long fail = counts[1] + counts[2];
        const Interval w = wilson_interval(fail, n);
        cells_out.push_back(format_number(static_cast<double>(fail) / n));
        cells_out.push_back(format_number(w.low));
        cells_out.push_back(format_number(w.high));
        cells_out.push_back(w.low < 0.5 && w.high > 0.5 ? "true" : "false");
        out += row_of(cells_out);
    }
    return out;
}

std::string ensemble_bands(const Sweep& sweep, const fs::path& dir) {
    // At most this many instants per cell (every k-th sample): the members' own files keep them all.
    constexpr std::size_t kMaxRows = 5000;
    std::string out = row_of({"cell", "t_s", "members", "eps_T_p10", "eps_T_p50", "eps_T_p90", "phi1_deg_p10",
                              "phi1_deg_p50", "phi1_deg_p90"});
    const std::vector<std::vector<const SweepRun*>> cells = runs_by_cell(sweep);
    for (int c = 0; c < sweep.cells; ++c) {
        std::vector<Table> series;
        std::size_t longest = 0;
        for (const SweepRun* run : cells[c]) {
            const fs::path path = sweep_run_dir(sweep, dir, run->index) / "timeseries.csv";
            if (!fs::exists(path)) continue;
            series.push_back(read_table(path));
            longest = std::max(longest, series.back().rows.size());
        }
        const std::size_t stride = std::max<std::size_t>(1, (longest + kMaxRows - 1) / kMaxRows);
        for (std::size_t i = 0; i < longest; i += stride) {
            // Members that stopped at their verdict have fewer rows: each instant counts those
            // still running ("members").
            std::vector<double> eps, phi;
            double t = 0;
            for (const Table& s : series) {
                if (i >= s.rows.size()) continue;
                const auto ts = s.number(i, "t_s"), e = s.number(i, "eps_T"), p = s.number(i, "phi1_deg");
                if (!ts || !e || !p) continue;
                t = *ts;
                eps.push_back(*e);
                phi.push_back(*p);
            }
            if (eps.empty()) continue;
            std::vector<std::string> row = {std::to_string(c), format_number(t), std::to_string(eps.size())};
            for (const std::vector<double>* v : {&eps, &phi})
                for (double q : {0.1, 0.5, 0.9}) row.push_back(format_number(quantile(*v, q)));
            out += row_of(row);
        }
    }
    return out;
}

std::vector<fs::path> write_ensemble_report(const Sweep& sweep, const fs::path& dir, const Table& table) {
    write_file_atomically(dir / "ensemble.csv", ensemble_table(sweep, table));
    write_file_atomically(dir / "bands.csv", ensemble_bands(sweep, dir));
    return {dir / "ensemble.csv", dir / "bands.csv"};
}

}  // namespace opendraw
