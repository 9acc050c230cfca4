// The picture half of a run: an observer that hands movie frames and snapshots to a worker thread,
// which renders them (OSMesa) and encodes them (MP4 and/or PNG) while the simulation goes on.
// Files appear under their final names only when complete:
//   movie.mp4.partial -> movie.mp4            frames.partial/ -> frames/
// A run that stops early (interrupt, divergence, error) finishes the movie as a playable
// movie.incomplete.mp4 and leaves frames.partial/; a previous movie.mp4 or frames/ stays untouched.
#pragma once

#include <filesystem>
#include <memory>

#include "scene/scene.hpp"
#include "sim/observer.hpp"

namespace opendraw {

class ImageOutputs final : public Observer {
public:
    ImageOutputs(const Scene& scene, const std::filesystem::path& dir);
    // The outputs of a checkpointed run, resumed: nothing happens before restore().
    struct Resume {};
    ImageOutputs(const Scene& scene, const std::filesystem::path& dir, Resume);
    ~ImageOutputs() override;  // without commit(): as for a run that stopped early

    void on_sample(const Snapshot& s) override;
    void on_frame(const Snapshot& s) override;
    void on_snapshot_time(const Snapshot& s) override;
    // Waits for the worker, then records frames so far, the eps_T history and the movie's open
    // segment (its frames' snapshots, rendered again on resume).
    void save(ArchiveWriter& ar) const override;
    void restore(ArchiveReader& ar) override;

    // Waits for the worker, then renames the outputs to their final names. Throws if the worker failed.
    void commit();
    // Waits for the worker and keeps what was made under the early-stop names.
    void abandon();
    // Waits for the worker and leaves the partial outputs as they are, for a resumed run.
    void suspend();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The renderer settings a scene asks for (pictures of `width` x `height`), and its rolls and web.
struct RenderSettings;
struct RenderGeometry;
RenderSettings render_settings_for(const Scene& scene, int width, int height);
RenderGeometry render_geometry_of(const Scene& scene);

}  // namespace opendraw
