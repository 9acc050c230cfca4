// Sweep loader. Like the scene loader, each map lists its valid keys, and every message names the
// sweep file, the line and the key.
#include "scene/sweep_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <set>
#include <thread>

#include "scene/input_file.hpp"
#include "scene/key_words.hpp"
#include "scene/yaml_documents.hpp"
#include "scene/yaml_values.hpp"
#include "scene/loader.hpp"
#include "scene/movie_timing.hpp"

namespace opendraw {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kQuantities[] = {"strain", "strain_rate", "curvature"};
constexpr int kMaxRuns = 100000;

std::string join(const auto& words, std::string_view sep) {
    return opendraw::join(std::vector<std::string_view>(std::begin(words), std::end(words)), sep);
}

class SweepReader {
public:
    explicit SweepReader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& text) const {
        std::string at = file_ + ":";
        if (node.IsDefined() && !node.Mark().is_null()) at += std::to_string(node.Mark().line + 1) + ":";
        throw SceneError(at + key + ": " + text);
    }

    YAML::Node parse() const {
        const std::string text = read_input_file(file_, "sweep file", kMaxSceneFileBytes);
        try {
            const YamlDocuments documents = read_yaml_documents(text);
            if (documents.second)
                throw SceneError(file_ + ":" + std::to_string(documents.second->line + 1) +
                                 ":(document): a second YAML document; valid: one document per file");
            YAML::Node root = documents.first;
            if (!root.IsMap()) fail(root, "(document)", "must be a map; valid: keys name, scene, set, runs|grid, jobs, plots");
            return root;
        } catch (const YAML::Exception& e) {
            if (e.mark.is_null()) throw SceneError(file_ + ": YAML syntax error: " + e.msg);
            throw SceneError(file_ + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                             ": YAML syntax error: " + e.msg);
        }
    }

    // Calls read(key, value) for each entry; unknown or duplicate keys are errors.
    void map(const YAML::Node& node, const std::string& where, std::initializer_list<std::string_view> valid,
             const std::function<void(const std::string&, const YAML::Node&)>& read) const {
        if (!node.IsMap()) fail(node, where, "must be a map; valid: keys " + join(valid, ", "));
        std::set<std::string> seen;
        for (const auto& entry : node) {
            const std::string name = entry.first.Scalar();
            const std::string key = where.empty() ? name : where + "." + name;
            if (std::find(valid.begin(), valid.end(), name) == valid.end())
                fail(entry.first, key, "unknown key; " + did_you_mean(name, std::vector<std::string_view>(valid), ", "));
            if (!seen.insert(name).second) fail(entry.first, key, "duplicate key; valid: each key once");
            read(key, entry.second);
        }
    }

    std::string scalar(const YAML::Node& node, const std::string& key) const {
        if (!node.IsScalar() || node.Scalar().empty()) fail(node, key, "must be a single value; valid: a number, word or string");
        return node.Scalar();
    }

    std::vector<std::string> words(const YAML::Node& node, const std::string& key) const {
        if (node.IsScalar()) return {scalar(node, key)};
        if (!node.IsSequence() || node.size() == 0) fail(node, key, "must be a word or a non-empty list of words");
        std::vector<std::string> out;
        for (std::size_t i = 0; i < node.size(); ++i) out.push_back(scalar(node[i], key + "." + std::to_string(i)));
        return out;
    }

    // "key: value" pairs of a `set:` map, as "key=value" in file order.
    std::vector<std::pair<std::string, std::string>> sets(const YAML::Node& node, const std::string& key) const {
        if (!node.IsMap()) fail(node, key, "must be a map of dotted scene keys to values, e.g. {machine.speed_m_per_min: 1600}");
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& entry : node) out.emplace_back(entry.first.Scalar(), scalar(entry.second, key + "." + entry.first.Scalar()));
        return out;
    }

    double number(const YAML::Node& node, const std::string& key, double lo) const {
        // YAML 1.2 numbers, as the scene loader reads them ("inf" or a quoted "1" are not).
        if (const std::optional<double> v = to_double(node); v && std::isfinite(*v) && *v >= lo) return *v;
        char bound[32];
        std::snprintf(bound, sizeof bound, "%g", lo);
        fail(node, key, std::string("must be a finite number >= ") + bound + "; valid: >= " + bound);
    }

    SweepPlot plot(const YAML::Node& node, const std::string& key) const {
        SweepPlot p;
        std::string kind;
        YAML::Node y_node;
        std::string panes;
        YAML::Node panes_node;
        const auto pixels = [&](const YAML::Node& v, const std::string& k, int lo) {
            const double px = number(v, k, lo);
            if (px != std::floor(px) || px > 4096 || static_cast<long>(px) % 2 != 0)
                fail(v, k, "must be an even whole number of pixels (H.264's chroma halves them); valid: " +
                               std::to_string(lo) + " to 4096, even");
            return static_cast<int>(px);
        };
        map(node, key, {"kind", "name", "x", "y", "fit_quadratic", "fit_x_min", "quantity", "title", "caption", "t_min_s", "t_max_s", "smooth_s",
                        "panes", "pane_width_px", "pane_height_px", "plot_size_px", "still_at_s"},
            [&](const std::string& k, const YAML::Node& v) {
                const std::string leaf = k.substr(k.rfind('.') + 1);
                if (leaf == "kind") kind = scalar(v, k);
                else if (leaf == "panes") panes = scalar(v, k), panes_node.reset(v);
                else if (leaf == "pane_width_px") p.pane_width_px = pixels(v, k, 64);
                else if (leaf == "pane_height_px") p.pane_height_px = pixels(v, k, 64);
                else if (leaf == "plot_size_px") p.plot_size_px = pixels(v, k, 160);
                else if (leaf == "still_at_s") p.still_at_s = number(v, k, 0);
                else if (leaf == "name") p.name = scalar(v, k);
                else if (leaf == "x") p.x = scalar(v, k);
                else if (leaf == "y") y_node.reset(v), p.y = words(v, k);
                else if (leaf == "fit_quadratic") p.fit_quadratic = words(v, k);
                else if (leaf == "fit_x_min") p.fit_x_min = number(v, k, -1e300);
                else if (leaf == "quantity") p.quantity = scalar(v, k);
                else if (leaf == "title") p.title = scalar(v, k);
                else if (leaf == "caption") p.caption = scalar(v, k);
                else if (leaf == "t_min_s") p.t_min_s = number(v, k, 0);
                else if (leaf == "smooth_s") p.smooth_s = number(v, k, 0);
                else p.t_max_s = number(v, k, 0);
            });
        const auto kind_it = std::find_if(std::begin(kSweepPlotKinds), std::end(kSweepPlotKinds),
                                          [&](const auto& k) { return k.first == kind; });
        if (kind_it == std::end(kSweepPlotKinds))
            fail(node, key + ".kind",
                 "unknown or missing plot kind '" + kind + "'; valid: " + opendraw::join(names(kSweepPlotKinds), " | "));
        p.kind = kind_it->second;
        if (p.name.empty()) fail(node, key + ".name", "missing; valid: a file stem such as fig13_eps_T");
        if (!is_valid_name(p.name))
            fail(node["name"], key + ".name", "'" + p.name + "' is not a valid file name; valid: " + std::string(kNameRule));
        const auto need_y = [&](const auto& columns) {
            if (p.y.empty()) fail(node, key + ".y", "missing; valid: " + join(columns, ", "));
            for (const std::string& y : p.y)
                if (std::find(columns.begin(), columns.end(), y) == columns.end())
                    fail(y_node, key + ".y", "unknown column '" + y + "'; valid: " + join(columns, ", "));
        };
        const auto need_key = [&](const std::string& k, const std::string& which) {
            if (std::find(keys_.begin(), keys_.end(), k) == keys_.end())
                fail(node, key + "." + which, "'" + k + "' is not a swept key; valid: " + join(keys_, ", "));
        };
        if (p.kind != SweepPlotKind::movie)
            for (const char* movie_key : {"panes", "pane_width_px", "pane_height_px", "plot_size_px", "still_at_s"})
                if (node[movie_key]) fail(node[movie_key], key + "." + movie_key, "belongs to a movie plot; valid: kind: movie");
        switch (p.kind) {
            case SweepPlotKind::overlay:
                need_y(kOverlayColumns);
                if (p.y.size() != 1) fail(y_node, key + ".y", "an overlay draws one column; valid: one of " + join(kOverlayColumns, ", "));
                break;
            case SweepPlotKind::versus:
                need_key(p.x, "x");
                need_y(kSweepValueColumns);
                for (const std::string& f : p.fit_quadratic)
                    if (std::find(p.y.begin(), p.y.end(), f) == p.y.end())
                        fail(node, key + ".fit_quadratic", "'" + f + "' is not among y; valid: " + join(p.y, ", "));
                break;
            case SweepPlotKind::profile:
                if (std::find(std::begin(kQuantities), std::end(kQuantities), p.quantity) == std::end(kQuantities))
                    fail(node, key + ".quantity", "unknown or missing quantity '" + p.quantity + "'; valid: " + join(kQuantities, " | "));
                break;
            case SweepPlotKind::movie: {
                if (!movie_clock_)
                    fail(node, key + ".kind",
                         "a movie plot takes every run's frames on one clock, the scene's outputs.movie, and " +
                             (clock_problem_.empty() ? scene_file_ + " has none" : clock_problem_) +
                             "; valid: a scene with outputs.movie, its fps, sim_seconds_per_video_second and start_s "
                             "the same in every run");
                need_y(kOverlayColumns);
                if (p.y.size() != 1) fail(y_node, key + ".y", "a movie plots one column; valid: one of " + join(kOverlayColumns, ", "));
                if (!panes.empty()) {
                    const auto it = std::find_if(std::begin(kMoviePanes), std::end(kMoviePanes), [&](const auto& m) { return m.first == panes; });
                    if (it == std::end(kMoviePanes))
                        fail(panes_node, key + ".panes", "unknown arrangement '" + panes + "'; valid: " + join(names(kMoviePanes), " | "));
                    p.panes = it->second;
                }
                break;
            }
            case SweepPlotKind::map:
                need_key(p.x, "x");
                if (p.y.size() != 1) fail(node, key + ".y", "a map needs one second swept key; valid: " + join(keys_, ", "));
                p.y_key = p.y.front();
                p.y.clear();
                need_key(p.y_key, "y");
                if (p.y_key == p.x) fail(node, key + ".y", "must differ from x; valid: " + join(keys_, ", "));
                break;
        }
        return p;
    }

    Sweep read(const std::vector<std::string>& extra_sets) {
        const YAML::Node root = parse();
        Sweep s;
        s.source_file = file_;
        std::vector<std::pair<std::string, std::string>> common;
        YAML::Node runs, grid, plots, scene_node;
        bool have_runs = false, have_grid = false, have_plots = false;
        map(root, "", {"name", "scene", "set", "runs", "grid", "jobs", "plots"}, [&](const std::string& k, const YAML::Node& v) {
            if (k == "name") s.name = scalar(v, k);
            else if (k == "scene") scene_node.reset(v), s.scene_path = scalar(v, k);
            else if (k == "set") common = sets(v, k);
            else if (k == "runs") runs.reset(v), have_runs = true;
            else if (k == "grid") grid.reset(v), have_grid = true;
            else if (k == "jobs") {
                const double jobs = number(v, k, 0);
                if (jobs != std::floor(jobs) || jobs > 4096) fail(v, k, "must be an integer; valid: 0 (all cores) to 4096");
                s.jobs = static_cast<int>(jobs);
            }
            else plots.reset(v), have_plots = true;
        });
        if (s.scene_path.empty()) fail(root, "scene", "missing; valid: a scene file, relative to the sweep file");
        s.scene_path = (fs::path(file_).parent_path() / s.scene_path).lexically_normal().string();
        if (s.name.empty()) s.name = fs::path(file_).stem().string();
        if (s.name.ends_with(".sweep")) s.name.resize(s.name.size() - 6);
        if (!is_valid_name(s.name))
            fail(root["name"], "name",
                 "'" + s.name + "' is not a valid output folder name" +
                     (root["name"] ? "" : " (taken from the file name; set name: in the sweep)") +
                     "; valid: " + std::string(kNameRule));
        if (have_runs == have_grid) fail(root, "runs", "give exactly one of runs (a list) and grid (a map of lists)");

        std::vector<std::vector<std::pair<std::string, std::string>>> run_sets;
        std::vector<double> clock_instants;  // the runs' movie slow-down instants
        std::vector<std::string> labels;
        std::vector<YAML::Node> run_nodes;
        if (have_grid) {
            std::vector<std::vector<std::string>> axes;
            if (!grid.IsMap() || grid.size() == 0) fail(grid, "grid", "must be a map of dotted scene keys to lists of values");
            for (const auto& entry : grid) {
                s.keys.push_back(entry.first.Scalar());
                axes.push_back(words(entry.second, "grid." + entry.first.Scalar()));
            }
            std::size_t total = 1;
            for (const auto& a : axes) total *= a.size();
            if (total > kMaxRuns) fail(grid, "grid", "too many runs (" + std::to_string(total) + "); valid: at most " + std::to_string(kMaxRuns));
            // The first key varies slowest, as in nested loops written in file order.
            for (std::size_t n = 0; n < total; ++n) {
                std::vector<std::pair<std::string, std::string>> one;
                std::string label;
                std::size_t rest = n;
                for (std::size_t a = axes.size(); a-- > 0;) {
                    one.emplace(one.begin(), s.keys[a], axes[a][rest % axes[a].size()]);
                    rest /= axes[a].size();
                }
                for (const auto& [k, v] : one) label += (label.empty() ? "" : ", ") + k.substr(k.rfind('.') + 1) + " = " + v;
                run_sets.push_back(one);
                labels.push_back(label);
                run_nodes.push_back(grid);
            }
        } else {
            if (!runs.IsSequence() || runs.size() == 0) fail(runs, "runs", "must be a non-empty list of {label, set}");
            for (std::size_t i = 0; i < runs.size(); ++i) {
                const std::string key = "runs." + std::to_string(i);
                std::vector<std::pair<std::string, std::string>> one;
                std::string label;
                map(runs[i], key, {"label", "set"}, [&](const std::string& k, const YAML::Node& v) {
                    if (k.ends_with(".label")) label = scalar(v, k);
                    else one = sets(v, k);
                });
                for (const auto& [k, v] : one)
                    if (std::find(s.keys.begin(), s.keys.end(), k) == s.keys.end()) s.keys.push_back(k);
                if (label.empty())
                    for (const auto& [k, v] : one) label += (label.empty() ? "" : ", ") + k.substr(k.rfind('.') + 1) + " = " + v;
                run_sets.push_back(one);
                labels.push_back(label.empty() ? "run " + std::to_string(i) : label);
                run_nodes.push_back(runs[i]);
            }
        }
        for (const std::string& k : s.keys) {
            if (std::any_of(common.begin(), common.end(), [&](const auto& c) { return c.first == k; }))
                fail(root, "set." + k, "is also swept; valid: a key either in set or swept, not both");
            // A --set of a swept key would silently make every run the same.
            for (const std::string& e : extra_sets)
                if (e.substr(0, e.find('=')) == k)
                    throw SceneError(file_ + ":--set:" + k + ": is swept by this file; valid: keys the sweep does not vary");
        }

        for (std::size_t i = 0; i < run_sets.size(); ++i) {
            SweepRun r;
            r.index = static_cast<int>(i);
            r.label = labels[i];
            for (const auto& [k, v] : common) r.sets.push_back(k + "=" + v);
            for (const auto& [k, v] : run_sets[i]) r.sets.push_back(k + "=" + v);
            r.sets.insert(r.sets.end(), extra_sets.begin(), extra_sets.end());
            for (const std::string& k : s.keys) {
                const auto it = std::find_if(run_sets[i].begin(), run_sets[i].end(), [&](const auto& kv) { return kv.first == k; });
                r.values.push_back(it == run_sets[i].end() ? "" : it->second);
            }
            Scene scene;
            const std::string where = have_grid ? "grid" : "runs." + std::to_string(i);
            try {
                scene = load_scene(s.scene_path, r.sets);
            } catch (const SceneError& e) {
                fail(run_nodes[i], where, "run " + std::to_string(i) + " (" + r.label + ") does not load: " + e.what());
            }
            if (scene.experiment != Experiment::open_draw)
                fail(scene_node, "scene", "is not an open-draw scene; valid: sweeps run experiment open_draw");
            // A movie plot's shared clock: every run's frames at the same instants.
            const MovieOutput& movie = scene.outputs.movie;
            if (i == 0) movie_clock_ = movie.enabled, first_movie_ = movie;
            else if (movie.enabled != first_movie_.enabled || movie.fps != first_movie_.fps ||
                     movie.sim_seconds_per_video_second != first_movie_.sim_seconds_per_video_second ||
                     movie.start_s != first_movie_.start_s)
                movie_clock_ = false, clock_problem_ = "run " + std::to_string(i) + " (" + r.label +
                                                        ") has another outputs.movie fps, rate or start_s than run 0";
            for (double t : slow_down_instants(scene)) clock_instants.push_back(t);
            // An ensemble runs each case ensemble.members times, member by member.
            const Ensemble& e = scene.ensemble;
            if (e.member >= 0)
                fail(run_nodes[i], where, "sets ensemble.member (one member alone); valid: the sweep runs every member itself");
            const int members = e.members;
            if (i == 0) s.members = members, s.ensemble_seed = e.seed;
            else if (members != s.members || e.seed != s.ensemble_seed)
                fail(run_nodes[i], where,
                     "run " + std::to_string(i) + " (" + r.label + ") has ensemble.members " + std::to_string(members) +
                         " and seed " + std::to_string(e.seed) + ", run 0 " + std::to_string(s.members) + " and " +
                         std::to_string(s.ensemble_seed) + "; valid: one ensemble size and seed for the whole sweep");
            r.cell = static_cast<int>(i);
            if (members == 1) {
                r.index = static_cast<int>(s.runs.size());
                s.runs.push_back(std::move(r));
                continue;
            }
            if (s.runs.size() + members > static_cast<std::size_t>(kMaxRuns))
                fail(root, "ensemble.members", "too many runs with the ensembles; valid: at most " + std::to_string(kMaxRuns));
            for (int m = 0; m < members; ++m) {
                SweepRun member = r;
                member.index = static_cast<int>(s.runs.size());
                member.member = m;
                member.sets.push_back("ensemble.member=" + std::to_string(m));
                s.runs.push_back(std::move(member));
            }
        }
        s.cells = static_cast<int>(run_sets.size());

        std::sort(clock_instants.begin(), clock_instants.end());
        clock_instants.erase(std::unique(clock_instants.begin(), clock_instants.end()), clock_instants.end());
        scene_file_ = s.scene_path;
        keys_ = s.keys;
        if (have_plots) {
            if (!plots.IsSequence()) fail(plots, "plots", "must be a list of plots");
            std::set<std::string> names;
            for (std::size_t i = 0; i < plots.size(); ++i) {
                s.plots.push_back(plot(plots[i], "plots." + std::to_string(i)));
                if (!names.insert(s.plots.back().name).second)
                    fail(plots[i], "plots." + std::to_string(i) + ".name", "duplicate plot name; valid: one file stem per plot");
            }
        }
        for (const SweepPlot& p : s.plots) s.movie = s.movie || p.kind == SweepPlotKind::movie;
        if (s.movie) s.movie_clock_instants_s = clock_instants;
        if (s.jobs == 0) s.jobs = std::max(1u, std::thread::hardware_concurrency());
        return s;
    }

private:
    std::string file_;
    std::vector<std::string> keys_;
    std::string scene_file_;
    bool movie_clock_ = false;  // every run has outputs.movie with one fps, rate and start
    std::string clock_problem_;
    MovieOutput first_movie_;
};

}  // namespace

Sweep load_sweep(const std::string& path, const std::vector<std::string>& extra_sets) {
    return SweepReader(path).read(extra_sets);
}

Sweep ensemble_sweep(const std::string& scene_path, const std::vector<std::string>& sets, const Scene& scene) {
    Sweep s;
    s.name = scene.name;
    s.source_file = scene_path;
    s.scene_path = scene_path;
    s.cells = 1;
    s.members = scene.ensemble.members;
    s.ensemble_seed = scene.ensemble.seed;
    for (int m = 0; m < s.members; ++m) {
        SweepRun r;
        r.index = m;
        r.member = m;
        r.label = scene.name;
        r.sets = sets;
        r.sets.push_back("ensemble.member=" + std::to_string(m));
        s.runs.push_back(std::move(r));
    }
    for (const char* y : {"eps_T", "phi1_deg"}) {
        SweepPlot p;
        p.kind = SweepPlotKind::overlay;
        p.name = std::string("ensemble_") + y;
        p.y = {y};
        s.plots.push_back(std::move(p));
    }
    s.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return s;
}

}  // namespace opendraw
