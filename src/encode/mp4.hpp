// H.264 (libx264) in MP4 from RGB frames: the `movie.mp4` output (docs/outputs.md).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "encode/image.hpp"

namespace opendraw {

struct Mp4Settings {
    int width = 0, height = 0;  // both even (yuv420p halves the chroma planes)
    int fps = 0;
    std::string preset = "veryfast";  // x264 preset name
    int crf = 20;                     // x264 constant rate factor, 0..51
    int threads = 1;                  // x264 threads, 0 = auto; a fixed count gives reproducible bytes
    // Frames per independently encoded segment (a fresh encoder each, opening with a keyframe),
    // 0 for one segment. A run's checkpoint restarts its movie at a segment's start.
    int segment_frames = 0;
};

// Where the movie stood at its last segment's end: frames encoded, bytes of the packets file.
struct Mp4Position {
    long frames = 0;
    long packet_bytes = 0;
    template <class Ar>
    void fields(Ar& ar) {
        ar(frames), ar(packet_bytes);
    }
};

// yuv420p with BT.709 primaries, transfer and matrix, limited (TV) range, tagged in both the H.264
// stream and the MP4 'colr' box so players don't guess BT.601. Frame i has pts i in time base
// 1/fps, so the movie lasts exactly frames/fps. The moov box goes first (faststart) for streaming.
class Mp4Writer {
public:
    // Writes exactly `path` (the container is forced to MP4, so a ".partial" name is fine) when
    // finished; until then the encoded segments go to "<path>.packets". With `resume`, that file
    // is cut back to the position and encoding goes on from its frame.
    // Throws std::invalid_argument for odd or non-positive sizes, fps <= 0, crf outside 0..51 or
    // threads < 0; std::runtime_error naming the path and FFmpeg's error text otherwise.
    Mp4Writer(const std::filesystem::path& path, const Mp4Settings& settings, const Mp4Position* resume = nullptr);
    ~Mp4Writer();  // without finish(): no MP4 is written; the packets file stays
    Mp4Writer(const Mp4Writer&) = delete;
    Mp4Writer& operator=(const Mp4Writer&) = delete;

    void add_frame(const Image& image);  // size must match the settings (std::invalid_argument)
    void finish();                       // flush, write the trailer, close; idempotent
    long frames_written() const;
    Mp4Position segment_start() const;  // the position after the last whole segment

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace opendraw
