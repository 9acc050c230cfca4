#include "app/keys.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "scene/loader.hpp"

namespace opendraw {

namespace {

std::string cell(const std::string& text) {
    std::string out;
    for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out.empty() ? "" : out;
}

std::string code(const std::string& text) { return text.empty() ? "" : "`" + text + "`"; }

}  // namespace

std::string scene_keys_markdown() {
    std::string out = "| key | type | unit | default | valid | meaning |\n| --- | --- | --- | --- | --- | --- |\n";
    for (const KeyReference& k : scene_key_reference())
        out += "| " + code(k.key) + " | " + cell(k.type) + " | " + cell(k.unit) + " | " + cell(k.default_value) +
               " | " + cell(k.valid) + " | " + cell(k.meaning) + " |\n";
    return out;
}

int keys_command(int argc, const char* const* argv) {
    bool markdown = false;
    for (int i = 0; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--markdown") {
            markdown = true;
        } else {
            std::fprintf(stderr, "opendraw keys: unknown option '%s'; valid: --markdown\n", arg.c_str());
            return 2;
        }
    }
    if (markdown) {
        std::fputs(scene_keys_markdown().c_str(), stdout);
        return 0;
    }
    const std::vector<KeyReference> keys = scene_key_reference();
    std::size_t width = 0;
    for (const KeyReference& k : keys) width = std::max(width, k.key.size());
    for (const KeyReference& k : keys) {
        const std::string unit = k.unit.empty() ? "" : " [" + k.unit + "]";
        std::printf("%-*s  %s%s, default %s; valid: %s\n%*s  %s\n", static_cast<int>(width), k.key.c_str(),
                    k.type.c_str(), unit.c_str(), k.default_value.c_str(), k.valid.c_str(), static_cast<int>(width), "",
                    k.meaning.c_str());
    }
    return 0;
}

}  // namespace opendraw
