// libFuzzer target: any bytes as a PNG for `opendraw diff`. read_png must return an image or
// throw ImageError; a huge header is refused before its pixels are allocated.
#include <cstdint>

#include "encode/png.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = opendraw::fuzz::input_path(".png");
    opendraw::fuzz::write_input(path, data, size);
    try {
        (void)opendraw::read_png(path);
    } catch (const opendraw::ImageError&) {
    }
    return 0;
}
