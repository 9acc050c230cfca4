// `--set dotted.key=value`: writes one value into a scene's YAML tree before the loader reads it,
// so that an override passes every check a value in the file does.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>
#include <string>

namespace opendraw {

// What went wrong and at which key; the loader adds the file name and "--set".
struct SetOverrideError : std::runtime_error {
    SetOverrideError(std::string key_, const std::string& text) : std::runtime_error(text), key(std::move(key_)) {}
    std::string key;
};

// Applies "dotted.key=value" to `root` (a map). Missing sections are created, list entries must
// exist (an index past the end is an error). Every key written or created is added to `written`,
// so that errors about it can name --set instead of a file line.
void apply_set_override(YAML::Node root, const std::string& assignment, std::set<std::string>& written);

}  // namespace opendraw
