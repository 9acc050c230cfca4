// Scene files: YAML in, validated SI Scene out. The only code in the project that reads YAML.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace opendraw {

// Thrown for any bad input. what() is one line:
//   "<file>:<line>:<key>: <problem>; valid: <range>"   (line is "--set" for override values and is
//                                                      left out, with its colon, for defaulted values)
//   "<file>:<line>:<column>: YAML syntax error: <message>"
//   "<file>: cannot read scene file"
struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Loads `path`, applies the `--set` overrides (each "dotted.key=value", in order), fills in the
// defaults of scene.hpp, validates and converts to SI.
Scene load_scene(const std::string& path, const std::vector<std::string>& set_overrides = {});

}  // namespace opendraw
