// Dotted key paths and the words of the loaders' messages (internal to src/scene): a key's parent
// and child, a list of valid words, and the nearest valid word for a typo.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace opendraw {

std::string join(const std::vector<std::string_view>& words, std::string_view separator);

template <class E, std::size_t N>
std::vector<std::string_view> names(const std::pair<std::string_view, E> (&options)[N]) {
    std::vector<std::string_view> out;
    for (const auto& option : options) out.push_back(option.first);
    return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b);
// "did you mean 'x'; valid: ..." for a near miss; otherwise "valid: ...", so the user still
// learns the valid words.
std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& valid, std::string_view separator);

std::string parent_of(const std::string& key);                    // "a.b.c" -> "a.b"
std::string child_of(const std::string& key, std::string_view name);  // ("a", "b") -> "a.b"

}  // namespace opendraw
