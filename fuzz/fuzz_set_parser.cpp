// libFuzzer target: the --set overrides. Each line of the input is one KEY=VALUE given to the
// shipped steady-state scene, as the command line would give it.
#include <cstdint>
#include <string>
#include <vector>

#include "scene/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> sets(1);
    for (std::size_t i = 0; i < size && sets.size() <= 16; ++i) {
        if (data[i] == '\n') sets.emplace_back();
        else sets.back() += static_cast<char>(data[i]);
    }
    try {
        (void)opendraw::load_scene(OPENDRAW_SOURCE_DIR "/scenes/steady_state.yaml", sets);
    } catch (const opendraw::SceneError&) {
    }
    return 0;
}
