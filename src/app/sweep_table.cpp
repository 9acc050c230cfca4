#include "app/sweep_table.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <stdexcept>

#include "model/formation_noise.hpp"
#include "observe/atomic_file.hpp"
#include "scene/input_file.hpp"
#include "scene/sweep_loader.hpp"

namespace opendraw {

namespace fs = std::filesystem;

namespace {

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string join_row(const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i) out += ',';
        out += csv_field(cells[i]);
    }
    return out + "\n";
}

// Splits CSV text into records of fields (RFC 4180: quoted fields may hold commas, quotes, newlines).
std::vector<std::vector<std::string>> parse_csv(const std::string& text, const fs::path& path) {
    std::vector<std::vector<std::string>> records;
    std::vector<std::string> record;
    std::string field;
    bool quoted = false, field_started = false;
    int line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
            else if (c == '"') quoted = false;
            else field += c, line += c == '\n';
        } else if (c == '"' && field.empty()) {
            quoted = field_started = true;
        } else if (c == ',') {
            record.push_back(field), field.clear(), field_started = true;
        } else if (c == '\n') {
            record.push_back(field), field.clear();
            records.push_back(record), record.clear();
            field_started = false;
            ++line;
        } else if (c != '\r') {
            field += c, field_started = true;
        }
    }
    if (quoted) throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": unterminated quoted field");
    if (field_started || !field.empty()) record.push_back(field), records.push_back(record);
    return records;
}

std::string read_text(const fs::path& path) { return read_input_file(path.string(), "table", kMaxTableFileBytes); }

}  // namespace

std::string sweep_table_header(const Sweep& sweep) {
    std::vector<std::string> cells = {"run", "label"};
    cells.insert(cells.end(), sweep.keys.begin(), sweep.keys.end());
    if (sweep.members > 1) cells.insert(cells.end(), {"cell", "member", "member_seed"});
    cells.push_back("status");
    cells.push_back("verdict");
    for (std::string_view c : kSweepValueColumns) cells.emplace_back(c);
    return join_row(cells);
}

std::string sweep_table_row(const Sweep& sweep, const SweepRun& run, const RunResult& r, const RunStats& stats) {
    std::vector<std::string> cells = {std::to_string(run.index), run.label};
    cells.insert(cells.end(), run.values.begin(), run.values.end());
    if (sweep.members > 1)
        cells.insert(cells.end(), {std::to_string(run.cell), std::to_string(run.member),
                                   std::to_string(member_seed(sweep.ensemble_seed, run.member))});
    cells.push_back(r.status);
    cells.push_back(r.verdict);
    const Snapshot& f = r.final_state;
    // Empty cells stand for "none" (no break); no NaN or inf is ever written.
    const auto opt = [](double v, bool have) { return have ? format_number(v) : std::string(); };
    for (const std::string& v :
         {format_number(r.t_end_s), format_number(f.eps_T), opt(stats.eps_T_max, stats.samples > 0),
          opt(stats.eps_T_tail_mean, stats.samples > 0), opt(stats.eps_max_peak, stats.samples > 0),
          format_number(f.phi1_deg), opt(stats.phi1_deg_tail_mean, stats.samples > 0), format_number(f.takeoff_deg),
          format_number(f.web_length_m), opt(stats.web_length_m_max, stats.samples > 0), std::to_string(f.nodes),
          std::to_string(f.releases), opt(r.break_time_s, r.break_time_s >= 0)})
        cells.push_back(v);
    return join_row(cells);
}

fs::path shard_table_path(const fs::path& dir, int index, int count) {
    return dir / ("table.shard-" + std::to_string(index) + "-of-" + std::to_string(count) + ".csv");
}

int Table::column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::optional<double> Table::number(std::size_t row, const std::string& name) const {
    const int c = column(name);
    if (c < 0 || row >= rows.size()) return std::nullopt;
    const std::string& s = rows[row][c];
    double v = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || error != std::errc{} || end != s.data() + s.size()) return std::nullopt;
    return v;
}

Table read_table(const fs::path& path) {
    std::string text = read_text(path);
    while (text.starts_with("#")) text.erase(0, text.find('\n') == std::string::npos ? text.size() : text.find('\n') + 1);
    auto records = parse_csv(text, path);
    if (records.empty()) throw std::runtime_error(path.string() + ":1: empty table; valid: a header row and rows");
    Table t;
    t.columns = records.front();
    for (std::size_t i = 1; i < records.size(); ++i) {
        if (records[i].size() != t.columns.size())
            throw std::runtime_error(path.string() + ": row " + std::to_string(i) + " has " +
                                     std::to_string(records[i].size()) + " fields; the header has " +
                                     std::to_string(t.columns.size()));
        t.rows.push_back(std::move(records[i]));
    }
    return t;
}

std::string merge_shard_tables(const Sweep& sweep, const fs::path& dir) {
    // Shards of one split only: table.shard-I-of-N.csv for every I < N.
    const std::regex name(R"(table\.shard-(\d+)-of-(\d+)\.csv)");
    std::map<int, std::set<int>> found;  // N -> I
    if (fs::is_directory(dir))
        for (const auto& entry : fs::directory_iterator(dir)) {
            std::smatch m;
            const std::string file = entry.path().filename().string();
            if (std::regex_match(file, m, name)) found[std::stoi(m[2])].insert(std::stoi(m[1]));
        }
    if (found.empty()) throw std::runtime_error(dir.string() + ": no shard tables (table.shard-I-of-N.csv) to merge");
    if (found.size() > 1)
        throw std::runtime_error(dir.string() + ": shard tables of different splits (of-" +
                                 std::to_string(found.begin()->first) + " and of-" + std::to_string(found.rbegin()->first) +
                                 "); remove the stale ones");
    const int count = found.begin()->first;
    for (int i = 0; i < count; ++i)
        if (!found.begin()->second.contains(i))
            throw std::runtime_error(shard_table_path(dir, i, count).string() + ": missing (shard " + std::to_string(i) +
                                     " of " + std::to_string(count) + " has not finished)");

    const std::string header = sweep_table_header(sweep);
    std::map<int, std::string> rows;
    for (int i = 0; i < count; ++i) {
        const fs::path path = shard_table_path(dir, i, count);
        const std::string text = read_text(path);
        if (text.compare(0, header.size(), header) != 0)
            throw std::runtime_error(path.string() + ":1: header differs from this sweep's; was it made by another sweep file?");
        const Table t = read_table(path);
        // Rows are kept as their exact text so that the merge reproduces the unsharded bytes.
        std::size_t pos = header.size();
        for (std::size_t r = 0; r < t.rows.size(); ++r) {
            const std::string row_text = join_row(t.rows[r]);
            if (text.compare(pos, row_text.size(), row_text) != 0)
                throw std::runtime_error(path.string() + ": row " + std::to_string(r + 1) + " is not in the table format");
            pos += row_text.size();
            const int run = std::stoi(t.rows[r][0]);
            if (run < 0 || run >= static_cast<int>(sweep.runs.size()) || run % count != i)
                throw std::runtime_error(path.string() + ": run " + t.rows[r][0] + " does not belong to shard " + std::to_string(i));
            if (!rows.emplace(run, row_text).second)
                throw std::runtime_error(path.string() + ": run " + t.rows[r][0] + " appears twice");
        }
    }
    for (const SweepRun& run : sweep.runs)
        if (!rows.contains(run.index))
            throw std::runtime_error(shard_table_path(dir, run.index % count, count).string() + ": run " +
                                     std::to_string(run.index) + " (" + run.label + ") is missing");
    std::string out = header;
    for (const auto& [run, text] : rows) out += text;
    return out;
}

}  // namespace opendraw
