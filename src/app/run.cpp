#include "app/run.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "app/image_outputs.hpp"
#include "app/sweep.hpp"
#include "experiments/buckling.hpp"
#include "observe/atomic_file.hpp"
#include "observe/checkpoint_file.hpp"
#include "observe/folder_lock.hpp"
#include "observe/frame_store.hpp"
#include "observe/summary.hpp"
#include "observe/writers.hpp"
#include "scene/loader.hpp"
#include "scene/sweep_loader.hpp"
#include "sim/simulation.hpp"

namespace opendraw {

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_interrupted = 0;  // the signal's number, 0 while none came
volatile std::sig_atomic_t g_checkpoint = 0;   // likewise for the checkpoint signals
void on_interrupt(int signal) { g_interrupted = signal; }
void on_checkpoint(int signal) { g_checkpoint = signal; }
constexpr int kInterruptSignals[] = {SIGINT, SIGHUP};
constexpr int kCheckpointSignals[] = {SIGTERM, SIGUSR1, SIGUSR2};

const char* signal_name(int signal) {
    switch (signal) {
        case SIGTERM: return "SIGTERM";
        case SIGHUP: return "SIGHUP";
        case SIGUSR1: return "SIGUSR1";
        case SIGUSR2: return "SIGUSR2";
        default: return "SIGINT";
    }
}

// The run's checkpoint schedule: a signal stops it, the wall clock only writes one.
class CheckpointClock {
public:
    CheckpointClock(double every_s, long stop_at_call)
        : every_s_(every_s), stop_at_call_(stop_at_call), next_(Clock::now() + to_duration(every_s)) {}
    CheckpointAction due() {
        const long call = calls_++;
        if (g_checkpoint || call == stop_at_call_) return CheckpointAction::write_and_stop;
        if (every_s_ <= 0 || call % 64 != 63) return CheckpointAction::none;  // the clock every 64 steps
        const auto now = Clock::now();
        if (now < next_) return CheckpointAction::none;
        next_ = now + to_duration(every_s_);
        return CheckpointAction::write;
    }

private:
    using Clock = std::chrono::steady_clock;
    static Clock::duration to_duration(double s) {
        return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::min(s, 1e9)));
    }
    double every_s_;
    long stop_at_call_;
    Clock::time_point next_;
    long calls_ = 0;
};

void say(bool quiet, const std::string& line) {
    if (!quiet) std::fprintf(stdout, "%s\n", line.c_str());
}

int run_buckling(const Scene& scene, const fs::path& dir, bool quiet) {
    const auto t0 = std::chrono::steady_clock::now();
    const BucklingResult r = solve_buckling(scene);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_file_atomically(dir / "summary.json", buckling_summary_json(scene, r, wall));
    if (!r.converged) {
        std::fprintf(stderr, "%s: buckling solve did not reach a residual below %g N (reached %g N)\n",
                     scene.source_file.c_str(), scene.buckling.residual_N, r.residual_N);
        return 3;
    }
    char buf[200];
    std::snprintf(buf, sizeof buf, "buckling N=%d eps=%g: Fx = %.10g N, yR = %.7e m^2 (residual %.2g N)",
                  scene.buckling.nodes, scene.buckling.compression, r.Fx_N, r.yR_m2, r.residual_N);
    say(quiet, buf);
    say(quiet, "wrote " + (dir / "summary.json").string());
    return 0;
}

}  // namespace

InterruptScope::InterruptScope() {
    for (int signal : kInterruptSignals) std::signal(signal, on_interrupt);
    for (int signal : kCheckpointSignals) std::signal(signal, on_checkpoint);
}
InterruptScope::~InterruptScope() {
    for (int signal : kInterruptSignals) std::signal(signal, SIG_DFL);
    for (int signal : kCheckpointSignals) std::signal(signal, SIG_DFL);
}

bool checkpoint_requested() { return g_checkpoint != 0; }
bool interrupt_requested() { return g_interrupted != 0; }
const char* checkpoint_signal_name() { return signal_name(g_checkpoint); }

int interrupted_exit_code() { return 128 + (g_interrupted ? static_cast<int>(g_interrupted) : SIGINT); }

namespace {

// outputs.movie.slow_down.at_break: the break's time comes from a first pass of the same scene
// without pictures, which stops there; the movie then slows down around it. The pictured run
// lands on its frames' instants, so its steps differ from the first pass's at the rounding level
// and its break may come microseconds apart (or, at a threshold, not at all): the slow-down,
// width_s wide, is placed where the first pass broke.
Scene with_break_instant(const Scene& scene, bool quiet) {
    Scene first = scene;
    first.time.stop_at_break = true;
    first.outputs.movie.enabled = false;
    first.outputs.snapshot_times_s.clear();
    RunOptions o;
    o.images = false;
    o.progress = false;
    o.cancel = &g_interrupted;
    if (!quiet) std::fprintf(stdout, "%s: finding the break for the movie's slow-down (a first pass without pictures)\n", scene.name.c_str());
    const RunResult r = simulate(first, {}, o);
    Scene out = scene;
    if (r.break_time_s >= 0) {
        out.outputs.movie.slow_down.at_s.push_back(r.break_time_s);
        std::sort(out.outputs.movie.slow_down.at_s.begin(), out.outputs.movie.slow_down.at_s.end());
    }
    if (!quiet)
        std::fprintf(stdout, "%s: %s\n", scene.name.c_str(),
                     r.break_time_s >= 0 ? ("the movie slows down around the break at t = " + format_number(r.break_time_s) + " s").c_str()
                                         : "no break in the first pass: the movie does not slow down for one");
    return out;
}

}  // namespace

SceneRun run_open_draw(const Scene& given_scene, const fs::path& dir, const SceneRunOptions& run_opts) {
    const bool quiet = run_opts.quiet, render = run_opts.render;
    const bool break_pass = render && given_scene.outputs.movie.enabled && given_scene.outputs.movie.slow_down.at_break;
    const Scene scene = break_pass ? with_break_instant(given_scene, quiet) : given_scene;
    RunOptions opts;
    opts.images = render && scene.outputs.any_image();
    const fs::path checkpoint_path = dir / kCheckpointFile;
    // The checkpoint is read and checked before any output file is opened.
    CheckpointHeader header{build_id(), scene_hash(scene), scene.name, 0.0};
    // Frames kept as states go to a FrameStore, and the pictures are the snapshots alone.
    const bool states = opts.images && run_opts.frames_as_states && scene.outputs.movie.enabled;
    header.scene_name += !opts.images ? " (no pictures)" : states ? " (pictures, frame states)" : " (pictures)";  // the observers differ
    std::string payload;
    if (run_opts.resume) {
        CheckpointHeader stored;
        payload = read_checkpoint_file(checkpoint_path, scene, stored);
        if (stored.scene_name != header.scene_name)
            throw CheckpointError(checkpoint_path.string() + ": written by a run " +
                                  (opts.images ? "without pictures (--no-render)" : "with pictures") +
                                  "; resume it the same way");
        opts.resume = &payload;
    }
    TimeseriesWriter timeseries(dir, run_opts.resume);
    ProfileWriter profiles(dir);
    opts.progress = run_opts.progress && !quiet && isatty(fileno(stderr));
    opts.progress_log_every_s = run_opts.progress_log_every_s;
    if (opts.progress_log_every_s > 0) opts.progress = false;
    opts.cancel = &g_interrupted;  // set only inside an InterruptScope
    // No picture asked for (or --no-render): no GL context, no renderer, no encoder.
    Scene picture_scene = scene;
    if (states) picture_scene.outputs.movie.enabled = false;
    std::unique_ptr<ImageOutputs> images;
    if (opts.images && picture_scene.outputs.any_image())
        images = run_opts.resume ? std::make_unique<ImageOutputs>(picture_scene, dir, ImageOutputs::Resume{})
                                 : std::make_unique<ImageOutputs>(picture_scene, dir);
    FrameStore frame_states;
    std::vector<Observer*> observers = {&timeseries, &profiles};
    if (images) observers.push_back(images.get());
    if (states) observers.push_back(&frame_states);
    observers.insert(observers.end(), run_opts.observers.begin(), run_opts.observers.end());
    CheckpointClock clock(scene.outputs.checkpoint_every_s, run_opts.checkpoint_stop_at_call);
    CheckpointHooks hooks;
    hooks.due = [&] { return clock.due(); };
    hooks.write = [&](const std::string& bytes, double t_s) {
        header.t_s = t_s;
        write_checkpoint_file(checkpoint_path, header, bytes);
    };
    opts.checkpoint = &hooks;
    const RunResult r = simulate(scene, observers, opts);
    if (r.status == "checkpointed") {
        if (images) images->suspend();
        if (run_opts.report_failure)
            std::fprintf(stderr, "%s: checkpointed on %s at t = %.6g s in %s; continue with --resume\n",
                         scene.source_file.c_str(), signal_name(g_checkpoint), r.t_end_s, checkpoint_path.c_str());
        return {kCheckpointedExit, r};
    }
    if (r.status == "interrupted") {
        if (images) images->abandon();
        if (run_opts.report_failure)
            std::fprintf(stderr, "interrupted by %s at t = %.6g s; the rows so far are in %s (no summary.json written)%s\n",
                         signal_name(g_interrupted), r.t_end_s, (dir / "timeseries.csv.partial").c_str(),
                         fs::exists(dir / "movie.incomplete.mp4") ? "; frames so far in movie.incomplete.mp4" : "");
        return {interrupted_exit_code(), r};
    }
    if (images) {
        if (r.status == "diverged") images->abandon();
        else images->commit();
    }
    if (states) frame_states.write(dir / kFrameStatesFile);
    timeseries.commit();
    profiles.commit();
    write_file_atomically(dir / "summary.json", open_draw_summary_json(scene, r));
    fs::remove(checkpoint_path);  // the outputs are whole: nothing to resume
    if (r.status == "diverged") {
        if (run_opts.report_failure)
            std::fprintf(stderr, "%s: %s (status diverged, outputs in %s)\n", scene.source_file.c_str(),
                         r.message.c_str(), dir.c_str());
        return {3, r};
    }
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "%s: status %s at t = %.6g s: eps_T = %.5f, eps_max = %.5f, phi1 = %.3f deg, %d nodes, %ld "
                  "releases (%ld steps, %.1f s)",
                  scene.name.c_str(), r.status.c_str(), r.t_end_s, r.final_state.eps_T, r.final_state.eps_max,
                  r.final_state.phi1_deg, r.final_state.nodes, r.final_state.releases, r.steps, r.wall_s);
    say(quiet, buf);
    if (r.break_time_s >= 0) {
        std::snprintf(buf, sizeof buf, "web break: eps_max crossed %.4g at t = %.6g s", scene.web.break_strain,
                      r.break_time_s);
        say(quiet, buf);
    }
    std::string files = "summary.json,timeseries.csv";
    if (!scene.outputs.profile_times_s.empty()) files += ",profile_*.csv";
    if (opts.images && !scene.outputs.snapshot_times_s.empty()) files += ",snapshot_*.png";
    const MovieOutput& movie = picture_scene.outputs.movie;
    if (opts.images && movie.enabled && movie.format != MovieFormat::png) files += ",movie.mp4";
    if (opts.images && movie.enabled && movie.format != MovieFormat::mp4) files += ",frames/";
    if (states) files += std::string(",") + kFrameStatesFile;
    say(quiet, "wrote " + dir.string() + "/{" + files + "}");
    if (opts.images && movie.enabled && movie.format != MovieFormat::png)
        say(quiet, "movie: " + (dir / "movie.mp4").string());
    return {0, r};
}

int validate_command(const CliArgs& args) {
    if (args.scene_path.ends_with(".sweep.yaml")) {
        const Sweep sweep = load_sweep(args.scene_path, args.sets);
        std::printf("%s: ok (sweep '%s', %zu runs of %s)\n", args.scene_path.c_str(), sweep.name.c_str(), sweep.runs.size(),
                    sweep.scene_path.c_str());
        return 0;
    }
    const Scene scene = load_scene(args.scene_path, args.sets);
    std::printf("%s: ok (scene '%s')\n", args.scene_path.c_str(), scene.name.c_str());
    return 0;
}

int run_command(const CliArgs& args) {
    if (args.scene_path.ends_with(".sweep.yaml")) {
        std::fprintf(stderr, "%s: a sweep file; valid: opendraw sweep %s\n", args.scene_path.c_str(), args.scene_path.c_str());
        return 2;
    }
    // Everything about the input is checked before any folder is created or touched.
    const Scene scene = load_scene(args.scene_path, args.sets);
    // An ensemble's members run as the runs of a one-cell sweep (its pool, table and report).
    if (scene.ensemble.is_ensemble()) {
        CliArgs sweep_args = args;
        sweep_args.render = !args.no_render && scene.outputs.any_image();
        return run_sweep(ensemble_sweep(args.scene_path, args.sets, scene), sweep_args);
    }
    const fs::path dir = args.out_dir ? fs::path(*args.out_dir) : fs::path("renders") / scene.name;
    if (fs::exists(dir) && !fs::is_directory(dir)) {
        std::fprintf(stderr, "%s: --out: exists and is not a directory\n", dir.c_str());
        return 2;
    }
    fs::create_directories(dir);
    std::optional<FolderLock> lock;
    try {
        lock.emplace(dir, FolderLock::Mode::exclusive, this_process_text("opendraw run " + args.scene_path));
    } catch (const FolderBusy& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    const fs::path checkpoint = dir / kCheckpointFile;
    if (scene.experiment == Experiment::buckling && args.resume) {
        std::fprintf(stderr, "--resume: the buckling experiment is one solve and has no checkpoint; valid: without --resume\n");
        return 2;
    }
    if (args.resume && !fs::exists(checkpoint)) {
        std::fprintf(stderr, "%s: missing; --resume continues a run that was checkpointed (on SIGTERM, SIGUSR1, SIGUSR2 "
                     "or every outputs.checkpoint_every_s)\n", checkpoint.c_str());
        return 2;
    }
    if (!args.resume && fs::exists(checkpoint)) {
        std::fprintf(stderr, "%s: a checkpointed run is in this folder; valid: --resume to continue it, or remove the "
                     "file (or choose another --out) to start afresh\n", checkpoint.c_str());
        return 2;
    }
    if (fs::exists(dir / "summary.json") && !args.resume)
        say(args.quiet, "note: " + dir.string() + " holds a previous run; its files are replaced as this run completes");
    if (scene.experiment == Experiment::buckling) return run_buckling(scene, dir, args.quiet);
    const InterruptScope interrupts;
    SceneRunOptions opts;
    opts.quiet = args.quiet;
    opts.render = !args.no_render;
    opts.resume = args.resume;
    opts.progress = args.progress == ProgressMode::tty;
    opts.progress_log_every_s = args.progress == ProgressMode::log ? args.progress_log_s : 0.0;
    try {
        return run_open_draw(scene, dir, opts).exit_code;
    } catch (const CheckpointError& e) {  // checked before any output file is touched
        std::fprintf(stderr, "%s; nothing was changed\n", e.what());
        return 2;
    }
}

}  // namespace opendraw
