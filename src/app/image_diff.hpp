// Visual-regression metric for rendered frames (`opendraw diff` and the renderer's golden tests).
//
// The same scene rendered by another Mesa/LLVM version moves anti-aliased edges by a fraction of
// a pixel and shifts colours by a few levels; a real regression changes whole features. So, in
// the manner of VTK's image test: a pixel of A matches if B, within A's 3x3 neighbourhood, has a
// colour within `channel_threshold` of it in every channel, and symmetrically B against A; a pixel
// differs if it fails either direction (a feature missing from B and one added to B both count).
// The metric is the percentage of differing pixels, 0..100.
//
// One refinement over testing the nine colours themselves: B's candidates are the blends
// (1 - t) B(x,y) + t B(neighbour), t in [0, 1], which include the nine colours (t = 0, 1). A
// straight black/white edge moved by 0.3 px turns its anti-aliased pixel from, say, 178 into 102;
// B's neighbourhood then holds 255, 102 and 0, none within 24 of 178, and the whole edge (2000
// pixels are 0.1% of 1920x1080) would fail. A sub-pixel shift towards a neighbour is such a blend,
// so it passes. Blends never leave the range of the neighbourhood, so in flat regions the test is
// the plain per-channel threshold, and a missing, added or recoloured feature wider than the
// one-pixel allowance still fails.
//
// Cost: one comparison per pixel where the images agree; at most 2 x 8 blend tests where not.
#pragma once

#include "encode/image.hpp"

namespace opendraw {

inline constexpr int kDefaultChannelThreshold = 24;     // of 255: "a few levels" with margin
inline constexpr double kDefaultTolerancePercent = 0.1;  // of the pixels

struct DiffResult {
    double metric = 0;  // percentage of differing pixels, 0..100
    long differing_pixels = 0;
    long total_pixels = 0;
    Image diff_image;  // A dimmed to 25% grey, differing pixels magenta (255, 0, 255)
};

// Throws ImageError if the sizes differ, std::invalid_argument for a threshold outside 0..255.
DiffResult compare_images(const Image& a, const Image& b, int channel_threshold = kDefaultChannelThreshold);

}  // namespace opendraw
