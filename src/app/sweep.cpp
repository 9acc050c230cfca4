#include "app/sweep.hpp"

#include "observe/folder_lock.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "app/ensemble_report.hpp"
#include "app/run.hpp"
#include "app/sweep_figures.hpp"
#include "app/sweep_table.hpp"
#include "observe/atomic_file.hpp"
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
};

void say(bool quiet, const std::string& line) {
    if (!quiet) std::printf("%s\n", line.c_str());
}

int finish(const Sweep& sweep, const fs::path& dir, bool quiet) {
    const fs::path table = dir / "table.csv";
    const Table rows = read_table(table);
    if (sweep.members > 1)
        for (const fs::path& written : write_ensemble_report(sweep, dir, rows)) say(quiet, "ensemble: " + written.string());
    for (const fs::path& written : draw_sweep_figures(sweep, dir, rows)) say(quiet, "plot: " + written.string());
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
            try {
                Scene scene = load_scene(sweep.scene_path, run.sets);
                scene.name = sweep.name + "/" + sweep_run_dir(sweep, "", run.index).filename().string();
                const fs::path run_dir = sweep_run_dir(sweep, dir, run.index);
                fs::create_directories(run_dir);
                const FolderLock run_lock(run_dir, FolderLock::Mode::exclusive,
                                          this_process_text("opendraw sweep " + args.scene_path));
                RunStatsObserver stats;
                SceneRunOptions opts;
                opts.quiet = true;
                opts.render = args.render;
                opts.progress = false;
                opts.report_failure = false;  // the sweep reports each run's failure itself
                opts.observers = {&stats};
                const SceneRun r = run_open_draw(scene, run_dir, opts);
                out.exit_code = r.exit_code;
                if (!is_interrupted_exit_code(r.exit_code)) out.row = sweep_table_row(sweep, run, r.result, stats.stats());
                char line[400];
                const std::string who = run.member >= 0 ? " member " + std::to_string(run.member) : "";
                std::snprintf(line, sizeof line, "run %d (%s%s): %s (verdict %s) at t = %.4g s, eps_T = %.5f, phi1 = %.2f deg",
                              run.index, run.label.c_str(), who.c_str(), r.result.status.c_str(), r.result.verdict.c_str(),
                              r.result.t_end_s, r.result.final_state.eps_T, r.result.final_state.phi1_deg);
                out.message = line;
                if (r.exit_code == 3) out.message += ": " + r.result.message;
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
