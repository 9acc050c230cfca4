// YAML scalars as the loaders read them (internal to src/scene): YAML 1.2 core-schema numbers,
// plain against quoted scalars, and how a value is named in an error message.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace opendraw {

// 12 significant digits: a sum such as 0.65 + 0.675 prints as 1.325, not 1.3250000000000002.
std::string format(double v);
// Scalars in messages: "'abc'", "quoted string '1400'" (a string in YAML, not a number), "a map".
std::string describe(const YAML::Node& node);
// yaml-cpp tags plain scalars "?" and quoted ones "!"; only plain scalars are numbers or booleans.
bool is_plain(const YAML::Node& node);
// A YAML 1.2 core-schema float (".inf", ".nan", "1.5e-3", ...), or nothing for any other text.
std::optional<double> to_double(const YAML::Node& node);
std::optional<long long> to_integer(const YAML::Node& node);
std::optional<std::size_t> to_index(std::string_view s);

}  // namespace opendraw
