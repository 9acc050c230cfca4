// An RGB8 picture in memory: the currency between renderer, encoders and the diff tool.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace opendraw {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // row-major, top row first, 3 bytes per pixel

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
    std::uint8_t* pixel(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
    const std::uint8_t* pixel(int x, int y) const {
        return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
    }
};

// Unreadable, corrupt or mismatched image input (the diff tool's exit code 2).
struct ImageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace opendraw
