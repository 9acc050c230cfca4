// Frames per second of rendering alone, encoding alone and the full run (simulation, rendering
// and encoding concurrently) for a 720p 4x-MSAA movie, and the floor: a frame that only clears,
// resolves and reads back the MSAA buffer at the same size. Measured side by side in one process;
// quote the ratios, absolute numbers on these machines drift by ~1.3x between runs.
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <string>
#include <thread>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "app/image_outputs.hpp"
#include "encode/mp4.hpp"
#include "render/gl_context.hpp"
#include "render/renderer.hpp"
#include "sim/simulation.hpp"

using namespace opendraw;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds of the whole process (every thread) since `c0`: with the wall time, how many cores
// a stage keeps busy.
double cpu_seconds(std::clock_t c0) { return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC; }

struct Collect final : Observer {
    std::vector<Snapshot> frames;
    void on_frame(const Snapshot& s) override { frames.push_back(s); }
};

Scene movie_scene(int frames, const std::string& preset) {
    Scene s;
    s.name = "bench_movie";
    s.web.viscosity_m2_per_s = 30.0;
    s.outputs.movie.enabled = true;
    s.outputs.movie.fps = 30;
    s.outputs.movie.sim_seconds_per_video_second = 0.003;  // slow motion: rendering, not physics, is the load
    s.outputs.movie.start_s = 0.1;
    s.outputs.movie.preset = preset;
    s.time.end_s = 0.1 + (frames - 1) * 0.003 / 30;
    s.time.sample_interval_s = 1e-3;
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::atoi(argv[1]) : 600;  // the main command's movie
    const std::string preset = argc > 2 ? argv[2] : "ultrafast";
    if (argc > 3 || frames < 2 || frames > 100000) {
        std::fprintf(stderr, "usage: bench_render_pipeline [FRAMES (2-100000, default 600)] [X264_PRESET (default ultrafast)]\n");
        return 2;
    }
    const Scene scene = movie_scene(frames, preset);
    const fs::path dir = fs::temp_directory_path() / "opendraw_bench_render";
    fs::create_directories(dir);

    // The frames' web states, from the simulation alone (not timed).
    Collect collect;
    RunOptions only_frames;
    simulate(scene, {&collect}, only_frames);

    Renderer renderer(render_geometry_of(scene), render_settings_for(scene, 1280, 720));
    std::vector<std::pair<double, double>> history;
    std::vector<Image> images;
    for (const Snapshot& s : collect.frames) {  // the encoder's input (not timed)
        history.emplace_back(s.t_s, s.eps_T);
        images.push_back(renderer.render({&s, &history}));
    }
    // The stages in rounds, alternated: this VM's speed drifts by up to 1.5x over seconds, which
    // timed one after the other would put into the ratios. Each stage is timed by its median
    // round, and the full run's ratio to rendering is the median of the rounds' own ratios
    // (rendering and the full run of one round are seconds apart).
    constexpr int kRounds = 5;
    std::vector<double> sim_w, render_w, render_c, floor_w, encode_w, encode_c, full_w, full_c;
    GlContext floor_gl(1280, 720, scene.render.msaa_samples);
    for (int round = 0; round < kRounds; ++round) {
        // Simulation alone, the movie's lead-in included.
        {
            Collect again;
            const auto t0 = Clock::now();
            simulate(scene, {&again}, only_frames);
            sim_w.push_back(seconds(t0));
        }
        // Rendering alone, each frame dropped before the next as the movie worker does (keeping
        // them all would time the page faults of 2.7 MB of fresh memory a frame, about 2 ms).
        history.clear();
        auto t0 = Clock::now();
        std::clock_t c0 = std::clock();
        for (const Snapshot& s : collect.frames) {
            history.emplace_back(s.t_s, s.eps_T);
            const Image img = renderer.render({&s, &history});
            if (img.width != 1280) return 1;
        }
        render_w.push_back(seconds(t0)), render_c.push_back(cpu_seconds(c0));

        // The floor: clear, resolve and read back only.
        t0 = Clock::now();
        for (std::size_t i = 0; i < collect.frames.size(); ++i) {
            floor_gl.begin_frame(0.1f, 0.1f, 0.1f, false);  // colour only, as the side view
            const Image img = floor_gl.end_frame();
            if (img.width != 1280) return 1;
        }
        floor_w.push_back(seconds(t0));

        t0 = Clock::now();
        c0 = std::clock();
        {
            Mp4Writer mp4(dir / "encode_only.mp4", Mp4Settings{1280, 720, 30, preset, 20, 1});
            for (const Image& img : images) mp4.add_frame(img);
            mp4.finish();
        }
        encode_w.push_back(seconds(t0)), encode_c.push_back(cpu_seconds(c0));

        t0 = Clock::now();
        c0 = std::clock();
        {
            ImageOutputs outputs(scene, dir);
            simulate(scene, {&outputs}, RunOptions{});
            outputs.commit();
        }
        full_w.push_back(seconds(t0)), full_c.push_back(cpu_seconds(c0));
    }
    const auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    std::vector<double> full_vs_render;
    for (int r = 0; r < kRounds; ++r) full_vs_render.push_back(render_w[r] / full_w[r]);
    const double render_s = median(render_w), render_cpu = median(render_c), floor_s = median(floor_w);
    const double encode_s = median(encode_w), encode_cpu = median(encode_c), full_s = median(full_w), full_cpu = median(full_c);
    std::printf("(median of %d alternated rounds; full run's wall over the rounds: %.3f-%.3f s)\n", kRounds,
                *std::min_element(full_w.begin(), full_w.end()), *std::max_element(full_w.begin(), full_w.end()));

    const double n = static_cast<double>(images.size());
    const double render_fps = n / render_s, encode_fps = n / encode_s, full_fps = n / full_s, floor_fps = n / floor_s;
    const double sim_fps = n / median(sim_w);
    const double slower = std::min({render_fps, encode_fps, sim_fps});
    std::printf("| stage (%zu frames, 1280x720, 4x MSAA, x264 %s) | fps | vs slower stage | CPU ms per frame | cores busy |\n",
                images.size(), preset.c_str());
    std::printf("| --- | --- | --- | --- | --- |\n");
    std::printf("| rendering alone | %.1f | %.2f | %.1f | %.2f |\n", render_fps, render_fps / slower, 1e3 * render_cpu / n,
                render_cpu / render_s);
    std::printf("| simulation alone (its %.2f s lead-in included) | %.1f | %.2f | | |\n", scene.outputs.movie.start_s,
                sim_fps, sim_fps / slower);
    std::printf("| encoding alone | %.1f | %.2f | %.1f | %.2f |\n", encode_fps, encode_fps / slower, 1e3 * encode_cpu / n,
                encode_cpu / encode_s);
    std::printf("| full run (simulate + render + encode) | %.1f | %.2f | %.1f | %.2f |\n", full_fps, full_fps / slower,
                1e3 * full_cpu / n, full_cpu / full_s);
    std::printf("\nfull run against rendering, round by round: median %.2f, %.2f-%.2f\n", median(full_vs_render),
                *std::min_element(full_vs_render.begin(), full_vs_render.end()),
                *std::max_element(full_vs_render.begin(), full_vs_render.end()));
    std::printf("floor (clear, resolve, read back): %.1f fps; rendering is %.2f of the floor's rate\n", floor_fps,
                render_fps / floor_fps);
    // The full run cannot beat its CPU per frame spread over every core: the bound, against the
    // slower stage, that no scheduling of the three stages can pass on this machine.
    const double cores = std::max(1u, std::thread::hardware_concurrency());
    const double bound_fps = cores / (full_cpu / n);
    std::printf("CPU bound of the full run on %.0f cores: %.1f fps, %.2f of the slower stage (it reached %.2f of the bound)\n",
                cores, bound_fps, bound_fps / slower, full_fps / bound_fps);
    fs::remove_all(dir);
    return 0;
}
