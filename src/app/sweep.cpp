#include "app/sweep.hpp"

#include "observe/folder_lock.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "app/ensemble_report.hpp"
#include "app/run.hpp"
#include "app/sweep_figures.hpp"
#include "app/sweep_movie.hpp"
#include "app/sweep_table.hpp"
#include "observe/atomic_file.hpp"
#include "observe/checkpoint_file.hpp"
#include "observe/frame_store.hpp"
#include "scene/movie_timing.hpp"
#include "scene/loader.hpp"
#include "scene/sweep_loader.hpp"

namespace opendraw {

namespace fs = std::filesystem;

fs::path sweep_run_dir(const Sweep& sweep, const fs::path& dir, int index) {
    const std::size_t width = std::max<std::size_t>(3, std::to_string(sweep.runs.size() - 1).size());
    const std::string id = std::to_string(index);
    return dir / "runs" / (std::string(width - std::min(width, id.size()), '0') + id);
}

namespace {

struct Outcome {
    bool done = false;
    int exit_code = 0;
    std::string row, message;
    enum class How { ran, resumed, reused, not_started } how = How::ran;
};

// <run folder>/row.csv: the run's table row, under a line naming what made it (the resolved
// scene's hash, the build, pictures or not, the table's columns and the run's label). A rerun
// of the sweep keeps a row whose line matches and runs again where it does not.
constexpr const char* kRowFile = "row.csv";

std::string row_identity(const Sweep& sweep, const SweepRun& run, const Scene& scene, bool render) {
    const std::string table = sweep_table_header(sweep) + run.label + "\n" + std::to_string(run.index);
    // A movie plot's runs keep their frames as states on the sweep's shared clock.
    std::string clock = "0";
    if (render && sweep.movie) {
        clock = "states";
        for (double t : sweep.movie_clock_instants_s) clock += " " + format_number(t);
    }
    return "# opendraw sweep row: scene " + hex64(scene_hash(scene)) + " build " + build_id() + " pictures " +
           (render && scene.outputs.any_image() ? "1" : "0") + " frames " + hex64(fnv1a64(clock)) + " table " +
           hex64(fnv1a64(table)) + "\n";
}

// The row of a finished run of the same identity, if its folder holds one.
std::optional<std::string> finished_row(const fs::path& run_dir, const std::string& identity) {
    std::ifstream in(run_dir / kRowFile, std::ios::binary);
    if (!in) return std::nullopt;
    const std::string text(std::istreambuf_iterator<char>(in), {});
    if (text.compare(0, identity.size(), identity) != 0 || text.size() == identity.size() || text.back() != '\n')
        return std::nullopt;
    return text.substr(identity.size());
}

void say(bool quiet, const std::string& line) {
    if (!quiet) std::printf("%s\n", line.c_str());
}

int finish(const Sweep& sweep, const fs::path& dir, bool quiet) {
    const fs::path table = dir / "table.csv";
    const Table rows = read_table(table);
    if (sweep.members > 1)
        for (const fs::path& written : write_ensemble_report(sweep, dir, rows)) say(quiet, "ensemble: " + written.string());
    for (const fs::path& written : draw_sweep_figures(sweep, dir, rows)) say(quiet, "plot: " + written.string());
    for (const SweepPlot& p : sweep.plots) {
        if (p.kind != SweepPlotKind::movie) continue;
        const bool have_frames = std::all_of(sweep.runs.begin(), sweep.runs.end(), [&](const SweepRun& r) {
            return r.member > 0 || fs::exists(sweep_run_dir(sweep, dir, r.index) / kFrameStatesFile);
        });
        if (!have_frames) {
            say(quiet, "plot " + p.name + ": a movie, made from the runs' frames; run the sweep with --render to make it");
            continue;
        }
        for (const fs::path& written : draw_sweep_movie(sweep, p, dir, rows, !quiet)) say(quiet, "movie: " + written.string());
    }
    say(quiet, "table: " + table.string());
    return 0;
}

}  // namespace

int sweep_command(const CliArgs& args) {
    // Every run's scene is loaded and checked before anything is created.
    return run_sweep(load_sweep(args.scene_path, args.sets), args);
}

int run_sweep(Sweep sweep, const CliArgs& args) {
    if (args.jobs) sweep.jobs = *args.jobs;
    const fs::path dir = args.out_dir ? fs::path(*args.out_dir) : fs::path("renders") / sweep.name;
    if (fs::exists(dir) && !fs::is_directory(dir)) {
        std::fprintf(stderr, "%s: --out: exists and is not a directory\n", dir.c_str());
        return 2;
    }
    // The sweep's folder: shards share it, anything else owns it (FolderLock).
    std::optional<FolderLock> lock;
    const auto take_lock = [&](FolderLock::Mode mode) {
        fs::create_directories(dir);
        try {
            lock.emplace(dir, mode, this_process_text("opendraw sweep " + args.scene_path));
            return true;
        } catch (const FolderBusy& e) {
            std::fprintf(stderr, "%s\n", e.what());
            return false;
        }
    };
    if ((args.plots_only || args.merge) && fs::exists(dir) && !take_lock(FolderLock::Mode::exclusive)) return 2;
    if (args.plots_only) {
        if (!fs::exists(dir / "table.csv")) {
            std::fprintf(stderr, "%s: missing; --plots-only needs a finished sweep (or merge)\n", (dir / "table.csv").c_str());
            return 2;
        }
        return finish(sweep, dir, args.quiet);
    }
    if (args.merge) {
        std::string merged;
        try {
            merged = merge_shard_tables(sweep, dir);
        } catch (const std::runtime_error& e) {  // missing, stale or foreign shards: bad input
            std::fprintf(stderr, "%s\n", e.what());
            return 2;
        }
        write_file_atomically(dir / "table.csv", merged);
        return finish(sweep, dir, args.quiet);
    }

    std::vector<const SweepRun*> mine;
    for (const SweepRun& run : sweep.runs)
        if (args.shard_count == 0 || run.index % args.shard_count == args.shard_index) mine.push_back(&run);
    if (!take_lock(args.shard_count > 0 ? FolderLock::Mode::shared : FolderLock::Mode::exclusive)) return 2;
    if (fs::exists(dir / "table.csv") && args.shard_count == 0)
        say(args.quiet, "note: " + dir.string() + " holds a previous sweep; its files are replaced as this one completes");

    std::vector<Outcome> outcomes(mine.size());
    std::atomic<std::size_t> next{0};
    std::atomic<int> finished{0};
    std::mutex print;
    const bool tty = !args.quiet && isatty(fileno(stderr));
    const auto t0 = std::chrono::steady_clock::now();
    const InterruptScope interrupts;

    const auto worker = [&] {
        for (std::size_t k; (k = next++) < mine.size();) {
            const SweepRun& run = *mine[k];
            Outcome& out = outcomes[k];
            if (checkpoint_requested() || interrupt_requested()) {  // stopping: start nothing new
                out.exit_code = checkpoint_requested() ? kCheckpointedExit : interrupted_exit_code();
                out.how = Outcome::How::not_started;
                out.done = true;
                continue;
            }
            try {
                // A movie plot shows an ensemble's member 0; the other members make no frames.
                std::vector<std::string> sets = run.sets;
                if (sweep.movie && run.member > 0) sets.push_back("outputs.movie.enabled=false");
                Scene scene = load_scene(sweep.scene_path, sets);
                scene.name = sweep.name + "/" + sweep_run_dir(sweep, "", run.index).filename().string();
                if (sweep.movie) share_movie_clock(scene, sweep.movie_clock_instants_s);
                const fs::path run_dir = sweep_run_dir(sweep, dir, run.index);
                fs::create_directories(run_dir);
                const FolderLock run_lock(run_dir, FolderLock::Mode::exclusive,
                                          this_process_text("opendraw sweep " + args.scene_path));
                const std::string identity = row_identity(sweep, run, scene, args.render);
                if (const std::optional<std::string> row = finished_row(run_dir, identity)) {
                    out.row = *row;
                    out.how = Outcome::How::reused;
                    out.message = "run " + std::to_string(run.index) + " (" + run.label + "): finished earlier, row kept";
                    out.done = true;
                    ++finished;
                    continue;
                }
                fs::remove(run_dir / kRowFile);
                fs::remove(run_dir / kFrameStatesFile);  // a movie plot must not compose another run's frames
                write_file_atomically(run_dir / "scene.yaml", "# the resolved scene of this run; " + identity.substr(2) +
                                                                 scene.resolved_yaml + "\n");
                RunStatsObserver stats;
                SceneRunOptions opts;
                opts.quiet = true;
                opts.render = args.render;
                opts.frames_as_states = args.render && sweep.movie;
                opts.progress = false;
                opts.progress_log_every_s = args.progress == ProgressMode::log ? args.progress_log_s : 0.0;
                opts.report_failure = false;  // the sweep reports each run's failure itself
                opts.observers = {&stats};
                const fs::path checkpoint = run_dir / kCheckpointFile;
                SceneRun r;
                if (fs::exists(checkpoint)) {
                    opts.resume = true;
                    try {
                        r = run_open_draw(scene, run_dir, opts);
                        out.how = Outcome::How::resumed;
                    } catch (const CheckpointError& e) {  // of another scene or build: the run starts again
                        {
                            const std::lock_guard lock(print);
                            std::fprintf(stderr, "run %d (%s): %s; running it again\n", run.index, run.label.c_str(), e.what());
                        }
                        fs::remove(checkpoint);
                        opts.resume = false;
                        stats = RunStatsObserver();
                    }
                }
                if (!opts.resume) r = run_open_draw(scene, run_dir, opts);
                out.exit_code = r.exit_code;
                if (!is_interrupted_exit_code(r.exit_code) && r.exit_code != kCheckpointedExit) {
                    out.row = sweep_table_row(sweep, run, r.result, stats.stats());
                    write_file_atomically(run_dir / kRowFile, identity + out.row);
                }
                char line[400];
                const std::string who = run.member >= 0 ? " member " + std::to_string(run.member) : "";
                std::snprintf(line, sizeof line, "run %d (%s%s): %s (verdict %s) at t = %.4g s, eps_T = %.5f, phi1 = %.2f deg",
                              run.index, run.label.c_str(), who.c_str(), r.result.status.c_str(), r.result.verdict.c_str(),
                              r.result.t_end_s, r.result.final_state.eps_T, r.result.final_state.phi1_deg);
                out.message = line;
                if (r.exit_code == 3) out.message += ": " + r.result.message;
                if (r.exit_code == kCheckpointedExit) out.message = "run " + std::to_string(run.index) + " (" + run.label +
                                                                    "): checkpointed at t = " + format_number(r.result.t_end_s) + " s";
            } catch (const FolderBusy& e) {  // the same run in another process (the same shard twice)
                out.exit_code = 2;
                out.message = "run " + std::to_string(run.index) + " (" + run.label + "): " + e.what();
            } catch (const std::exception& e) {
                out.exit_code = 1;
                out.message = "run " + std::to_string(run.index) + " (" + run.label + "): " + e.what();
            }
            out.done = true;
            const int n = ++finished;
            const std::lock_guard lock(print);
            if (tty) {
                const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                std::fprintf(stderr, "\r\033[Ksweep %s: %d/%zu runs done, %.0f s", sweep.name.c_str(), n, mine.size(), s);
                if (n == static_cast<int>(mine.size())) std::fprintf(stderr, "\n");
            } else if (!args.quiet) {
                std::printf("%s\n", out.message.c_str());
                std::fflush(stdout);
            }
        }
    };
    std::vector<std::thread> pool;
    const int threads = std::max(1, std::min<int>(sweep.jobs, static_cast<int>(mine.size())));
    for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();

    int code = 0;
    long reused = 0, resumed = 0, checkpointed = 0, not_started = 0;
    for (const Outcome& o : outcomes) {
        reused += o.how == Outcome::How::reused;
        resumed += o.how == Outcome::How::resumed;
        not_started += o.how == Outcome::How::not_started;
        checkpointed += o.exit_code == kCheckpointedExit && o.how != Outcome::How::not_started;
    }
    if (reused + resumed > 0)
        say(args.quiet, "sweep " + sweep.name + ": " + std::to_string(reused) + " runs finished earlier (rows kept), " +
                            std::to_string(resumed) + " resumed from checkpoints, " +
                            std::to_string(static_cast<long>(mine.size()) - reused - resumed - not_started) + " run now");
    if (checkpointed + not_started > 0 && checkpoint_requested()) {
        std::fprintf(stderr, "sweep %s: stopped on %s: %ld runs checkpointed, %ld not started; the same command "
                     "continues (finished runs keep their rows)\n",
                     sweep.name.c_str(), checkpoint_signal_name(), checkpointed, not_started);
        return kCheckpointedExit;
    }
    for (const Outcome& o : outcomes) {
        if (is_interrupted_exit_code(o.exit_code)) code = o.exit_code;
        else if ((o.exit_code == 1 || o.exit_code == 2) && !is_interrupted_exit_code(code)) code = o.exit_code;
        else if (o.exit_code == 3 && code == 0) code = 3;
        if (o.exit_code == 1 || o.exit_code == 2 || o.exit_code == 3) std::fprintf(stderr, "%s\n", o.message.c_str());
    }
    if (is_interrupted_exit_code(code) || code == 1 || code == 2) {
        std::fprintf(stderr, "sweep %s: %s; no table written (finished runs stay in %s)\n", sweep.name.c_str(),
                     is_interrupted_exit_code(code) ? "interrupted" : code == 2 ? "a run's folder is in use" : "a run failed", (dir / "runs").c_str());
        return code;
    }
    std::string table = sweep_table_header(sweep);
    for (const Outcome& o : outcomes) table += o.row;
    if (args.shard_count > 0) {
        const fs::path path = shard_table_path(dir, args.shard_index, args.shard_count);
        write_file_atomically(path, table);
        say(args.quiet, "shard table: " + path.string() + " (merge with: opendraw sweep " + args.scene_path + " --merge)");
        return code;
    }
    write_file_atomically(dir / "table.csv", table);
    const int plots = finish(sweep, dir, args.quiet);
    return code ? code : plots;
}

}  // namespace opendraw
