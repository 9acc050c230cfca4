// libFuzzer target: any bytes as a scene file. The loader must return a scene or throw
// SceneError; anything else (another exception, a crash, a sanitizer report, a hang) is a finding.
#include <cstdint>

#include "fuzz_input.hpp"
#include "scene/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = opendraw::fuzz::input_path(".yaml");
    opendraw::fuzz::write_input(path, data, size);
    try {
        (void)opendraw::load_scene(path);
    } catch (const opendraw::SceneError&) {
    }
    return 0;
}
