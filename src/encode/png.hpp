// PNG files for rendered frames, golden images and the diff tool (libpng 1.6).
#pragma once

#include <filesystem>

#include "encode/image.hpp"

namespace opendraw {

// Writes 8-bit RGB, non-interlaced. The data goes to "<path>.partial", which is renamed to <path>
// only when complete, so a failure never leaves a complete-looking file (nor the .partial one).
// Throws std::runtime_error naming <path> on failure.
void write_png(const std::filesystem::path& path, const Image& image);

// Reads any PNG as 8-bit RGB: 16-bit is scaled to 8, gray is replicated, palettes are expanded and
// alpha (or tRNS transparency) is dropped, not composited: a pixel keeps its colour whatever its
// opacity. Throws ImageError("<path>: <reason>") on a missing, unreadable or corrupt file.
// A header larger than these is refused before its pixels are allocated (2^26 RGB pixels are
// 192 MiB).
inline constexpr unsigned kMaxImageSide = 16384;
inline constexpr unsigned long long kMaxImagePixels = 1ull << 26;
Image read_png(const std::filesystem::path& path);

}  // namespace opendraw
