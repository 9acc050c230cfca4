#include "app/image_outputs.hpp"
#include "app/encoder_priority.hpp"

#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "encode/mp4.hpp"
#include "encode/png.hpp"
#include "observe/atomic_file.hpp"
#include "app/movie_panels.hpp"
#include "scene/movie_timing.hpp"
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
    s.zoom_inset_m = r.zoom_inset_m;
    s.force_arrows = r.force_arrows;
    s.velocity_arrows = r.velocity_arrows;
    if (r.has_zoom_box) s.zoom_box = ViewBox{r.zoom_box_m[0], r.zoom_box_m[1], r.zoom_box_m[2], r.zoom_box_m[3]};
    s.title = scene.name;
    for (const Caption& c : scene.outputs.movie.captions) s.captions.push_back({c.from_s, c.to_s, c.text});
    return s;
}

RenderGeometry render_geometry_of(const Scene& s) {
    return {s.geometry.center_distance_m, s.geometry.roll1_radius_m, s.geometry.roll2_radius_m, s.web.thickness_m,
            s.web.width_m};
}

namespace {

enum class ItemKind { sample, frame, snapshot, barrier, end };

struct Item {
    ItemKind kind;
    Snapshot snap;
    double t = 0, eps_T = 0;
    SampleRow row{};  // a sample's values for the movie's plot panels
};

constexpr std::size_t kMaxQueuedPictures = 12;  // bounds memory; the simulation waits beyond it
constexpr std::size_t kMaxQueuedImages = 4;     // rendered frames waiting for the encoder
// The movie is encoded in segments of this much video; a resumed run re-renders the frames of
// the segment it stopped in (at most this many) from their snapshots.
constexpr int kSegmentSeconds = 2;

// A frame of the open segment, as the worker rendered it: its snapshot and how much of the
// eps_T history its inset saw.
struct PendingFrame {
    Snapshot snap;
    std::uint64_t history_size = 0;
    template <class Ar>
    void fields(Ar& ar) {
        ar(snap), ar(history_size);
    }
};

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

    long barriers = 0;  // barrier items the worker has reached

    // The worker renders; the encoder thread encodes what it rendered, so the two overlap.
    std::deque<Image> to_encode;
    bool encoding = false, encoder_end = false;

    // The worker's own (read by save() only at a barrier, when it is idle).
    std::optional<Mp4Position> mp4_resume;  // where a resumed movie goes on
    std::vector<std::pair<double, double>> history;
    std::vector<SampleRow> rows;  // beside history, for the plot panels (outputs.movie.layout)
    const std::vector<double> slow_down_instants_ = slow_down_instants(scene);
    std::vector<PendingFrame> pending;  // the frames of the open segment
    long movie_frames = 0;              // handed to the encoder, the resumed movie's included
    std::thread worker;
    // The encoder thread's own (read after drain() or once it has stopped).
    std::optional<Mp4Writer> mp4;
    std::thread encoder;

    Impl(const Scene& s, const fs::path& d)
        : scene(s), dir(d), want_mp4(s.outputs.movie.enabled && s.outputs.movie.format != MovieFormat::png),
          want_png(s.outputs.movie.enabled && s.outputs.movie.format != MovieFormat::mp4),
          mp4_partial(d / "movie.mp4.partial"), frames_partial(d / "frames.partial") {
        start();
    }
    void start() {
        worker = std::thread([this] { run(); });
        if (want_mp4) encoder = std::thread([this] { encode(); });
    }
    struct Deferred {};  // the caller starts the worker
    Impl(const Scene& s, const fs::path& d, Deferred)
        : scene(s), dir(d), want_mp4(s.outputs.movie.enabled && s.outputs.movie.format != MovieFormat::png),
          want_png(s.outputs.movie.enabled && s.outputs.movie.format != MovieFormat::mp4),
          mp4_partial(d / "movie.mp4.partial"), frames_partial(d / "frames.partial") {}

    bool with_panels() const { return !scene.outputs.movie.layout.panels.empty(); }

    Mp4Settings mp4_settings() const {
        const MovieOutput& m = scene.outputs.movie;
        return Mp4Settings{m.width, m.height, m.fps, m.preset, m.crf, 1, kSegmentSeconds * m.fps};
    }

    // Renders a movie frame with the history as it stood then; `again`: a frame of a resumed
    // segment, whose PNG (if any) is on disk already.
    void movie_frame(std::optional<Renderer>& renderer, const Snapshot& snap, std::size_t history_size, bool again) {
        const MovieOutput& m = scene.outputs.movie;
        const int panel_w = m.layout.panels.empty() ? 0 : m.layout.panel_width_px;
        if (!renderer) renderer.emplace(render_geometry_of(scene), render_settings_for(scene, m.width - panel_w, m.height));
        std::vector<std::pair<double, double>> seen;
        const std::vector<std::pair<double, double>>* shown = &history;
        if (history_size < history.size()) {
            seen.assign(history.begin(), history.begin() + static_cast<std::ptrdiff_t>(history_size));
            shown = &seen;
        }
        // A movie whose rate bends shows it; a constant rate needs no HUD line.
        const FrameInput in{&snap, shown, m.slow_down.active() ? movie_rate(m, slow_down_instants_, snap.t_s) : 0.0};
        Image img = renderer->render(in);
        if (panel_w > 0) img = side_by_side(img, movie_panels(scene, rows, history_size, snap.t_s, panel_w, m.height));
        if (want_png && !again) {
            if (frames == 0) {
                fs::remove_all(frames_partial);
                fs::create_directories(frames_partial);
            }
            char name[32];
            std::snprintf(name, sizeof name, "frame_%05ld.png", frames);
            write_png(frames_partial / name, img);
        }
        if (want_mp4) {
            // Segments end at whole multiples of their length (a resumed movie starts at one).
            ++movie_frames;
            if (movie_frames % mp4_settings().segment_frames == 0) pending.clear();
            else pending.push_back(PendingFrame{snap, history_size});
            std::unique_lock lock(mutex);
            changed.wait(lock, [&] { return to_encode.size() < kMaxQueuedImages || error; });
            if (!error) to_encode.push_back(std::move(img));
            changed.notify_all();
        }
        if (!again) {
            std::lock_guard lock(mutex);
            ++frames;
        }
    }

    void encode() {
        lower_this_threads_priority_for_encoding();
        try {
            for (;;) {
                Image img;
                {
                    std::unique_lock lock(mutex);
                    changed.wait(lock, [&] { return !to_encode.empty() || encoder_end || error; });
                    if (to_encode.empty() || error) return;  // the end, once everything is encoded
                    img = std::move(to_encode.front());
                    to_encode.pop_front();
                    encoding = true;
                    changed.notify_all();
                }
                if (!mp4) mp4.emplace(mp4_partial, mp4_settings(), mp4_resume ? &*mp4_resume : nullptr);
                mp4->add_frame(img);
                std::lock_guard lock(mutex);
                encoding = false;
                changed.notify_all();
            }
        } catch (...) {
            std::lock_guard lock(mutex);
            error = std::current_exception();
            encoding = false;
            changed.notify_all();
        }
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
        try {
            // A resumed movie: the frames of its open segment again, into a fresh segment.
            const std::vector<PendingFrame> again = std::move(pending);
            pending.clear();
            for (const PendingFrame& f : again) movie_frame(movie_renderer, f.snap, f.history_size, true);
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
                if (item.kind == ItemKind::barrier) {
                    std::lock_guard lock(mutex);
                    ++barriers;
                    changed.notify_all();
                    continue;
                }
                if (item.kind == ItemKind::sample) {
                    if (history.empty() || item.t > history.back().first) {
                        history.emplace_back(item.t, item.eps_T);
                        if (with_panels()) rows.push_back(item.row);
                    }
                    continue;
                }
                if (history.empty() || item.snap.t_s > history.back().first) {
                    history.emplace_back(item.snap.t_s, item.snap.eps_T);
                    if (with_panels()) rows.push_back(SampleRow::of(item.snap));
                }
                if (item.kind == ItemKind::snapshot) {
                    const FrameInput in{&item.snap, &history};
                    if (!snapshot_renderer)
                        snapshot_renderer.emplace(render_geometry_of(scene), render_settings_for(scene, scene.outputs.snapshot_width,
                                                                                         scene.outputs.snapshot_height));
                    write_png(dir / ("snapshot_" + format_number(item.snap.t_s) + ".png"), snapshot_renderer->render(in));
                    continue;
                }
                movie_frame(movie_renderer, item.snap, history.size(), false);
            }
        } catch (...) {
            std::lock_guard lock(mutex);
            error = std::current_exception();
            changed.notify_all();
        }
    }

    // Waits until the worker has handled everything queued before (it is then idle: the caller is
    // the only producer). Throws what the worker failed with.
    void drain() {
        std::unique_lock lock(mutex);
        const long target = barriers + 1;
        queue.push_back(Item{ItemKind::barrier, {}, 0, 0});
        changed.notify_all();
        changed.wait(lock, [&] { return (barriers >= target && to_encode.empty() && !encoding) || error; });
        if (error) std::rethrow_exception(error);
    }

    // Stops the worker, then the encoder once it has encoded what the worker handed it.
    void stop_worker() {
        if (worker.joinable()) {
            {
                std::lock_guard lock(mutex);
                queue.push_back(Item{ItemKind::end, {}, 0, 0});
                changed.notify_all();
            }
            worker.join();
        }
        if (encoder.joinable()) {
            {
                std::lock_guard lock(mutex);
                encoder_end = true;
                changed.notify_all();
            }
            encoder.join();
        }
    }
};

ImageOutputs::ImageOutputs(const Scene& scene, const fs::path& dir) : impl_(std::make_unique<Impl>(scene, dir)) {}

ImageOutputs::ImageOutputs(const Scene& scene, const fs::path& dir, Resume)
    : impl_(std::make_unique<Impl>(scene, dir, Impl::Deferred{})) {}

void ImageOutputs::restore(ArchiveReader& checkpoint) {
    // The worker starts on the restored state.
    Impl& m = *impl_;
    bool has_mp4 = false;
    Mp4Position at;
    checkpoint(m.frames), checkpoint(m.history), checkpoint(m.rows), checkpoint(has_mp4), checkpoint(at),
        checkpoint(m.pending);
    if (has_mp4) {
        m.mp4_resume = at;
        const fs::path packets = m.mp4_partial.string() + ".packets";
        std::error_code ec;
        const auto size = fs::file_size(packets, ec);
        if (ec || static_cast<long>(size) < at.packet_bytes)
            checkpoint.fail(packets.string() + " is " + (ec ? "missing" : "shorter than recorded") +
                            "; the movie cannot be resumed");
    } else if (!m.pending.empty()) checkpoint.fail("corrupted (movie frames pending without a movie)");
    if (has_mp4) m.movie_frames = at.frames;
    if (!m.worker.joinable()) m.start();
}

void ImageOutputs::save(ArchiveWriter& ar) const {
    Impl& m = *impl_;
    m.drain();
    // A movie not started yet (no frame so far) starts fresh on resume, as it would have.
    const bool has_mp4 = m.mp4.has_value() || m.mp4_resume.has_value();
    const Mp4Position at = m.mp4 ? m.mp4->segment_start() : m.mp4_resume.value_or(Mp4Position{});
    ar(m.frames), ar(m.history), ar(m.rows), ar(has_mp4), ar(at), ar(m.pending);
}

ImageOutputs::~ImageOutputs() {
    try {
        if (impl_) abandon();
    } catch (...) {
        // Destruction after a failure: nothing more can be saved.
    }
}

void ImageOutputs::on_sample(const Snapshot& s) {
    impl_->push(Item{ItemKind::sample, {}, s.t_s, s.eps_T, SampleRow::of(s)});
}
void ImageOutputs::on_frame(const Snapshot& s) {
    if (impl_->scene.outputs.movie.enabled) impl_->push(Item{ItemKind::frame, s, 0, 0});  // else a FrameStore keeps them
}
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

void ImageOutputs::suspend() {
    Impl& m = *impl_;
    m.stop_worker();
    m.mp4.reset();  // no MP4: its packets file stays for the resumed run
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
