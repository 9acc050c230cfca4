// A run's movie frames kept as web states instead of pictures: what a sweep's movie plot
// (app/sweep_movie) composes from. Written as <run folder>/frames.states when the run ends.
#pragma once

#include <filesystem>
#include <vector>

#include "sim/observer.hpp"

namespace opendraw {

inline constexpr const char* kFrameStatesFile = "frames.states";

class FrameStore final : public Observer {
public:
    void on_frame(const Snapshot& s) override { frames_.push_back(s); }
    // A checkpoint keeps the frames so far, so a resumed run writes them all.
    void save(ArchiveWriter& ar) const override { ar(frames_); }
    void restore(ArchiveReader& ar) override { ar(frames_); }
    void write(const std::filesystem::path& path) const;  // atomically
    const std::vector<Snapshot>& frames() const { return frames_; }

private:
    std::vector<Snapshot> frames_;
};

// The frames a FrameStore wrote. Throws std::runtime_error naming the file if it is missing,
// truncated or of another format.
std::vector<Snapshot> read_frame_states(const std::filesystem::path& path);

}  // namespace opendraw
