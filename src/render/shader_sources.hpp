#pragma once

#include <string_view>

namespace opendraw {

// GLSL source of shaders/<name> (e.g. "flat.vert"), embedded at build time; nullptr if unknown.
const char* shader_source(std::string_view name);

}  // namespace opendraw
