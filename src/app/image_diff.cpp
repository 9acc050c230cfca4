#include "app/image_diff.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace opendraw {
namespace {

using Pixel = const std::uint8_t*;

bool within(Pixel p, Pixel q, int threshold) {
    return std::abs(p[0] - q[0]) <= threshold && std::abs(p[1] - q[1]) <= threshold &&
           std::abs(p[2] - q[2]) <= threshold;
}

// Whether some blend c + t (n - c), t in [0, 1], is within `threshold` of p in every channel: each
// channel allows an interval of t, and the intervals must meet inside [0, 1]. The bounds are kept
// as fractions and compared by cross-multiplication: exact, and no divisions in the hot loop.
bool near_blend(Pixel p, Pixel c, Pixel n, int threshold) {
    int lo_num = 0, lo_den = 1, hi_num = 1, hi_den = 1;  // t in [lo_num / lo_den, hi_num / hi_den]
    for (int k = 0; k < 3; ++k) {
        const int e = p[k] - c[k], d = n[k] - c[k];
        if (d == 0) {
            if (std::abs(e) > threshold) return false;
            continue;
        }
        // e - threshold <= t d <= e + threshold, divided by d with a positive denominator.
        const int from = d > 0 ? e - threshold : -(e + threshold), to = d > 0 ? e + threshold : threshold - e;
        const int den = std::abs(d);
        if (from * lo_den > lo_num * den) {
            lo_num = from;
            lo_den = den;
        }
        if (to * hi_den < hi_num * den) {
            hi_num = to;
            hi_den = den;
        }
        if (lo_num * hi_den > hi_num * lo_den) return false;
    }
    return true;
}

// Whether p, the pixel at (x, y) of one image, matches `other` within the one-pixel neighbourhood.
bool matches(Pixel p, const Image& other, int x, int y, int threshold) {
    const Pixel c = other.pixel(x, y);
    if (within(p, c, threshold)) return true;
    for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, other.height - 1); ++ny)
        for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, other.width - 1); ++nx)
            if ((nx != x || ny != y) && near_blend(p, c, other.pixel(nx, ny), threshold)) return true;
    return false;
}

std::string size_text(const Image& image) { return std::to_string(image.width) + "x" + std::to_string(image.height); }

void check_buffer(const Image& image) {
    if (image.width < 0 || image.height < 0 ||
        image.rgb.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
        throw ImageError("a " + size_text(image) + " image cannot hold " + std::to_string(image.rgb.size()) + " bytes");
}

}  // namespace

DiffResult compare_images(const Image& a, const Image& b, int channel_threshold) {
    if (channel_threshold < 0 || channel_threshold > 255)
        throw std::invalid_argument("channel threshold " + std::to_string(channel_threshold) + " is outside 0..255");
    check_buffer(a);
    check_buffer(b);
    if (a.width != b.width || a.height != b.height)
        throw ImageError("images differ in size: " + size_text(a) + " and " + size_text(b));
    DiffResult r;
    r.total_pixels = static_cast<long>(a.width) * a.height;
    r.diff_image = Image(a.width, a.height);
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const Pixel pa = a.pixel(x, y), pb = b.pixel(x, y);
            std::uint8_t* out = r.diff_image.pixel(x, y);
            // Agreeing in place answers both directions at once: the common case, kept cheap.
            const bool same = within(pa, pb, channel_threshold) ||
                              (matches(pa, b, x, y, channel_threshold) && matches(pb, a, x, y, channel_threshold));
            if (same) {
                // Rec. 601 luma at a quarter of its brightness, rounded.
                const auto grey = static_cast<std::uint8_t>((299 * pa[0] + 587 * pa[1] + 114 * pa[2] + 2000) / 4000);
                out[0] = out[1] = out[2] = grey;
            } else {
                ++r.differing_pixels;
                out[0] = 255;
                out[1] = 0;
                out[2] = 255;
            }
        }
    }
    r.metric = r.total_pixels ? 100.0 * static_cast<double>(r.differing_pixels) / static_cast<double>(r.total_pixels) : 0;
    return r;
}

}  // namespace opendraw
