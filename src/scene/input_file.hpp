// Bounded reads of the files a user hands to opendraw (scenes, sweeps, shard tables): a path that
// is not a regular file (a FIFO, a device, /proc) or is larger than the limit is refused before
// anything is read, so a mistaken path cannot hang the tool or exhaust its memory.
#pragma once

#include <cstddef>
#include <string>

namespace opendraw {

inline constexpr std::size_t kMaxSceneFileBytes = std::size_t{1} << 20;   // 1 MiB: scenes and sweeps
inline constexpr std::size_t kMaxTableFileBytes = std::size_t{1} << 30;   // 1 GiB: a shard's table.csv

// The file's whole text. Throws SceneError "<path>: <what>: ..." naming the limit when refused.
std::string read_input_file(const std::string& path, const std::string& what, std::size_t max_bytes);

}  // namespace opendraw
