#include "app/sweep_movie.hpp"
#include "app/encoder_priority.hpp"

#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "app/image_outputs.hpp"
#include "app/movie_panels.hpp"
#include "app/quantity_axis.hpp"
#include "app/running_mean.hpp"
#include "app/sweep.hpp"
#include "encode/mp4.hpp"
#include "encode/png.hpp"
#include "observe/atomic_file.hpp"
#include "observe/frame_store.hpp"
#include "plot/plot.hpp"
#include "render/renderer.hpp"
#include "scene/loader.hpp"
#include "scene/movie_timing.hpp"

namespace opendraw {

namespace fs = std::filesystem;

namespace {

// One pane: a run's frames, its curve and how it ended.
struct Pane {
    const SweepRun* run = nullptr;
    Scene scene;
    std::vector<Snapshot> frames;
    std::vector<double> t, y;  // the plotted column, from timeseries.csv
    std::string status;
    double t_end_s = 0;
    std::unique_ptr<Renderer> renderer;
    std::optional<Image> last;  // the pane once its run has ended, drawn once
};

RenderSettings pane_settings(const Pane& p, const SweepPlot& plot, bool first) {
    RenderSettings s = render_settings_for(p.scene, plot.pane_width_px, plot.pane_height_px);
    if (!first) s.captions.clear();  // the scene's captions speak once, in the first pane
    s.title = p.run->label;
    if (p.run->member == 0) s.title += " (member 0)";  // an ensemble's case shows one member
    s.inset_plot = false;  // the movie's own plot shows every run
    return s;
}

std::string ended_note(const Pane& p) {
    char text[160];
    std::snprintf(text, sizeof text, "This run ended at t = %.2f s (%s).", p.t_end_s, p.status.c_str());
    return text;
}

void blit(Image& out, const Image& in, int x0, int y0) {
    for (int y = 0; y < in.height; ++y)
        std::memcpy(out.pixel(x0, y0 + y), in.pixel(0, y), 3 * static_cast<std::size_t>(in.width));
}

// A stripe down the pane's left edge in its run's plot colour: which curve is which pane.
void stripe(Image& out, int x0, int y0, int w, int h, int colour) {
    const plot::Rgb c = plot::palette(colour);
    const std::uint8_t rgb[3] = {static_cast<std::uint8_t>(std::lround(255 * c.r)), static_cast<std::uint8_t>(std::lround(255 * c.g)),
                                 static_cast<std::uint8_t>(std::lround(255 * c.b))};
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) std::memcpy(out.pixel(x, y), rgb, 3);
}

// The overlaid plot at frame time t: every run's column up to t, a cursor at t.
Image plot_at(const std::vector<Pane>& panes, const SweepPlot& plot, double t, double t0, double t1, int w, int h) {
    const std::string& column = plot.y.front();
    const Axis axis = axis_of(column);
    // Text at the report figures' sizes on a 480 x 360 pt plot, scaled to the pixels.
    const double scale = std::max(0.5, std::min(w / 480.0, h / 360.0));
    plot::Figure fig;
    fig.width_pt = w / scale;
    fig.height_pt = h / scale;
    fig.panel_height_pt = *fig.height_pt;
    plot::Panel panel;
    panel.ylabel = axis.label;
    panel.xlabel = "time t (s)";
    panel.xrange = std::pair{t0, t1};
    panel.title = plot.title;
    if (plot.smooth_s > 0) {
        char note[80];
        std::snprintf(note, sizeof note, "%srunning means over %g ms", plot.title.empty() ? "" : "; ", plot.smooth_s * 1e3);
        panel.title += note;
    }
    panel.legend = plot::Panel::LegendPos::top_left;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < panes.size(); ++i) {
        const Pane& p = panes[i];
        plot::Series s;
        s.label = p.run->label;
        s.colour = static_cast<int>(i);
        s.line_width_pt = 1.4;
        const std::size_t count = static_cast<std::size_t>(std::upper_bound(p.t.begin(), p.t.end(), t) - p.t.begin());
        const std::size_t stride = std::max<std::size_t>(1, p.t.size() / static_cast<std::size_t>(2 * w));
        for (std::size_t k = 0; k < count; k += stride) s.x.push_back(p.t[k]), s.y.push_back(p.y[k] * axis.scale);
        if (count > 0 && (count - 1) % stride != 0) s.x.push_back(p.t[count - 1]), s.y.push_back(p.y[count - 1] * axis.scale);
        // The y range of the whole runs, so that the axes stay still while the curves grow.
        for (double v : p.y) lo = std::min(lo, v * axis.scale), hi = std::max(hi, v * axis.scale);
        if (s.x.empty()) s.x = {t0}, s.y = {std::numeric_limits<double>::quiet_NaN()};
        panel.series.push_back(std::move(s));
    }
    const Scene& scene = panes.front().scene;
    if (column == "eps_T" || column == "eps_max") {
        panel.hlines.push_back({scene.web.break_strain * axis.scale, "break strain"});
        panel.hlines.push_back({scene.machine.draw * axis.scale, "draw"});
        hi = std::max(hi, scene.web.break_strain * axis.scale);
    }
    if (std::isfinite(lo) && hi > lo) panel.yrange = std::pair{lo, hi};
    panel.vlines.push_back({t, ""});  // the cursor
    fig.panels.push_back(std::move(panel));
    return figure_image_sized(fig, scale, w, h);
}

}  // namespace

std::vector<fs::path> draw_sweep_movie(const Sweep& sweep, const SweepPlot& plot, const fs::path& dir, const Table& table,
                                       bool progress) {
    // One pane per case: an ensemble shows its member 0.
    std::vector<Pane> panes;
    const int status_col = table.column("status");
    for (const SweepRun& run : sweep.runs) {
        if (run.member > 0) continue;
        Pane p;
        p.run = &run;
        p.scene = load_scene(sweep.scene_path, run.sets);
        share_movie_clock(p.scene, sweep.movie_clock_instants_s);
        const fs::path run_dir = sweep_run_dir(sweep, dir, run.index);
        p.frames = read_frame_states(run_dir / kFrameStatesFile);
        if (p.frames.empty())
            throw std::runtime_error((run_dir / kFrameStatesFile).string() + ": no frames (the run ended before " +
                                     "outputs.movie.start_s); valid: a movie clock that starts inside every run");
        const Table ts = read_table(run_dir / "timeseries.csv");
        for (std::size_t r = 0; r < ts.rows.size(); ++r) {
            const auto t = ts.number(r, "t_s"), v = ts.number(r, plot.y.front());
            if (t && v) p.t.push_back(*t), p.y.push_back(*v);
        }
        if (plot.smooth_s > 0) p.y = running_mean(p.t, p.y, plot.smooth_s);
        if (static_cast<std::size_t>(run.index) < table.rows.size() && status_col >= 0) {
            const std::vector<std::string>& row = table.rows[static_cast<std::size_t>(run.index)];
            p.status = "status " + row[static_cast<std::size_t>(status_col)];
            const int verdict_col = table.column("verdict");
            if (verdict_col >= 0 && !row[static_cast<std::size_t>(verdict_col)].empty())
                p.status = "verdict " + row[static_cast<std::size_t>(verdict_col)];
            p.t_end_s = table.number(static_cast<std::size_t>(run.index), "t_end_s").value_or(p.frames.back().t_s);
        }
        panes.push_back(std::move(p));
    }
    // The frames of all runs on one clock: frame k at the same instant in each (a run that ended
    // sooner has fewer).
    std::size_t frames = 0;
    const Pane* longest = &panes.front();
    for (const Pane& p : panes)
        if (p.frames.size() > frames) frames = p.frames.size(), longest = &p;
    for (const Pane& p : panes)
        for (std::size_t k = 0; k < p.frames.size(); ++k)
            if (p.frames[k].t_s != longest->frames[k].t_s)
                throw std::runtime_error((sweep_run_dir(sweep, dir, p.run->index) / kFrameStatesFile).string() +
                                         ": frame " + std::to_string(k) + " at t = " + format_number(p.frames[k].t_s) +
                                         " s, another run's at " + format_number(longest->frames[k].t_s) +
                                         " s: the runs do not share a clock; valid: the sweep rerun with --render");

    const int n = static_cast<int>(panes.size());
    const bool column = plot.panes == MoviePanes::column;
    const int pw = plot.pane_width_px, ph = plot.pane_height_px;
    const int plot_w = column ? (plot.plot_size_px > 0 ? plot.plot_size_px : 560) : n * pw;
    const int plot_h = column ? n * ph : (plot.plot_size_px > 0 ? plot.plot_size_px : 300);
    const int width = column ? pw + plot_w : n * pw, height = column ? n * ph : ph + plot_h;
    const MovieOutput& m = panes.front().scene.outputs.movie;
    const std::vector<double> instants = slow_down_instants(panes.front().scene);
    const double t0 = longest->frames.front().t_s;
    double t1 = t0 + 1e-9;
    for (const Pane& p : panes) t1 = std::max(t1, p.t_end_s);

    Mp4Settings settings;
    settings.width = width, settings.height = height, settings.fps = m.fps, settings.preset = m.preset, settings.crf = m.crf;
    const fs::path movie = dir / (plot.name + ".mp4"), partial = dir / (plot.name + ".mp4.partial");
    const fs::path still = dir / (plot.name + ".png");
    std::size_t still_frame = frames - 1;
    if (plot.still_at_s >= 0) {
        still_frame = 0;
        while (still_frame + 1 < frames && longest->frames[still_frame].t_s < plot.still_at_s) ++still_frame;
    }
    const bool tty = progress && isatty(fileno(stderr));
    // Frames are composed here and encoded on a second thread, so the two overlap.
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<Image> queue;
    bool composed_all = false;
    std::exception_ptr encode_error;
    try {
        Mp4Writer writer(partial, settings);
        std::thread encoder([&] {
            lower_this_threads_priority_for_encoding();
            try {
                for (;;) {
                    std::unique_lock lock(mutex);
                    changed.wait(lock, [&] { return !queue.empty() || composed_all; });
                    if (queue.empty()) return;
                    Image img = std::move(queue.front());
                    queue.pop_front();
                    lock.unlock();
                    changed.notify_all();
                    writer.add_frame(img);
                }
            } catch (...) {
                const std::lock_guard lock(mutex);
                encode_error = std::current_exception();
                queue.clear();
                composed_all = true;
                changed.notify_all();
            }
        });
        const auto hand_over = [&](Image&& img) {
            std::unique_lock lock(mutex);
            changed.wait(lock, [&] { return queue.size() < 4 || encode_error; });  // bounds the memory
            if (!encode_error) queue.push_back(std::move(img));
            changed.notify_all();
        };
        try {
            for (std::size_t k = 0; k < frames && !encode_error; ++k) {
                const double t = longest->frames[k].t_s;
                Image frame(width, height);
                for (int i = 0; i < n; ++i) {
                    Pane& p = panes[static_cast<std::size_t>(i)];
                    const int x0 = column ? 0 : i * pw, y0 = column ? i * ph : 0;
                    if (k < p.frames.size()) {
                        if (!p.renderer) p.renderer = std::make_unique<Renderer>(render_geometry_of(p.scene), pane_settings(p, plot, i == 0));
                        const FrameInput in{&p.frames[k], nullptr, m.slow_down.active() ? movie_rate(m, instants, t) : 0.0};
                        blit(frame, p.renderer->render(in), x0, y0);
                        continue;
                    }
                    if (!p.last) {  // the run has ended: its last frame, saying so
                        RenderSettings s = pane_settings(p, plot, i == 0);
                        s.captions = {{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), ended_note(p)}};
                        p.renderer.reset();
                        p.last = Renderer(render_geometry_of(p.scene), s).render(FrameInput{&p.frames.back(), nullptr, 0.0});
                    }
                    blit(frame, *p.last, x0, y0);
                }
                for (int i = 0; i < n; ++i) stripe(frame, column ? 0 : i * pw, column ? i * ph : 0, std::max(4, pw / 128), ph, i);
                blit(frame, plot_at(panes, plot, t, t0, t1, plot_w, plot_h), column ? pw : 0, column ? 0 : ph);
                if (k == still_frame) write_png(still, frame);
                hand_over(std::move(frame));
                if (tty) std::fprintf(stderr, "\r\033[Kmovie %s: frame %zu/%zu", plot.name.c_str(), k + 1, frames);
            }
        } catch (...) {
            {
                const std::lock_guard lock(mutex);
                composed_all = true;
            }
            changed.notify_all();
            encoder.join();
            throw;
        }
        {
            const std::lock_guard lock(mutex);
            composed_all = true;
        }
        changed.notify_all();
        encoder.join();
        if (encode_error) std::rethrow_exception(encode_error);
        if (tty) std::fprintf(stderr, "\n");
        writer.finish();
    } catch (...) {  // nothing half-made stays under the movie's names
        fs::remove(partial);
        fs::remove(partial.string() + ".packets");
        throw;
    }
    fs::rename(partial, movie);
    return {still, movie};
}

}  // namespace opendraw
