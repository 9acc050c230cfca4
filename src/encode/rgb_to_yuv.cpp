#include "encode/rgb_to_yuv.hpp"

namespace opendraw {

namespace {

// BT.709 luma weights (ITU-R BT.709-6, item 3.2) and the limited range's spans: Y' in 16..235
// (219 steps), C in 16..240 (224 steps) for R'G'B' in 0..255.
constexpr double kKr = 0.2126, kKb = 0.0722, kKg = 1.0 - kKr - kKb;
constexpr double kYSpan = 219.0 / 255.0, kCSpan = 224.0 / 255.0;

// Coefficients in 16-bit fixed point.
constexpr int fixed(double c) { return static_cast<int>(c * 65536.0 + (c < 0 ? -0.5 : 0.5)); }
constexpr int kYr = fixed(kYSpan * kKr), kYg = fixed(kYSpan * kKg), kYb = fixed(kYSpan * kKb);
// Cb = (B - Y) / (2 (1 - Kb)), Cr = (R - Y) / (2 (1 - Kr)), each scaled to the chroma span.
constexpr int kUr = fixed(-kCSpan * kKr / (2 * (1 - kKb))), kUg = fixed(-kCSpan * kKg / (2 * (1 - kKb))),
              kUb = fixed(kCSpan * 0.5);
constexpr int kVr = fixed(kCSpan * 0.5), kVg = fixed(-kCSpan * kKg / (2 * (1 - kKr))),
              kVb = fixed(-kCSpan * kKb / (2 * (1 - kKr)));

}  // namespace

void rgb_to_yuv420_bt709(const Image& image, const Yuv420Planes& out) {
    const int w = image.width, h = image.height;
    constexpr int kYOffset = (16 << 16) + (1 << 15);
    // Chroma from sums of four pixels: the fixed point gains two bits.
    constexpr int kCOffset = (128 << 18) + (1 << 17);
    for (int row = 0; row < h; row += 2) {
        const std::uint8_t* __restrict a = image.pixel(0, row);
        const std::uint8_t* __restrict b = image.pixel(0, row + 1);
        std::uint8_t* __restrict ya = out.y + static_cast<long>(row) * out.y_stride;
        std::uint8_t* __restrict yb = ya + out.y_stride;
        std::uint8_t* __restrict u = out.u + static_cast<long>(row / 2) * out.uv_stride;
        std::uint8_t* __restrict v = out.v + static_cast<long>(row / 2) * out.uv_stride;
        for (int x = 0; x < w; ++x) {
            const int i = 3 * x;
            ya[x] = static_cast<std::uint8_t>((kYr * a[i] + kYg * a[i + 1] + kYb * a[i + 2] + kYOffset) >> 16);
            yb[x] = static_cast<std::uint8_t>((kYr * b[i] + kYg * b[i + 1] + kYb * b[i + 2] + kYOffset) >> 16);
        }
        for (int x = 0; x < w / 2; ++x) {
            const int i = 6 * x;
            const int r = a[i] + a[i + 3] + b[i] + b[i + 3];
            const int g = a[i + 1] + a[i + 4] + b[i + 1] + b[i + 4];
            const int bl = a[i + 2] + a[i + 5] + b[i + 2] + b[i + 5];
            u[x] = static_cast<std::uint8_t>((kUr * r + kUg * g + kUb * bl + kCOffset) >> 18);
            v[x] = static_cast<std::uint8_t>((kVr * r + kVg * g + kVb * bl + kCOffset) >> 18);
        }
    }
}

}  // namespace opendraw
