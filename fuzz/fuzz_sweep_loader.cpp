// libFuzzer target: any bytes as a sweep file, its scene the shipped steady state (found from the
// source tree), so that runs, grids, sets and plots are all reached.
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "scene/loader.hpp"
#include "scene/sweep_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // The sweep names its scene relative to itself: put it beside a copy of a small scene.
    static const std::string dir = [] {
        const std::string d = opendraw::fuzz::input_path("_sweep");
        std::filesystem::create_directories(d);
        std::filesystem::copy_file(OPENDRAW_SOURCE_DIR "/scenes/steady_state.yaml", d + "/steady_state.yaml",
                                   std::filesystem::copy_options::overwrite_existing);
        return d;
    }();
    static const std::string path = dir + "/fuzz.sweep.yaml";
    opendraw::fuzz::write_input(path, data, size);
    try {
        (void)opendraw::load_sweep(path);
    } catch (const opendraw::SceneError&) {
    }
    return 0;
}
