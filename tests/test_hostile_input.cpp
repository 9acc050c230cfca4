// Issue 29: what a fuzzing campaign found, by class. Each case hung, diverged, read or wrote
// without bound, or wrote outside its folder before the fix; now it ends within seconds with the
// documented exit code (0, 2 or 3) and writes nothing where it must not.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <zlib.h>

#include <unistd.h>

#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_helpers.hpp"
#include "encode/png.hpp"
#include "scene/input_file.hpp"
#include "scene/loader.hpp"

using namespace opendraw::testing;
namespace fs = std::filesystem;

// Class 1: a roll-2 adhesion the node on roll 2 cannot hold by its own centrifugal force is
// refused as input; one just above it ends the run at the start-up's cascade with a message
// (exit 3) instead of taking releases and take-ups at one instant for ever.
TEST(HostileInput, SmallRoll2AdhesionIsRefusedOrEndsWithACascade) {
    const fs::path dir = scratch_dir("roll2");
    write_text(dir / "s.yaml", "name: s\ntime: {end_s: 0.005}\nadhesion:\n  roll2_J_per_m2: 0.9\n");
    const CommandResult r = run_opendraw(dir, "run s.yaml --out o --no-render --quiet", 30);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("cascade at t = "), std::string::npos) << r.output;
    EXPECT_NE(read_text(dir / "o" / "summary.json").find("\"status\": \"diverged\""), std::string::npos);
    for (const char* a : {"0.01", "0.5"}) {
        const CommandResult bad = run_opendraw(dir, std::string("run s.yaml --out o2 --set adhesion.roll2_J_per_m2=") + a);
        EXPECT_EQ(bad.exit_code, 2) << bad.output;
        EXPECT_NE(bad.output.find("s.yaml:--set:adhesion.roll2_J_per_m2: too small"), std::string::npos) << bad.output;
        EXPECT_NE(bad.output.find("; valid: > 0.696"), std::string::npos) << bad.output;
        EXPECT_FALSE(fs::exists(dir / "o2"));
    }
    fs::remove_all(dir);
}

// Class 2: "never releases" (.inf) runs under every adaptive integrator; its event margin was
// -inf/inf, a NaN, and event location failed within 0.3 ms.
TEST(HostileInput, InfiniteRoll1AdhesionRunsUnderEveryIntegrator) {
    const fs::path dir = scratch_dir("inf_adhesion");
    write_text(dir / "s.yaml", "name: s\ntime: {end_s: 0.005}\nadhesion:\n  roll1_J_per_m2: .inf\n");
    for (const char* integrator : {"seulex", "rodas", "gbs", "dop853", "rkc", "richardson_euler"}) {
        const CommandResult r =
            run_opendraw(dir, std::string("run s.yaml --out o --no-render --quiet --set numerics.integrator=") + integrator);
        EXPECT_EQ(r.exit_code, 0) << integrator << "\n" << r.output;
        const std::string summary = read_text(dir / "o" / "summary.json");
        EXPECT_NE(summary.find("\"releases\": 0"), std::string::npos) << integrator << "\n" << summary;
        fs::remove_all(dir / "o");
    }
    fs::remove_all(dir);
}

// Class 3: inputs that are not regular files, or too large, are refused before they are read.
TEST(HostileInput, InputsThatAreNotFilesOrTooLargeAreRefused) {
    const fs::path dir = scratch_dir("inputs");
    ASSERT_EQ(::mkfifo((dir / "fifo.yaml").c_str(), 0600), 0);
    std::string big(opendraw::kMaxSceneFileBytes + 1, '#');
    write_text(dir / "big.yaml", big);
    const struct {
        std::string args, message;
    } cases[] = {
        {"run fifo.yaml --out o", "fifo.yaml: cannot read scene file: not a regular file"},
        {"validate fifo.yaml", "fifo.yaml: cannot read scene file: not a regular file"},
        {"sweep fifo.yaml --out o", "fifo.yaml: cannot read sweep file: not a regular file"},
        {"run /dev/zero --out o", "/dev/zero: cannot read scene file: not a regular file"},
        {"run big.yaml --out o", "big.yaml: scene file too large (1048577 bytes); valid: at most 1 MiB"},
        {"diff fifo.yaml fifo.yaml", "fifo.yaml: not a regular file"},
    };
    for (const auto& c : cases) {
        // A regression (a blocking open of the FIFO) is exit 124, not a stall.
        const CommandResult r = run_opendraw(dir, c.args, 20);
        EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
        EXPECT_FALSE(fs::exists(dir / "o")) << c.args;
    }
    fs::remove_all(dir);
}

namespace {

void put_u32(std::string& s, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) s.push_back(static_cast<char>((v >> shift) & 0xff));
}

void put_chunk(std::string& png, const char* type, const std::string& data) {
    put_u32(png, static_cast<std::uint32_t>(data.size()));
    const std::string body = std::string(type, 4) + data;
    png += body;
    put_u32(png, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size())));
}

}  // namespace

// Class 3: a PNG whose header claims 100000 x 100000 pixels (a valid header, CRCs right) is
// refused from the header, before 30 GB of pixels are allocated.
TEST(HostileInput, PngHeaderClaimingAHugeImageIsRefused) {
    const fs::path dir = scratch_dir("huge_png");
    std::string png = "\x89PNG\r\n\x1a\n";
    std::string ihdr;
    put_u32(ihdr, 100000), put_u32(ihdr, 100000);
    ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, deflate, no filter, no interlace
    put_chunk(png, "IHDR", ihdr);
    put_chunk(png, "IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8));
    put_chunk(png, "IEND", "");
    write_text(dir / "huge.png", png);
    try {
        (void)opendraw::read_png(dir / "huge.png");
        ADD_FAILURE() << "no error";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("image too large (100000x100000); valid: at most 16384 pixels a side"),
                  std::string::npos)
            << e.what();
    }
    const CommandResult r = run_opendraw(dir, "diff huge.png huge.png --out d.png");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("image too large"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "d.png"));
    fs::remove_all(dir);
}

// Class 4: a sweep named '..' or a plot named '../x' or '/tmp/x' would write outside the output
// folder; names are one path component, checked in the loader.
TEST(HostileInput, SweepAndPlotNamesAreOnePathComponent) {
    const fs::path dir = scratch_dir("names");
    fs::create_directories(dir / "work");
    write_text(dir / "work" / "s.yaml", "name: s\ntime: {end_s: 0.002}\n");
    const std::string runs = "scene: s.yaml\nruns:\n  - label: a\n";
    const struct {
        std::string yaml, message;
    } cases[] = {
        {"name: ..\n" + runs, "w.sweep.yaml:1:name: '..' is not a valid output folder name"},
        {"name: a/b\n" + runs, "w.sweep.yaml:1:name: 'a/b' is not a valid output folder name"},
        {"name: ok\n" + runs + "plots:\n  - kind: overlay\n    name: ../x\n    y: eps_T\n",
         "w.sweep.yaml:7:plots.0.name: '../x' is not a valid file name; valid: 1-100 characters"},
        {"name: ok\n" + runs + "plots:\n  - kind: overlay\n    name: /tmp/x\n    y: eps_T\n",
         "w.sweep.yaml:7:plots.0.name: '/tmp/x' is not a valid file name"},
        {"name: " + std::string(101, 'a') + "\n" + runs, "w.sweep.yaml:1:name: '"},
        {"name: ok\n" + runs + "---\nname: second\n", "w.sweep.yaml:5:(document): a second YAML document"},
    };
    for (const auto& c : cases) {
        write_text(dir / "work" / "w.sweep.yaml", c.yaml);
        for (const char* cmd : {"sweep w.sweep.yaml --out out", "validate w.sweep.yaml"}) {
            const CommandResult r = run_opendraw(dir / "work", cmd);
            EXPECT_EQ(r.exit_code, 2) << c.yaml << "\n" << r.output;
            EXPECT_NE(r.output.find(c.message), std::string::npos) << c.yaml << "\n" << r.output;
        }
        // Nothing but the inputs, in the folder or beside it.
        int entries = 0;
        for (const auto& e : fs::directory_iterator(dir / "work")) entries += e.is_regular_file() ? 1 : 100;
        EXPECT_EQ(entries, 2) << c.yaml;
        EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << c.yaml;
    }
    fs::remove_all(dir);
}

// Class 5: two runs into one folder. The first owns it while it writes; the second exits 2
// naming the holder and touches nothing, so the folder holds one run's files.
TEST(HostileInput, SecondRunIntoABusyFolderIsRefused) {
    const fs::path dir = scratch_dir("busy");
    write_text(dir / "s.yaml", "name: s\ntime: {end_s: 1.5, sample_interval_s: 1.0e-3}\nnumerics: {integrator: richardson_euler}\n");
    const std::string first = "cd '" + dir.string() + "' && '" OPENDRAW_BIN "' run s.yaml --out o --quiet > first.log 2>&1 &";
    ASSERT_EQ(std::system(first.c_str()), 0);
    for (int i = 0; i < 400 && !fs::exists(dir / "o" / ".opendraw.lock"); ++i) ::usleep(10000);
    ASSERT_TRUE(fs::exists(dir / "o" / ".opendraw.lock")) << "the first run did not start";
    for (const char* cmd : {"run s.yaml --out o --quiet", "run s.yaml --out o --set time.end_s=0.01 --quiet"}) {
        const CommandResult second = run_opendraw(dir, cmd, 30);
        EXPECT_EQ(second.exit_code, 2) << second.output;
        EXPECT_NE(second.output.find("o: in use by pid "), std::string::npos) << second.output;
        EXPECT_NE(second.output.find("opendraw run s.yaml"), std::string::npos) << second.output;
    }
    for (int i = 0; i < 6000 && fs::exists(dir / "o" / ".opendraw.lock"); ++i) ::usleep(10000);
    EXPECT_FALSE(fs::exists(dir / "o" / ".opendraw.lock")) << "the lock outlived its run";
    // The first run's own files: the summary's end time is the last row's.
    const std::string summary = read_text(dir / "o" / "summary.json");
    EXPECT_NE(summary.find("\"t_end_s\": 1.5"), std::string::npos) << summary;
    const std::string ts = read_text(dir / "o" / "timeseries.csv");
    EXPECT_NE(ts.rfind("\n1.5"), std::string::npos) << ts.substr(ts.size() > 300 ? ts.size() - 300 : 0);
    // Free again: a new run takes the folder.
    EXPECT_EQ(run_opendraw(dir, "run s.yaml --out o --set time.end_s=0.01 --quiet", 30).exit_code, 0);
    fs::remove_all(dir);
}

// Class 7: SIGTERM (what a batch system sends first) and SIGHUP stop a run as SIGINT does: exit
// 128 + the signal, the previous complete files untouched, the rows so far only in .partial,
// no summary.json, and the folder free again.
// SIGHUP stops a run as SIGINT does; SIGTERM, SIGUSR1 and SIGUSR2 checkpoint it first and exit 75.
TEST(HostileInput, SignalsStopARunCleanly) {
    for (const int sig : {SIGTERM, SIGHUP, SIGINT, SIGUSR1, SIGUSR2}) {
        const bool checkpoints = sig == SIGTERM || sig == SIGUSR1 || sig == SIGUSR2;
        const fs::path dir = scratch_dir("signal");
        write_text(dir / "s.yaml", "name: s\ntime: {end_s: 20, sample_interval_s: 1.0e-3}\nnumerics: {integrator: richardson_euler}\n");
        fs::create_directories(dir / "out");
        write_text(dir / "out" / "timeseries.csv", "the previous, complete rows\n");
        const pid_t pid = start_opendraw(dir, {"run", "s.yaml", "--out", "out", "--no-render"});
        const fs::path partial = dir / "out" / "timeseries.csv.partial";
        ASSERT_TRUE(wait_for_file(partial, 2000, 8)) << "the run never started";
        const int status = signal_and_wait(pid, sig);
        ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal " << sig << " instead of stopping";
        EXPECT_EQ(WEXITSTATUS(status), checkpoints ? 75 : 128 + sig) << "signal " << sig;
        EXPECT_EQ(read_text(dir / "out" / "timeseries.csv"), "the previous, complete rows\n");
        EXPECT_TRUE(fs::exists(partial));
        EXPECT_EQ(fs::exists(dir / "out" / "checkpoint.bin"), checkpoints) << "signal " << sig;
        EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
        EXPECT_FALSE(fs::exists(dir / "out" / ".opendraw.lock"));
        fs::remove_all(dir);
    }
}

// Class 6: error lines keep their promise: one printable line, file:line:key (a key the file does
// not set says "(default)" where the line would be), and a "; valid:" part, for every exit 2.
TEST(HostileInput, ErrorLinesArePrintableAndEndInTheValidRange) {
    const fs::path dir = scratch_dir("lines");
    write_text(dir / "s.yaml", "name: s\ntime: {end_s: 0.002}\n");
    write_text(dir / "w.sweep.yaml", "name: w\nscene: s.yaml\nruns:\n  - label: a\n");
    write_text(dir / "empty.yaml", "");
    write_text(dir / "comments.yaml", "# nothing here\n");
    write_text(dir / "null.yaml", "null\n");
    write_text(dir / "nul.yaml", "name: \"a\\0b\"\n");  // YAML's escape: a NUL byte in the name
    write_text(dir / "esc.yaml", "web: {density_kg_per_m3: \"1\x1b[31m\"}\n");
    write_text(dir / "near.yaml", "machin: {draw: 0.03}\n");
    write_text(dir / "defaulted.yaml", "time: {end_s: 1.0e-4}\n");
    const struct {
        std::string args, message;
    } cases[] = {
        {"run s.yaml --out ''", "--out '': valid: a folder path"},
        {"sweep w.sweep.yaml --shard ' 0/2'", "--shard I ' 0': valid: an integer in [0, 1]"},
        {"sweep w.sweep.yaml --shard '+1/2'", "--shard I '+1': valid: an integer in [0, 1]"},
        {"sweep w.sweep.yaml --shard '0/2 '", "--shard N '2 ': valid: an integer in [1, 100000]"},
        {"sweep w.sweep.yaml --jobs 0x2", "--jobs '0x2': valid: an integer in [1, 4096]"},
        {"run empty.yaml", "empty.yaml: empty scene (no keys); valid: a map of scene keys, or {} for every default"},
        {"run comments.yaml", "comments.yaml: empty scene (no keys); valid:"},
        {"run null.yaml", "null.yaml: empty scene (no keys); valid:"},
        {"run nul.yaml", "nul.yaml:1:name: 'a\\x00b' is not a valid output folder name; valid:"},
        {"run esc.yaml", "esc.yaml:1:web.density_kg_per_m3: must be a finite number > 0 (got quoted string '1\\x1b[31m')"},
        {"run near.yaml", "near.yaml:1:machin: unknown key; did you mean 'machine'; valid: name, "},
        {"run defaulted.yaml", "defaulted.yaml:time.sample_interval_s (default): must not exceed time.end_s"},
    };
    for (const auto& c : cases) {
        const bool has_out = c.args.find("--out") != std::string::npos;
        const CommandResult r = run_opendraw(dir, c.args + (has_out ? "" : " --out o"), 20);
        EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
        // The first line is the error: printable, with its valid part.
        const std::string first = r.output.substr(0, r.output.find('\n'));
        EXPECT_NE(first.find("valid: "), std::string::npos) << first;
        for (const char ch : first) EXPECT_TRUE(static_cast<unsigned char>(ch) >= 0x20 && ch != 0x7f) << c.args;
        EXPECT_FALSE(fs::exists(dir / "o")) << c.args;
    }
    fs::remove_all(dir);
}

// Found by fuzz/ (scripts/fuzz.sh): yaml-cpp 0.7's LoadAll loops for ever, allocating, on a
// document that starts with ','. The inputs the fuzzer found are kept in fuzz/regressions/.
TEST(HostileInput, DocumentsYamlCppCannotParseEndAsSyntaxErrors) {
    const fs::path dir = scratch_dir("loadall");
    write_text(dir / "comma.yaml", "\n,\n");
    write_text(dir / "comma.sweep.yaml", "name: x\n,\n");
    fs::copy_file(OPENDRAW_SOURCE_DIR "/fuzz/regressions/scene_loadall_loop.yaml", dir / "found.yaml");
    fs::copy_file(OPENDRAW_SOURCE_DIR "/fuzz/regressions/sweep_loadall_loop.sweep.yaml", dir / "found.sweep.yaml");
    for (const char* args : {"validate comma.yaml", "validate comma.sweep.yaml", "run found.yaml --out o",
                             "sweep found.sweep.yaml --out o"}) {
        const CommandResult r = run_opendraw(dir, args, 20);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(": YAML syntax error: "), std::string::npos) << args << "\n" << r.output;
        EXPECT_FALSE(fs::exists(dir / "o"));
    }
    fs::remove_all(dir);
}
