// Command line (docs/outputs.md): bad input exits 2 with one line naming file:line:key and the valid
// range, and writes nothing; a good run writes the contracted files atomically.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <vector>

#include "cli_helpers.hpp"

using namespace opendraw::testing;
namespace fs = std::filesystem;

namespace {

struct BadInput {
    const char* label;
    const char* yaml;
    const char* extra_args;
    const char* must_contain;  // file:line:key (or file:--set:key)
};

const BadInput kBadInputs[] = {
    {"yaml_syntax", "name: x\nmachine:\n  speed_m_per_min: [1400\n", "", "bad.yaml:4:"},
    {"unknown_key", "name: x\nmachine:\n  sped_m_per_min: 1400\n", "", "bad.yaml:3:machine.sped_m_per_min: unknown key; did you mean 'speed_m_per_min'"},
    {"wrong_type", "machine:\n  speed_m_per_min: fast\n", "", "bad.yaml:2:machine.speed_m_per_min:"},
    {"wrong_type_integer", "numerics:\n  nodes: 40.5\n", "", "bad.yaml:2:numerics.nodes:"},
    {"nonpositive_mass", "web:\n  density_kg_per_m3: 0\n", "", "bad.yaml:2:web.density_kg_per_m3:"},
    {"nonpositive_length", "web:\n  thickness_m: -1e-4\n", "", "bad.yaml:2:web.thickness_m:"},
    {"nonpositive_radius", "geometry:\n  roll1_radius_m: 0\n", "", "bad.yaml:2:geometry.roll1_radius_m:"},
    {"nonpositive_stiffness", "web:\n  youngs_modulus_Pa: 0\n", "", "bad.yaml:2:web.youngs_modulus_Pa:"},
    {"nonpositive_viscosity", "web:\n  viscosity_m2_per_s: -3\n", "", "bad.yaml:2:web.viscosity_m2_per_s:"},
    {"too_few_nodes", "numerics:\n  nodes: 2\n", "", "bad.yaml:2:numerics.nodes:"},
    {"draw_at_minus_one", "machine:\n  draw: -1\n", "", "bad.yaml:2:machine.draw:"},
    {"rolls_overlap", "geometry:\n  center_distance_m: 1.3\n", "", "bad.yaml:2:geometry.center_distance_m:"},
    {"non_finite", "time:\n  end_s: .inf\n", "", "bad.yaml:2:time.end_s:"},
    {"not_a_number", "web:\n  width_m: .nan\n", "", "bad.yaml:2:web.width_m:"},
    {"sample_longer_than_run", "time:\n  end_s: 0.01\n  sample_interval_s: 0.1\n", "", "bad.yaml:3:time.sample_interval_s:"},
    {"unknown_set_path", "name: x\n", "--set machine.speeed_m_per_min=1600", "bad.yaml:--set:machine.speeed_m_per_min: unknown key; did you mean"},
    {"set_out_of_range", "name: x\n", "--set numerics.nodes=1", "bad.yaml:--set:numerics.nodes:"},
    // Issue 29: values the old range let through that hung a run or wrote without bound.
    {"roll2_adhesion_below_centrifugal", "adhesion:\n  roll2_J_per_m2: 0.5\n", "", "bad.yaml:2:adhesion.roll2_J_per_m2: too small"},
    {"rows_without_bound", "time:\n  end_s: 0.01\n  sample_interval_s: 1.0e-12\n", "", "bad.yaml:3:time.sample_interval_s: gives"},
    {"snapshots_without_bound", "time:\n  end_s: 0.01\noutputs:\n  snapshots: [SNAPSHOTS]\n", "", "bad.yaml:4:outputs.snapshots: 1001 instants"},
    {"frames_without_bound", "outputs:\n  movie:\n    sim_seconds_per_video_second: 1.0e-9\n", "", "bad.yaml:3:outputs.movie.sim_seconds_per_video_second: gives"},
};

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

// Readable parameter names in ctest's listing (found by gtest through ADL).
[[maybe_unused]] void PrintTo(const BadInput& b, std::ostream* os) { *os << b.label; }

}  // namespace

TEST_P(BadInputTest, ExitsTwoNamesTheKeyAndWritesNothing) {
    const BadInput& c = GetParam();
    const fs::path dir = scratch_dir(c.label);
    std::string yaml = c.yaml;
    if (const std::size_t at = yaml.find("SNAPSHOTS"); at != std::string::npos) {  // 1001 distinct instants
        std::string times;
        for (int i = 0; i <= 1000; ++i) times += (i ? ", " : "") + std::to_string(i * 1e-5);
        yaml.replace(at, 9, times);
    }
    write_text(dir / "bad.yaml", yaml);
    for (const char* cmd : {"run", "validate"}) {
        const std::string args = std::string(cmd) + " bad.yaml " + c.extra_args +
                                 (std::string(cmd) == "run" ? " --out out_dir" : "");
        const CommandResult r = run_opendraw(dir, args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.must_contain), std::string::npos) << "expected '" << c.must_contain << "' in:\n" << r.output;
        // The valid range, or for an unknown key the nearest valid one.
        if (std::string(c.label) != "yaml_syntax") {
            EXPECT_TRUE(r.output.find("valid") != std::string::npos || r.output.find("did you mean") != std::string::npos)
                << r.output;
        }
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
    }
    // Nothing was created: neither --out nor the default renders/ folder.
    std::vector<std::string> entries;
    for (const auto& e : fs::directory_iterator(dir)) entries.push_back(e.path().filename().string());
    EXPECT_EQ(entries, std::vector<std::string>{"bad.yaml"});
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(AllClasses, BadInputTest, ::testing::ValuesIn(kBadInputs),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(Cli, BadInputLeavesAPreviousRunUntouched) {
    const fs::path dir = scratch_dir("previous");
    fs::create_directories(dir / "out");
    write_text(dir / "out" / "summary.json", "previous\n");
    write_text(dir / "bad.yaml", "web:\n  width_m: 0\n");
    EXPECT_EQ(run_opendraw(dir, "run bad.yaml --out out").exit_code, 2);
    EXPECT_EQ(read_text(dir / "out" / "summary.json"), "previous\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator{}), 1);
    fs::remove_all(dir);
}

TEST(Cli, HelpPrintsTheUsageAndRunsNothing) {
    const fs::path dir = scratch_dir("help");
    write_text(dir / "ok.yaml", "name: ok\n");
    for (const std::string args : {"--help", "-h", "help", "run ok.yaml --help", "diff --help", "sweep -h"}) {
        const CommandResult r = run_opendraw(dir, args);
        EXPECT_EQ(r.exit_code, 0) << args;
        EXPECT_NE(r.output.find("usage: opendraw run SCENE.yaml"), std::string::npos) << args;
        EXPECT_NE(r.output.find("opendraw diff A.png B.png [--tolerance PERCENT] [--threshold LEVELS]"), std::string::npos)
            << args;
    }
    EXPECT_FALSE(fs::exists(dir / "renders"));
    EXPECT_EQ(run_opendraw(dir, "--frobnicate").exit_code, 2);
    fs::remove_all(dir);
}

TEST(Cli, UnknownOptionAndMissingFile) {
    const fs::path dir = scratch_dir("flags");
    CommandResult r = run_opendraw(dir, "run missing.yaml --out o");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("missing.yaml"), std::string::npos);
    write_text(dir / "ok.yaml", "name: ok\n");
    r = run_opendraw(dir, "run ok.yaml --frobnicate");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("--frobnicate"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "o"));
    EXPECT_FALSE(fs::exists(dir / "renders"));
    fs::remove_all(dir);
}

TEST(Cli, RunWritesTheContractedFiles) {
    const fs::path dir = scratch_dir("run");
    write_text(dir / "short.yaml",
               "name: short_run\ntime:\n  end_s: 0.004\n  sample_interval_s: 0.001\noutputs:\n  profiles_at_s: [0.002]\n");
    const CommandResult r = run_opendraw(dir, "run short.yaml --set machine.speed_m_per_min=1500 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output, "");  // --quiet, and no progress line when not a terminal
    const fs::path out = dir / "renders" / "short_run";
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(out)) files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    EXPECT_EQ(files, (std::vector<std::string>{"profile_0.002.csv", "summary.json", "timeseries.csv"}));

    const std::string ts = read_text(out / "timeseries.csv");
    EXPECT_EQ(ts.substr(0, ts.find('\n')),
              "t_s,eps_T,eps_max,phi1_deg,takeoff_deg,web_length_m,nodes,releases,attachments,node0_polar_deg");
    EXPECT_EQ(std::count(ts.begin(), ts.end(), '\n'), 1 + 5);  // t = 0, 1, 2, 3, 4 ms
    for (const char* bad : {"nan", "inf", "NaN", "Inf"}) EXPECT_EQ(ts.find(bad), std::string::npos);

    const std::string summary = read_text(out / "summary.json");
    for (const char* key : {"\"scene\": \"short_run\"", "\"status\":", "\"t_end_s\": 0.004", "\"eps_T_final\":",
                            "\"eps_max\":", "\"phi1_deg_final\":", "\"nodes_final\":", "\"releases\":",
                            "\"integrator\": \"seulex\"", "\"steps\":", "\"rhs_evaluations\":", "\"wall_s\":"})
        EXPECT_NE(summary.find(key), std::string::npos) << key << "\n" << summary;

    const std::string profile = read_text(out / "profile_0.002.csv");
    EXPECT_EQ(profile[0], '#');
    EXPECT_NE(profile.find("\ns_m,x_m,y_m,strain,strain_rate_per_s,curvature_per_m\n"), std::string::npos);
    fs::remove_all(dir);
}

TEST(Cli, BucklingExperimentReportsFxAndYR) {
    const fs::path dir = scratch_dir("buckling");
    const CommandResult r = run_opendraw(OPENDRAW_SOURCE_DIR, "run scenes/appendix_buckling.yaml --out " +
                                                                  (dir / "b").string() + " --set buckling.nodes=11");
    fs::remove_all(dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("yR = 8.958637"), std::string::npos) << r.output;  // Table 2, N = 11
}

TEST(Cli, ValidateAcceptsTheShippedScenes) {
    for (const auto& e : fs::directory_iterator(fs::path(OPENDRAW_SOURCE_DIR) / "scenes")) {
        if (e.path().extension() != ".yaml") continue;
        const CommandResult r = run_opendraw(OPENDRAW_SOURCE_DIR, "validate scenes/" + e.path().filename().string());
        EXPECT_EQ(r.exit_code, 0) << e.path() << "\n" << r.output;
    }
}

// --progress=log prints a line per interval for batch logs, terminal or not; bad modes are exit 2.
TEST(Cli, ProgressLogLinesInABatchLog) {
    const fs::path dir = scratch_dir("progress");
    write_text(dir / "s.yaml", "name: p\nnumerics: {integrator: richardson_euler}\ntime: {end_s: 2.5, sample_interval_s: 1.0e-3}\n");
    const CommandResult r = run_opendraw(dir, "run s.yaml --no-render --progress=log:1 --quiet", 300);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::regex line(R"(progress p: t = [0-9.e+-]+ / 2\.5 s \([0-9.]+%\), elapsed [0-9]+ s, ETA [0-9]+ s\n)");
    const auto lines = std::distance(std::sregex_iterator(r.output.begin(), r.output.end(), line), std::sregex_iterator());
    EXPECT_GE(lines, 1) << r.output;  // a run of about 3 s at one line a second
    for (const char* bad : {"--progress=loud", "--progress=log:0", "--progress=log:x"}) {
        const CommandResult b = run_opendraw(dir, std::string("run s.yaml --no-render ") + bad);
        EXPECT_EQ(b.exit_code, 2) << bad;
        EXPECT_NE(b.output.find("valid:"), std::string::npos) << b.output;
    }
    fs::remove_all(dir);
}
