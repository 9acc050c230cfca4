// A run's checkpoint on disk, <run folder>/checkpoint.bin (docs/clusters.md): a header that says
// which build and which resolved scene wrote it, the simulation's payload, and a checksum of all
// of it. Written atomically (a .partial, fsync, rename), so a kill mid-write leaves the previous
// checkpoint whole.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "observe/archive.hpp"
#include "scene/scene.hpp"

namespace opendraw {

inline constexpr const char* kCheckpointFile = "checkpoint.bin";

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ULL);
// The build's identity: a hash of every source file and of the compiler and flags (CMake writes it).
const std::string& build_id();
// The identity of a run's inputs: its resolved scene and its name (a sweep renames its runs).
std::uint64_t scene_hash(const Scene& scene);
std::string hex64(std::uint64_t value);

struct CheckpointHeader {
    std::string build_id;
    std::uint64_t scene_hash = 0;
    std::string scene_name;
    double t_s = 0;  // the simulated time it resumes at
};

void write_checkpoint_file(const std::filesystem::path& path, const CheckpointHeader& header, const std::string& payload);

// Reads and checks a checkpoint: CheckpointError (naming the file) if it is truncated, corrupted,
// or not written by this build for this scene. Returns the payload; `header` receives the header.
std::string read_checkpoint_file(const std::filesystem::path& path, const Scene& scene, CheckpointHeader& header);

}  // namespace opendraw
