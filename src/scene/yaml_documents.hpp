// The one YAML document of a scene or sweep file, read around a bug of yaml-cpp 0.7 (Debian 12):
// its LoadAll loops for ever, allocating, on some malformed inputs (a document that starts with
// ','), fixed upstream in 2024 (jbeder/yaml-cpp pull request 1319). Documents are counted here
// with the parser's events, at most two, and the first is built by YAML::Load.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

namespace opendraw {

struct YamlDocuments {
    YAML::Node first;                    // null when the text holds no document
    std::optional<YAML::Mark> second;    // where a second document starts, if there is one
};

// Throws YAML::Exception (with its mark) on a syntax error, as YAML::Load does.
YamlDocuments read_yaml_documents(const std::string& text);

}  // namespace opendraw
