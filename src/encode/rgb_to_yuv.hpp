// The encoder's colour conversion: an RGB8 picture (full range, as rendered) to the planes of
// BT.709 limited-range YUV 4:2:0, the matrix and range the MP4 is tagged with.
#pragma once

#include <cstdint>

#include "encode/image.hpp"

namespace opendraw {

struct Yuv420Planes {
    std::uint8_t *y, *u, *v;
    int y_stride, uv_stride;  // bytes per row
};

// Y per pixel; U and V from each 2x2 block's mean colour (centred siting, JPEG's). Width and
// height must be even. Integer arithmetic: the same bytes on every machine.
void rgb_to_yuv420_bt709(const Image& image, const Yuv420Planes& out);

}  // namespace opendraw
