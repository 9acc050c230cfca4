#include "observe/frame_store.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "observe/atomic_file.hpp"

namespace opendraw {

namespace {
// Native byte order and sizes, as the checkpoints: the file is read by the build that wrote it
// (a sweep's --plots-only), not exchanged.
constexpr const char* kMagic = "opendraw frame states 1\n";
}  // namespace

void FrameStore::write(const std::filesystem::path& path) const {
    ArchiveWriter ar;
    ar(frames_);
    write_file_atomically(path, kMagic + ar.take());
}

std::vector<Snapshot> read_frame_states(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path.string() + ": missing; the movie plot needs the sweep run with --render");
    const std::string bytes(std::istreambuf_iterator<char>(in), {});
    const std::string magic = kMagic;
    if (bytes.compare(0, magic.size(), magic) != 0) throw std::runtime_error(path.string() + ": not a frame-states file");
    const std::string body = bytes.substr(magic.size());
    std::vector<Snapshot> frames;
    try {
        ArchiveReader ar(body, path.string());
        ar(frames);
        if (!ar.at_end()) ar.fail("trailing bytes");
    } catch (const CheckpointError& e) {
        throw std::runtime_error(e.what());
    }
    return frames;
}

}  // namespace opendraw
