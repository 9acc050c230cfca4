// Sweeps (docs/sweeps.md): the sweep file's checks, the run order, and that sharded-and-merged
// sweeps give the unsharded table byte for byte.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "app/sweep_table.hpp"
#include "cli_helpers.hpp"
#include "scene/loader.hpp"
#include "scene/sweep_loader.hpp"

namespace fs = std::filesystem;
using namespace opendraw;
using namespace opendraw::testing;

namespace {

// A short, coarse scene: a few hundred steps per run, so a whole sweep takes well under a second.
constexpr const char* kScene =
    "name: tiny\n"
    "numerics:\n  nodes: 20\n"
    "time:\n  end_s: 0.004\n  sample_interval_s: 2.0e-4\n";

fs::path write_scene(const fs::path& dir) {
    write_text(dir / "tiny.yaml", kScene);
    return dir / "tiny.yaml";
}

std::string sweep_error(const std::string& text) {
    const fs::path dir = scratch_dir("sweep_err");
    write_scene(dir);
    write_text(dir / "s.sweep.yaml", text);
    try {
        load_sweep((dir / "s.sweep.yaml").string());
    } catch (const SceneError& e) {
        fs::remove_all(dir);
        return e.what();
    }
    fs::remove_all(dir);
    return "";
}

}  // namespace

TEST(Sweep, GridOrderFirstKeySlowestAndLabels) {
    const fs::path dir = scratch_dir("sweep_grid");
    write_scene(dir);
    write_text(dir / "g.sweep.yaml",
               "scene: tiny.yaml\n"
               "grid:\n  machine.speed_m_per_min: [1400, 1500]\n  machine.draw: [0.03, 0.035, 0.04]\n");
    const Sweep s = load_sweep((dir / "g.sweep.yaml").string(), {"time.end_s=0.002"});
    EXPECT_EQ(s.name, "g");  // the file stem without ".sweep"
    ASSERT_EQ(s.runs.size(), 6u);
    EXPECT_EQ(s.keys, (std::vector<std::string>{"machine.speed_m_per_min", "machine.draw"}));
    EXPECT_EQ(s.runs[1].values, (std::vector<std::string>{"1400", "0.035"}));
    EXPECT_EQ(s.runs[3].values, (std::vector<std::string>{"1500", "0.03"}));
    EXPECT_EQ(s.runs[3].label, "speed_m_per_min = 1500, draw = 0.03");
    // The command line's --set comes last, for every run; it may not set a swept key.
    EXPECT_EQ(s.runs[5].sets.back(), "time.end_s=0.002");
    try {
        load_sweep((dir / "g.sweep.yaml").string(), {"machine.draw=0.05"});
        ADD_FAILURE() << "a --set of a swept key was accepted";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("g.sweep.yaml:--set:machine.draw: is swept by this file"), std::string::npos)
            << e.what();
    }
    fs::remove_all(dir);
}

TEST(Sweep, BadInputNamesFileLineAndKey) {
    EXPECT_NE(sweep_error("scene: tiny.yaml\n").find("s.sweep.yaml:1:runs: give exactly one of runs"), std::string::npos);
    EXPECT_NE(sweep_error("scene: tiny.yaml\nrunz: []\n").find("s.sweep.yaml:2:runz: unknown key"), std::string::npos);
    EXPECT_NE(sweep_error("grid:\n  machine.draw: [0.03]\n").find("scene: missing"), std::string::npos);
    // A run whose override the scene loader rejects: the sweep's line, then the scene's own message.
    const std::string bad = sweep_error(
        "scene: tiny.yaml\nruns:\n  - label: ok\n    set: {machine.draw: 0.03}\n  - label: bad\n    set: {machine.drow: 0.03}\n");
    EXPECT_NE(bad.find("s.sweep.yaml:5:runs.1: run 1 (bad) does not load:"), std::string::npos) << bad;
    EXPECT_NE(bad.find("did you mean 'draw'; valid: "), std::string::npos) << bad;
    const std::string range = sweep_error("scene: tiny.yaml\ngrid:\n  machine.speed_m_per_min: [1400, -5]\n");
    EXPECT_NE(range.find("run 1 (speed_m_per_min = -5) does not load"), std::string::npos) << range;
    EXPECT_NE(range.find("valid: > 0 m/min"), std::string::npos) << range;
    // Plots are checked against the swept keys and the table's columns.
    EXPECT_NE(sweep_error("scene: tiny.yaml\ngrid: {machine.draw: [0.03]}\nplots:\n  - {kind: versus, name: a, x: machine.speed_m_per_min, y: eps_T_final}\n")
                  .find("'machine.speed_m_per_min' is not a swept key; valid: machine.draw"),
              std::string::npos);
    EXPECT_NE(sweep_error("scene: tiny.yaml\ngrid: {machine.draw: [0.03]}\nplots:\n  - {kind: overlay, name: a, y: eps_TT}\n")
                  .find("unknown column 'eps_TT'"),
              std::string::npos);
    EXPECT_NE(sweep_error("scene: tiny.yaml\ngrid: {machine.draw: [0.03]}\nplots:\n  - {kind: bars, name: a}\n")
                  .find("plots.0.kind: unknown or missing plot kind 'bars'; valid: overlay | versus | profile | map"),
              std::string::npos);
    EXPECT_NE(sweep_error("scene: tiny.yaml\nset: {machine.draw: 0.03}\ngrid: {machine.draw: [0.03]}\n").find("is also swept"),
              std::string::npos);
}

// The acceptance check of the sweep issue: shards 0/2 and 1/2 merged equal the unsharded table.
TEST(Sweep, ShardedAndMergedEqualsUnshardedByteForByte) {
    const fs::path dir = scratch_dir("sweep_shard");
    write_scene(dir);
    write_text(dir / "s.sweep.yaml",
               "name: s\nscene: tiny.yaml\n"
               "grid:\n  machine.speed_m_per_min: [1300, 1400, 1500]\n  machine.draw: [0.03, 0.04]\n"
               "plots:\n  - {kind: overlay, name: eps, y: eps_T}\n"
               "  - {kind: versus, name: vs, x: machine.speed_m_per_min, y: [eps_T_final, phi1_deg_final]}\n"
               "  - {kind: map, name: map, x: machine.speed_m_per_min, y: machine.draw}\n");
    const CommandResult whole = run_opendraw(dir, "sweep s.sweep.yaml --out whole --jobs 2");
    ASSERT_EQ(whole.exit_code, 0) << whole.output;
    for (const char* shard : {"0/2", "1/2"}) {
        const CommandResult r = run_opendraw(dir, std::string("sweep s.sweep.yaml --out split --shard ") + shard);
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    EXPECT_FALSE(fs::exists(dir / "split" / "table.csv"));  // shards write only their own tables
    EXPECT_FALSE(fs::exists(dir / "split" / "eps.png"));
    const CommandResult merged = run_opendraw(dir, "sweep s.sweep.yaml --out split --merge");
    ASSERT_EQ(merged.exit_code, 0) << merged.output;
    const std::string a = read_text(dir / "whole" / "table.csv"), b = read_text(dir / "split" / "table.csv");
    EXPECT_EQ(a, b);
    const Table t = read_table(dir / "whole" / "table.csv");
    ASSERT_EQ(t.rows.size(), 6u);
    for (std::size_t r = 0; r < t.rows.size(); ++r) EXPECT_EQ(t.rows[r][0], std::to_string(r));
    EXPECT_EQ(t.rows[3][t.column("machine.speed_m_per_min")], "1400");
    EXPECT_EQ(t.rows[3][t.column("machine.draw")], "0.04");
    for (const char* png : {"eps.png", "vs.png", "map.png", "eps.svg"}) {
        EXPECT_TRUE(fs::exists(dir / "whole" / png)) << png;
        EXPECT_TRUE(fs::exists(dir / "split" / png)) << png;
    }
    // The runs' own folders hold what `opendraw run` writes.
    EXPECT_TRUE(fs::exists(dir / "split" / "runs" / "005" / "timeseries.csv"));
    fs::remove_all(dir);
}

TEST(Sweep, MergeRefusesMissingOrStaleShards) {
    const fs::path dir = scratch_dir("sweep_merge");
    write_scene(dir);
    write_text(dir / "s.sweep.yaml", "scene: tiny.yaml\ngrid:\n  machine.draw: [0.03, 0.035, 0.04]\n");
    ASSERT_EQ(run_opendraw(dir, "sweep s.sweep.yaml --out o --shard 1/3 --quiet").exit_code, 0);
    CommandResult r = run_opendraw(dir, "sweep s.sweep.yaml --out o --merge");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("table.shard-0-of-3.csv: missing (shard 0 of 3 has not finished)"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "o" / "table.csv"));
    ASSERT_EQ(run_opendraw(dir, "sweep s.sweep.yaml --out o --shard 0/2 --quiet").exit_code, 0);
    r = run_opendraw(dir, "sweep s.sweep.yaml --out o --merge");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("shard tables of different splits"), std::string::npos) << r.output;
    r = run_opendraw(dir, "sweep s.sweep.yaml --shard 3/3");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("--shard I '3': valid: an integer in [0, 2]"), std::string::npos) << r.output;
    fs::remove_all(dir);
}

TEST(Sweep, TableQuotesLabelsAndReadsThemBack) {
    const fs::path dir = scratch_dir("sweep_quote");
    write_scene(dir);
    write_text(dir / "q.sweep.yaml",
               "scene: tiny.yaml\nruns:\n  - label: 'draw 3 %, \"nominal\"'\n    set: {machine.draw: 0.03}\n");
    ASSERT_EQ(run_opendraw(dir, "sweep q.sweep.yaml --out o --quiet").exit_code, 0);
    const std::string text = read_text(dir / "o" / "table.csv");
    EXPECT_NE(text.find("\n0,\"draw 3 %, \"\"nominal\"\"\",0.03,"), std::string::npos) << text;
    const Table t = read_table(dir / "o" / "table.csv");
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0][1], "draw 3 %, \"nominal\"");
    EXPECT_EQ(t.columns.size(), t.rows[0].size());
    // No break in this run: the cell is empty, never NaN.
    EXPECT_EQ(t.rows[0][t.column("break_time_s")], "");
    fs::remove_all(dir);
}

// Every figure scene uses the one material calibration (docs/figures.md, "Calibration"), and names it.
TEST(Sweep, FigureScenesShareOneCalibration) {
    int checked = 0;
    for (const auto& e : fs::directory_iterator(fs::path(OPENDRAW_SOURCE_DIR) / "scenes")) {
        const std::string f = e.path().filename().string();
        if (!f.ends_with(".sweep.yaml") || f == "runnability_map.sweep.yaml") continue;  // the map sweeps E
        const Sweep s = load_sweep(e.path().string());
        for (const SweepRun& run : s.runs) {
            const Scene scene = load_scene(s.scene_path, run.sets);
            EXPECT_DOUBLE_EQ(scene.web.youngs_modulus_Pa, 3.0e7) << f << " run " << run.index;
            EXPECT_EQ(scene.calibration, "E* = 25,500 N m/kg") << f;
            ++checked;
        }
    }
    EXPECT_GT(checked, 20);
}

// A sweep run again keeps the rows of finished runs, resumes checkpointed ones and reruns the
// rest: killed with SIGTERM mid-way (its running run checkpoints, exit 75) and rerun, it writes
// the table of an uninterrupted sweep, and a changed scene reruns every run.
TEST(Sweep, RerunKeepsFinishedRowsResumesCheckpointsAndRerunsChangedScenes) {
    const fs::path dir = scratch_dir("sweep_resume");
    write_text(dir / "slow.yaml", "name: slow\nnumerics: {integrator: richardson_euler}\n"
                                  "time: {end_s: 0.5, sample_interval_s: 1.0e-3}\n");
    // About 1 s a run, so that the second is still running when the signal comes.
    write_text(dir / "s.sweep.yaml", "name: s\nscene: slow.yaml\ngrid:\n  machine.speed_m_per_min: [1300, 1350, 1400]\n");
    const CommandResult whole = run_opendraw(dir, "sweep s.sweep.yaml --out whole --jobs 1", 300);
    ASSERT_EQ(whole.exit_code, 0) << whole.output;
    const std::string table = read_text(dir / "whole" / "table.csv");

    // Again: nothing runs.
    CommandResult again = run_opendraw(dir, "sweep s.sweep.yaml --out whole --jobs 1", 300);
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_NE(again.output.find("3 runs finished earlier (rows kept), 0 resumed from checkpoints, 0 run now"),
              std::string::npos) << again.output;
    EXPECT_EQ(read_text(dir / "whole" / "table.csv"), table);

    // Stopped with SIGTERM once the second run has started.
    const pid_t pid = start_opendraw(dir, {"sweep", "s.sweep.yaml", "--out", "parts", "--jobs", "1"});
    wait_for_file(dir / "parts" / "runs" / "001" / "timeseries.csv.partial", 2000, 30);
    const int status = signal_and_wait(pid, SIGTERM);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 75);
    EXPECT_FALSE(fs::exists(dir / "parts" / "table.csv"));
    EXPECT_TRUE(fs::exists(dir / "parts" / "runs" / "000" / "row.csv"));
    EXPECT_TRUE(fs::exists(dir / "parts" / "runs" / "001" / "checkpoint.bin"));
    EXPECT_FALSE(fs::exists(dir / "parts" / "runs" / "002" / "timeseries.csv.partial"));  // never started
    const std::string first_rows = read_text(dir / "parts" / "runs" / "000" / "timeseries.csv");
    CommandResult rest = run_opendraw(dir, "sweep s.sweep.yaml --out parts --jobs 1", 300);
    ASSERT_EQ(rest.exit_code, 0) << rest.output;
    EXPECT_NE(rest.output.find("1 runs finished earlier (rows kept), 1 resumed from checkpoints, 1 run now"),
              std::string::npos) << rest.output;
    EXPECT_EQ(read_text(dir / "parts" / "table.csv"), table);
    EXPECT_EQ(read_text(dir / "parts" / "runs" / "001" / "timeseries.csv"),
              read_text(dir / "whole" / "runs" / "001" / "timeseries.csv"));
    EXPECT_EQ(read_text(dir / "parts" / "runs" / "000" / "timeseries.csv"), first_rows);

    // A changed scene: every run again, and its resolved scene is recorded.
    CommandResult changed = run_opendraw(dir, "sweep s.sweep.yaml --out parts --jobs 1 --set machine.draw=0.031", 300);
    ASSERT_EQ(changed.exit_code, 0) << changed.output;
    EXPECT_EQ(changed.output.find("finished earlier"), std::string::npos) << changed.output;
    EXPECT_NE(read_text(dir / "parts" / "table.csv"), table);
    EXPECT_NE(read_text(dir / "parts" / "runs" / "002" / "scene.yaml").find("draw: 0.031"), std::string::npos);
    fs::remove_all(dir);
}
