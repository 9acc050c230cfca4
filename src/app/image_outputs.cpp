#include "app/image_outputs.hpp"

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "encode/mp4.hpp"
#include "encode/png.hpp"
#include "observe/atomic_file.hpp"
#include "render/renderer.hpp"

namespace opendraw {

namespace fs = std::filesystem;

RenderSettings render_settings_for(const Scene& scene, int width, int height) {
    const RenderOptions& r = scene.render;
    RenderSettings s;
    s.width = width;
    s.height = height;
    s.msaa = r.msaa_samples;
    s.view = r.view;
    s.colormap = r.colormap;
    s.strain_min = r.strain_min;
    s.strain_max = r.strain_max < 0 ? scene.web.break_strain : r.strain_max;
    s.break_strain = scene.web.break_strain;
    s.thickness_exaggeration = r.thickness_exaggeration;
    s.node_dots = r.node_dots;
    s.inset_plot = r.inset_plot;
    s.show_release_marker = r.release_marker;
    s.part_labels = r.labels;
    if (r.has_zoom_box) s.zoom_box = ViewBox{r.zoom_box_m[0], r.zoom_box_m[1], r.zoom_box_m[2], r.zoom_box_m[3]};
    s.title = scene.name;
    return s;
}

namespace {

RenderGeometry geometry_of(const Scene& s) {
    return {s.geometry.center_distance_m, s.geometry.roll1_radius_m, s.geometry.roll2_radius_m, s.web.thickness_m,
            s.web.width_m};
}

enum class ItemKind { sample, frame, snapshot, end };

struct Item {
    ItemKind kind;
    Snapshot snap;
    double t = 0, eps_T = 0;
};

constexpr std::size_t kMaxQueuedPictures = 12;  // bounds memory; the simulation waits beyond it

}  // namespace

struct ImageOutputs::Impl {
    Scene scene;
    fs::path dir;
    bool want_mp4, want_png;
    fs::path mp4_partial, frames_partial;

    std::mutex mutex;
    std::condition_variable changed;
    std::deque<Item> queue;
    std::size_t pictures_queued = 0;
    std::exception_ptr error;
    long frames = 0;
    bool done = false;

    std::optional<Mp4Writer> mp4;
    std::thread worker;

    Impl(const Scene& s, const fs::path& d)
        : scene(s), dir(d), want_mp4(s.outputs.movie.enabled && s.outputs.movie.format != MovieFormat::png),
          want_png(s.outputs.movie.enabled && s.outputs.movie.format != MovieFormat::mp4),
          mp4_partial(d / "movie.mp4.partial"), frames_partial(d / "frames.partial") {
        worker = std::thread([this] { run(); });
    }

    void push(Item item) {
        std::unique_lock lock(mutex);
        const bool picture = item.kind == ItemKind::frame || item.kind == ItemKind::snapshot;
        if (picture) changed.wait(lock, [&] { return pictures_queued < kMaxQueuedPictures || error; });
        if (error) return;  // the worker has stopped; the run reports it at commit()
        if (picture) ++pictures_queued;
        queue.push_back(std::move(item));
        changed.notify_all();
    }

    void run() {
        std::optional<Renderer> movie_renderer, snapshot_renderer;
        std::vector<std::pair<double, double>> history;
        try {
            for (;;) {
                Item item;
                {
                    std::unique_lock lock(mutex);
                    changed.wait(lock, [&] { return !queue.empty(); });
                    item = std::move(queue.front());
                    queue.pop_front();
                    if (item.kind == ItemKind::frame || item.kind == ItemKind::snapshot) --pictures_queued;
                    changed.notify_all();
                }
                if (item.kind == ItemKind::end) break;
                if (item.kind == ItemKind::sample) {
                    if (history.empty() || item.t > history.back().first) history.emplace_back(item.t, item.eps_T);
                    continue;
                }
                if (history.empty() || item.snap.t_s > history.back().first)
                    history.emplace_back(item.snap.t_s, item.snap.eps_T);
                const FrameInput in{&item.snap, &history};
                if (item.kind == ItemKind::snapshot) {
                    if (!snapshot_renderer)
                        snapshot_renderer.emplace(geometry_of(scene), render_settings_for(scene, scene.outputs.snapshot_width,
                                                                                         scene.outputs.snapshot_height));
                    write_png(dir / ("snapshot_" + format_number(item.snap.t_s) + ".png"), snapshot_renderer->render(in));
                    continue;
                }
                const MovieOutput& m = scene.outputs.movie;
                if (!movie_renderer) movie_renderer.emplace(geometry_of(scene), render_settings_for(scene, m.width, m.height));
                const Image img = movie_renderer->render(in);
                if (want_mp4) {
                    if (!mp4) mp4.emplace(mp4_partial, Mp4Settings{m.width, m.height, m.fps, m.preset, m.crf, 1});
                    mp4->add_frame(img);
                }
                if (want_png) {
                    if (frames == 0) {
                        fs::remove_all(frames_partial);
                        fs::create_directories(frames_partial);
                    }
                    char name[32];
                    std::snprintf(name, sizeof name, "frame_%05ld.png", frames);
                    write_png(frames_partial / name, img);
                }
                std::lock_guard lock(mutex);
                ++frames;
            }
        } catch (...) {
            std::lock_guard lock(mutex);
            error = std::current_exception();
            changed.notify_all();
        }
    }

    void stop_worker() {
        if (!worker.joinable()) return;
        {
            std::lock_guard lock(mutex);
            queue.push_back(Item{ItemKind::end, {}, 0, 0});
            changed.notify_all();
        }
        worker.join();
    }
};

ImageOutputs::ImageOutputs(const Scene& scene, const fs::path& dir) : impl_(std::make_unique<Impl>(scene, dir)) {}

ImageOutputs::~ImageOutputs() {
    try {
        if (impl_) abandon();
    } catch (...) {
        // Destruction after a failure: nothing more can be saved.
    }
}

void ImageOutputs::on_sample(const Snapshot& s) { impl_->push(Item{ItemKind::sample, {}, s.t_s, s.eps_T}); }
void ImageOutputs::on_frame(const Snapshot& s) { impl_->push(Item{ItemKind::frame, s, 0, 0}); }
void ImageOutputs::on_snapshot_time(const Snapshot& s) { impl_->push(Item{ItemKind::snapshot, s, 0, 0}); }

void ImageOutputs::commit() {
    Impl& m = *impl_;
    m.stop_worker();
    if (m.error) {
        const std::exception_ptr e = m.error;
        abandon();
        std::rethrow_exception(e);
    }
    if (m.mp4) {
        m.mp4->finish();
        m.mp4.reset();
        fs::rename(m.mp4_partial, m.dir / "movie.mp4");
    }
    if (m.want_png && m.frames > 0) {
        fs::remove_all(m.dir / "frames");
        fs::rename(m.frames_partial, m.dir / "frames");
    }
    impl_.reset();
}

void ImageOutputs::abandon() {
    Impl& m = *impl_;
    m.stop_worker();
    if (m.mp4) {
        try {
            m.mp4->finish();  // playable, under a name that says what it is
            m.mp4.reset();
            fs::rename(m.mp4_partial, m.dir / "movie.incomplete.mp4");
        } catch (...) {
            m.mp4.reset();
            fs::remove(m.mp4_partial);
        }
    }
    impl_.reset();
}

}  // namespace opendraw
