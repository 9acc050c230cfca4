// Checkpoint and resume (docs/clusters.md): a run stopped at a checkpoint and resumed, once or
// several times, writes the files an uninterrupted run writes, to the byte (summary.json's wall
// time aside), under every integrator, with perturbations, formation noise and a movie; a
// checkpoint that is truncated, corrupted, of another scene or of another build is refused and
// nothing is changed.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "app/run.hpp"
#include "cli_helpers.hpp"
#include "observe/archive.hpp"
#include "observe/checkpoint_file.hpp"
#include "observe/frame_store.hpp"
#include "scene/loader.hpp"
#include "video_probe.hpp"

namespace fs = std::filesystem;
using namespace opendraw;
using opendraw::testing::read_text;
using opendraw::testing::run_opendraw;
using opendraw::testing::scratch_dir;
using opendraw::testing::signal_and_wait;
using opendraw::testing::start_opendraw;
using opendraw::testing::wait_for_file;
using opendraw::testing::write_text;

namespace {

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// summary.json without its wall time, the one value a resumed run cannot share.
std::string summary_without_wall(const fs::path& dir) {
    return std::regex_replace(read_text(dir / "summary.json"), std::regex("\"wall_s\": *[-0-9.eE+]+"), "\"wall_s\": _");
}

// Every file of the folder but summary.json (the lock file aside), by name.
std::vector<std::pair<std::string, std::string>> files_of(const fs::path& dir) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (!e.is_regular_file()) continue;
        const std::string name = fs::relative(e.path(), dir).string();
        if (name == "summary.json" || name == ".opendraw.lock") continue;
        out.emplace_back(name, read_bytes(e.path()));
    }
    std::sort(out.begin(), out.end());
    return out;
}

void expect_same_outputs(const fs::path& a, const fs::path& b, const std::string& what) {
    EXPECT_EQ(summary_without_wall(a), summary_without_wall(b)) << what;
    const auto fa = files_of(a), fb = files_of(b);
    ASSERT_EQ(fa.size(), fb.size()) << what;
    for (std::size_t i = 0; i < fa.size(); ++i) {
        EXPECT_EQ(fa[i].first, fb[i].first) << what;
        EXPECT_TRUE(fa[i].second == fb[i].second) << what << ": " << fa[i].first << " differs";
    }
}

// One run into `dir`: stopped at the given steps (each a checkpoint, then a resume), to the end.
// Returns the exit codes of its parts.
std::vector<int> run_in_parts(const Scene& scene, const fs::path& dir, const std::vector<long>& stops, bool render,
                              bool frames_as_states = false) {
    fs::create_directories(dir);
    std::vector<int> codes;
    for (std::size_t part = 0; part <= stops.size(); ++part) {
        SceneRunOptions o;
        o.quiet = true;
        o.render = render;
        o.frames_as_states = frames_as_states;
        o.report_failure = false;
        o.resume = part > 0;
        o.checkpoint_stop_at_call = part < stops.size() ? stops[part] : -1;
        codes.push_back(run_open_draw(scene, dir, o).exit_code);
    }
    return codes;
}

const char* kIntegrators[] = {"seulex", "rodas", "gbs", "dop853", "rkc", "richardson_euler"};

// A drop of the modulus with ramps (breakpoints inside the run), formation noise (the random
// stream travels in the state), profiles; 20 ms at N = 20.
std::string transient_scene() {
    return "name: ck\n"
           "numerics: {nodes: 20}\n"
           "time: {end_s: 0.02, sample_interval_s: 2.0e-4}\n"
           "perturbations:\n"
           "  - {quantity: youngs_modulus, shape: linear, start_s: 0.004, duration_s: 0.006, ramp_s: 0.002, factor: 0.8}\n"
           "ensemble: {members: 2, member: 1, seed: 7, formation: {cv: 0.05, correlation_length_m: 0.05}}\n"
           "outputs: {profiles_at_s: [0.01, 0.02]}\n";
}

TEST(Checkpoint, ResumedRunsWriteTheUninterruptedFilesUnderEveryIntegrator) {
    const fs::path dir = scratch_dir("ck_integrators");
    write_text(dir / "s.yaml", transient_scene());
    for (const char* integrator : kIntegrators) {
        const Scene scene = load_scene((dir / "s.yaml").string(), {std::string("numerics.integrator=") + integrator});
        ASSERT_FALSE(scene.ensemble.is_ensemble()) << "one member runs alone";
        const fs::path whole = dir / (std::string(integrator) + "_whole");
        ASSERT_EQ(run_in_parts(scene, whole, {}, false), std::vector<int>{0});
        // The steps it took: the parts below stop before the first step, early, mid-run, and
        // twice more in one run.
        const std::string summary = read_text(whole / "summary.json");
        std::smatch m;
        ASSERT_TRUE(std::regex_search(summary, m, std::regex("\"steps\": *([0-9]+)"))) << summary;
        const long steps = std::stol(m[1]);
        ASSERT_GT(steps, 20) << integrator;
        for (const std::vector<long>& stops : std::vector<std::vector<long>>{{0}, {3}, {steps / 2}, {steps / 5, steps / 3, 0}}) {
            std::string label = std::string(integrator) + " stopped at";
            for (long s : stops) label += " " + std::to_string(s);
            const fs::path parts = dir / (std::string(integrator) + "_parts");
            fs::remove_all(parts);
            std::vector<int> expected(stops.size(), kCheckpointedExit);
            expected.push_back(0);
            EXPECT_EQ(run_in_parts(scene, parts, stops, false), expected) << label;
            EXPECT_FALSE(fs::exists(parts / kCheckpointFile)) << label << ": a finished run keeps no checkpoint";
            expect_same_outputs(whole, parts, label);
        }
    }
    fs::remove_all(dir);
}

// The movie (MP4 and PNG frames), the snapshots and the inset's history: stopped before the
// movie starts, inside a segment and twice more; and a composite movie, whose plot panels show
// the history of every sample (outputs.movie.layout).
void expect_resumed_movie_is_the_same(const std::string& layout) {
    const fs::path dir = scratch_dir("ck_movie");
    write_text(dir / "s.yaml",
               "name: ckm\nnumerics: {nodes: 20}\ntime: {end_s: 0.012, sample_interval_s: 1.0e-4}\n"
               "outputs:\n  snapshots: [0.006]\n  snapshot_width: 320\n  snapshot_height: 180\n"
               "  movie: {fps: 10, sim_seconds_per_video_second: 0.002, start_s: 0.002, width: 320, height: 180,"
               " format: both" + layout + "}\n");
    const Scene scene = load_scene((dir / "s.yaml").string());
    ASSERT_EQ(run_in_parts(scene, dir / "whole", {}, true), std::vector<int>{0});
    const auto v = opendraw::testing::probe_video((dir / "whole" / "movie.mp4").string());
    ASSERT_GT(v.frames, 2 * 2 * 10) << "the movie spans more than two segments of 2 s";
    const long steps = std::stol(std::regex_replace(read_text(dir / "whole" / "summary.json"),
                                                    std::regex("(.|\\n)*\"steps\": *([0-9]+)(.|\\n)*"), "$2"));
    for (const std::vector<long>& stops : std::vector<std::vector<long>>{{2}, {steps / 2}, {steps / 4, steps / 3, steps / 4}}) {
        const fs::path parts = dir / "parts";
        fs::remove_all(parts);
        std::string label = "movie stopped at";
        for (long s : stops) label += " " + std::to_string(s);
        std::vector<int> expected(stops.size(), kCheckpointedExit);
        expected.push_back(0);
        EXPECT_EQ(run_in_parts(scene, parts, stops, true), expected) << label;
        expect_same_outputs(dir / "whole", parts, label);
    }
    fs::remove_all(dir);
}

TEST(Checkpoint, ResumedMovieIsTheSameMovie) { expect_resumed_movie_is_the_same(""); }

TEST(Checkpoint, ResumedCompositeMovieIsTheSameMovie) {
    expect_resumed_movie_is_the_same(", layout: {panels: [eps_T, phi1_deg], panel_width_px: 160}");
}

// A sweep movie plot's runs keep their frames as states (frames.states): a resumed run keeps
// those taken before its checkpoint and writes the same file.
TEST(Checkpoint, ResumedFrameStatesAreTheSame) {
    const fs::path dir = scratch_dir("ck_states");
    write_text(dir / "s.yaml", "name: cks\nnumerics: {nodes: 20}\ntime: {end_s: 0.012, sample_interval_s: 1.0e-4}\n"
                               "outputs:\n  movie: {fps: 10, sim_seconds_per_video_second: 0.002, start_s: 0.002}\n");
    const Scene scene = load_scene((dir / "s.yaml").string());
    ASSERT_EQ(run_in_parts(scene, dir / "whole", {}, true, true), std::vector<int>{0});
    ASSERT_TRUE(fs::exists(dir / "whole" / kFrameStatesFile));
    EXPECT_FALSE(fs::exists(dir / "whole" / "movie.mp4"));
    EXPECT_EQ(read_frame_states(dir / "whole" / kFrameStatesFile).size(), 51u);  // 2 to 12 ms, every 0.2 ms
    const long steps = std::stol(std::regex_replace(read_text(dir / "whole" / "summary.json"),
                                                    std::regex("(.|\\n)*\"steps\": *([0-9]+)(.|\\n)*"), "$2"));
    ASSERT_EQ(run_in_parts(scene, dir / "parts", {steps / 3, steps / 3}, true, true),
              (std::vector<int>{kCheckpointedExit, kCheckpointedExit, 0}));
    expect_same_outputs(dir / "whole", dir / "parts", "frame states stopped twice");
    fs::remove_all(dir);
}

// A checkpoint written by the clock (outputs.checkpoint_every_s) leaves the run as it was: the
// outputs equal those of a run without checkpoints, and a run killed outright (SIGKILL, no
// warning) resumes from the last one to the same files.
TEST(Checkpoint, PeriodicCheckpointsChangeNothingAndSurviveAKill) {
    const fs::path dir = scratch_dir("ck_clock");
    write_text(dir / "s.yaml", "name: ckc\ntime: {end_s: 0.5, sample_interval_s: 1.0e-4}\nnumerics: {integrator: richardson_euler}\n"
                               "outputs: {checkpoint_every_s: 0.05}\n");
    write_text(dir / "never.yaml", "name: ckc\ntime: {end_s: 0.5, sample_interval_s: 1.0e-4}\nnumerics: {integrator: richardson_euler}\n"
                                   "outputs: {checkpoint_every_s: 0}\n");
    ASSERT_EQ(run_opendraw(dir, "run never.yaml --out never --no-render --quiet", 120).exit_code, 0);
    const pid_t pid = start_opendraw(dir, {"run", "s.yaml", "--out", "killed", "--no-render"});
    const fs::path checkpoint = dir / "killed" / kCheckpointFile;
    wait_for_file(checkpoint, 0, 10);
    std::this_thread::sleep_for(std::chrono::milliseconds(120));
    const int status = signal_and_wait(pid, SIGKILL);
    ASSERT_TRUE(fs::exists(checkpoint)) << "no periodic checkpoint was written";
    if (WIFSIGNALED(status)) {  // else the run finished first, and removed its checkpoint: too fast a host
        const auto r = run_opendraw(dir, "run s.yaml --out killed --no-render --resume --quiet", 120);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        EXPECT_EQ(read_text(dir / "never" / "timeseries.csv"), read_text(dir / "killed" / "timeseries.csv"));
    }
    ASSERT_EQ(run_opendraw(dir, "run s.yaml --out whole --no-render --quiet", 120).exit_code, 0);
    EXPECT_EQ(read_text(dir / "never" / "timeseries.csv"), read_text(dir / "whole" / "timeseries.csv"));
    EXPECT_FALSE(fs::exists(dir / "whole" / kCheckpointFile));
    fs::remove_all(dir);
}

// The command line: SIGTERM checkpoints (exit 75), --resume finishes, and a second --resume or a
// plain run into a checkpointed folder are refused.
TEST(Checkpoint, SigtermThenResumeOnTheCommandLine) {
    const fs::path dir = scratch_dir("ck_cli");
    write_text(dir / "s.yaml", "name: ckt\ntime: {end_s: 2, sample_interval_s: 1.0e-3}\nnumerics: {integrator: richardson_euler}\n");
    ASSERT_EQ(run_opendraw(dir, "run s.yaml --out whole --no-render --quiet", 300).exit_code, 0);
    const pid_t pid = start_opendraw(dir, {"run", "s.yaml", "--out", "parts", "--no-render"});
    wait_for_file(dir / "parts" / "timeseries.csv.partial", 5000, 10);
    const int status = signal_and_wait(pid, SIGTERM);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), kCheckpointedExit);
    auto r = run_opendraw(dir, "run s.yaml --out parts --no-render", 60);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
    r = run_opendraw(dir, "run s.yaml --out parts --no-render --resume --quiet", 300);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    expect_same_outputs(dir / "whole", dir / "parts", "SIGTERM");
    r = run_opendraw(dir, "run s.yaml --out parts --no-render --resume", 60);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("checkpoint.bin: missing"), std::string::npos) << r.output;
    fs::remove_all(dir);
}

// Refused checkpoints: exit 2 naming the file and the reason, and nothing changed (the
// checkpoint and the partial rows keep their bytes).
TEST(Checkpoint, BadCheckpointsAreRefusedAndNothingChanges) {
    const fs::path dir = scratch_dir("ck_bad");
    write_text(dir / "s.yaml", "name: ckb\ntime: {end_s: 0.01, sample_interval_s: 1.0e-4}\nnumerics: {nodes: 20}\n"
                               "outputs: {snapshots: [0.005], snapshot_width: 320, snapshot_height: 180}\n");
    const Scene scene = load_scene((dir / "s.yaml").string());
    // A checkpointed folder to spoil in several ways.
    SceneRunOptions o;
    o.quiet = true, o.render = false, o.report_failure = false, o.checkpoint_stop_at_call = 40;
    fs::create_directories(dir / "good");
    ASSERT_EQ(run_open_draw(scene, dir / "good", o).exit_code, kCheckpointedExit);
    const std::string good = read_bytes(dir / "good" / kCheckpointFile);
    const std::string rows = read_bytes(dir / "good" / "timeseries.csv.partial");

    CheckpointHeader header;
    const std::string payload = read_checkpoint_file(dir / "good" / kCheckpointFile, scene, header);
    const struct {
        std::string name, message;
        std::string bytes;  // empty: made below
    } cases[] = {
        {"truncated", "truncated", good.substr(0, good.size() / 2)},
        {"empty", "not an opendraw checkpoint", std::string()},
        {"flipped", "checksum", [&] {
             std::string b = good;
             b[b.size() / 2] ^= 0x10;
             return b;
         }()},
        {"not_one", "not an opendraw checkpoint", std::string("PNG\r\n\x1a\n and so on")},
    };
    for (const auto& c : cases) {
        const fs::path d = dir / c.name;
        fs::create_directories(d);
        write_text(d / kCheckpointFile, c.bytes);
        fs::copy_file(dir / "good" / "timeseries.csv.partial", d / "timeseries.csv.partial");
        const auto r = run_opendraw(dir, "run s.yaml --out " + c.name + " --no-render --resume", 60);
        EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
        EXPECT_NE(r.output.find(kCheckpointFile), std::string::npos) << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ": " << r.output;
        EXPECT_EQ(read_bytes(d / kCheckpointFile), c.bytes) << c.name;
        EXPECT_EQ(read_bytes(d / "timeseries.csv.partial"), rows) << c.name;
        EXPECT_FALSE(fs::exists(d / "summary.json"));
    }
    // Another scene (a --set changes the resolved scene), another build, and pictures where the
    // checkpoint had none.
    {
        const auto r = run_opendraw(dir, "run s.yaml --out good --no-render --resume --set machine.draw=0.031", 60);
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find("written for another scene"), std::string::npos) << r.output;
    }
    {
        fs::create_directories(dir / "other_build");
        CheckpointHeader other = header;
        other.build_id = "0123456789abcdef";
        write_checkpoint_file(dir / "other_build" / kCheckpointFile, other, payload);
        fs::copy_file(dir / "good" / "timeseries.csv.partial", dir / "other_build" / "timeseries.csv.partial");
        const auto r = run_opendraw(dir, "run s.yaml --out other_build --no-render --resume", 60);
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find("another build"), std::string::npos) << r.output;
    }
    {
        const auto r = run_opendraw(dir, "run s.yaml --out good --resume", 60);
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find("without pictures"), std::string::npos) << r.output;
    }
    // The rows file cut short behind the checkpoint's back.
    {
        fs::create_directories(dir / "short_rows");
        fs::copy_file(dir / "good" / kCheckpointFile, dir / "short_rows" / kCheckpointFile);
        write_text(dir / "short_rows" / "timeseries.csv.partial", "t_s\n");
        const auto r = run_opendraw(dir, "run s.yaml --out short_rows --no-render --resume", 60);
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find("shorter than the checkpoint"), std::string::npos) << r.output;
        EXPECT_EQ(read_text(dir / "short_rows" / "timeseries.csv.partial"), "t_s\n");
    }
    EXPECT_EQ(read_bytes(dir / "good" / kCheckpointFile), good);
    const auto r = run_opendraw(dir, "run s.yaml --out good --no-render --resume --quiet", 60);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    fs::remove_all(dir);
}

}  // namespace
