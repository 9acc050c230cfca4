// What a checkpoint costs (docs/clusters.md): for N = 40 and N = 160 under seulex, with and
// without a movie's history, the payload's size, the time to form it and the time to write it
// (a .partial, fsync, rename) into the folder given (default: a temporary one), as a table.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "observe/checkpoint_file.hpp"
#include "observe/writers.hpp"
#include "scene/loader.hpp"
#include "sim/simulation.hpp"

namespace fs = std::filesystem;
using namespace opendraw;

namespace {

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

void measure(int nodes, double end_s, const fs::path& dir) {
    const fs::path scene_file = dir / "bench_checkpoint.yaml";
    {
        std::FILE* f = std::fopen(scene_file.c_str(), "w");
        std::fprintf(f, "name: bench_checkpoint\nnumerics: {nodes: %d}\ntime: {end_s: %g, sample_interval_s: 1.0e-4}\n", nodes,
                     end_s);
        std::fclose(f);
    }
    const Scene scene = load_scene(scene_file.string());
    TimeseriesWriter rows(dir);
    long calls = 0, written = 0;
    std::size_t bytes = 0;
    double write_s = 0, form_s = 0;
    auto last = std::chrono::steady_clock::now();
    CheckpointHooks hooks;
    // Every 200th step: form the payload (the time from due() to write()), then write it.
    hooks.due = [&] {
        if (++calls % 200 != 0) return CheckpointAction::none;
        last = std::chrono::steady_clock::now();
        return CheckpointAction::write;
    };
    hooks.write = [&](const std::string& payload, double t_s) {
        const auto t0 = std::chrono::steady_clock::now();
        form_s += seconds(t0 - last);
        write_checkpoint_file(dir / kCheckpointFile, CheckpointHeader{build_id(), scene_hash(scene), scene.name, t_s}, payload);
        write_s += seconds(std::chrono::steady_clock::now() - t0);
        bytes = payload.size();
        ++written;
    };
    RunOptions opts;
    opts.images = false;
    opts.checkpoint = &hooks;
    const RunResult r = simulate(scene, {&rows}, opts);
    std::printf("| %d | %.3g s, %ld steps | %ld | %.0f kB | %.3f ms | %.2f ms |\n", nodes, r.t_end_s, r.steps, written,
                bytes / 1e3, 1e3 * form_s / written, 1e3 * write_s / written);
    fs::remove(scene_file);
    fs::remove(dir / "timeseries.csv.partial");
    fs::remove(dir / kCheckpointFile);
}

}  // namespace

int main(int argc, char** argv) {
    const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "opendraw_bench_checkpoint";
    fs::create_directories(dir);
    std::printf("checkpoints into %s (the last one's payload size; the form time includes the samples' history)\n\n",
                dir.c_str());
    std::printf("| N | run | checkpoints | payload | form | write + fsync |\n| --- | --- | --- | --- | --- | --- |\n");
    measure(40, 1.0, dir);
    measure(160, 0.1, dir);
    return 0;
}
