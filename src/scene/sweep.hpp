// A sweep file: one scene run many times with different `--set` overrides (a list or a grid), and
// the figures drawn from the runs. Only scene/sweep_loader.cpp builds it from YAML.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace opendraw {

struct SweepRun {
    int index = 0;                  // position in the sweep, 0-based; names the run folder
    int cell = 0;                   // the sweep's case (the list item or grid point) it runs
    int member = -1;                // its ensemble member (ensemble.member), -1 without an ensemble
    std::string label;              // legend text
    std::vector<std::string> sets;  // "dotted.key=value", the sweep's common ones first
    std::vector<std::string> values;  // the swept keys' values, in Sweep::keys order
};

enum class SweepPlotKind {
    overlay,  // y(t) of every run on one set of axes
    versus,   // one point per run: y against a swept key, one panel per y
    profile,  // a profile quantity along the web, one panel per run, with the continuum law P18
    map,      // status over two swept keys as a coloured map
    movie,    // the runs' draw views side by side or stacked on one clock, with one overlaid plot (MP4)
};

// The plot kinds by the name a sweep file gives them: the one list the loader and its messages
// use.
inline constexpr std::pair<std::string_view, SweepPlotKind> kSweepPlotKinds[] = {
    {"overlay", SweepPlotKind::overlay},
    {"versus", SweepPlotKind::versus},
    {"profile", SweepPlotKind::profile},
    {"map", SweepPlotKind::map},
    {"movie", SweepPlotKind::movie},
};

// How a movie plot arranges the runs' views: one above the other (the plot to their right) or
// side by side (the plot below them).
enum class MoviePanes { column, row };
inline constexpr std::pair<std::string_view, MoviePanes> kMoviePanes[] = {
    {"column", MoviePanes::column},
    {"row", MoviePanes::row},
};

struct SweepPlot {
    SweepPlotKind kind = SweepPlotKind::overlay;
    std::string name;              // file stem in the output folder: <name>.svg and <name>.png
    std::string x;                 // versus, map: a swept key; map also needs y_key
    std::string y_key;             // map: the second swept key
    std::vector<std::string> y;    // overlay: a timeseries column; versus: table columns
    std::vector<std::string> fit_quadratic;  // versus: the y columns that get a least-squares quadratic
    double fit_x_min = -1e300;                // versus: the fit uses the points with x at or above this
    std::string quantity;          // profile: strain | strain_rate | curvature
    std::string title;
    std::string caption;           // the author's words; the run list and the material are appended
    double t_min_s = 0, t_max_s = -1;  // overlay: time window (t_max < 0: whole run)
    double smooth_s = 0;               // overlay: centred running mean over this window (0: raw samples)
    // movie: the panes' arrangement and sizes, the plot's width (column) or height (row), and the
    // simulated instant of the still written beside the movie (< 0: its last frame).
    MoviePanes panes = MoviePanes::column;
    int pane_width_px = 640, pane_height_px = 360, plot_size_px = 0;  // 0: 560 wide or 300 tall
    double still_at_s = -1;
};

struct Sweep {
    std::string name;          // output folder renders/<name>/
    std::string source_file;   // for messages
    std::string scene_path;    // resolved against the sweep file's folder
    std::vector<std::string> keys;  // the swept keys (grid axes, or the keys the list items set)
    std::vector<SweepRun> runs;     // cell by cell, each cell's members in order
    int cells = 0;                  // the sweep's cases
    int members = 1;                // runs per cell: the scene's ensemble.members (1: no ensemble)
    long long ensemble_seed = 0;    // the scene's ensemble.seed (members' seeds derive from it)
    std::vector<SweepPlot> plots;
    int jobs = 0;              // parallel runs; 0 = the number of cores
    // With a movie plot: the instants every run's movie slows down around (the union of the
    // runs' own), so that all runs take their frames on one clock.
    bool movie = false;
    std::vector<double> movie_clock_instants_s;
};

}  // namespace opendraw
