#include "scene/key_words.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace opendraw {

std::string join(const std::vector<std::string_view>& words, std::string_view separator) {
    std::string out;
    for (std::string_view word : words) {
        if (!out.empty()) out += separator;
        out += word;
    }
    return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 0; i < a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i + 1;
        for (std::size_t j = 0; j < b.size(); ++j) {
            const std::size_t above_left = row[j + 1];
            row[j + 1] = std::min({row[j + 1] + 1, row[j] + 1, diagonal + (a[i] != b[j] ? 1 : 0)});
            diagonal = above_left;
        }
    }
    return row[b.size()];
}

std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& valid,
                         std::string_view separator) {
    std::string_view best;
    std::size_t best_distance = std::numeric_limits<std::size_t>::max();
    for (std::string_view candidate : valid) {
        const std::size_t d = edit_distance(word, candidate);
        if (d < best_distance) {
            best = candidate;
            best_distance = d;
        }
    }
    // The list always follows, so that every error line ends in "; valid: ...".
    if (best_distance <= std::max<std::size_t>(2, word.size() / 3))
        return "did you mean '" + std::string(best) + "'; valid: " + join(valid, separator);
    return "valid: " + join(valid, separator);
}

std::string parent_of(const std::string& key) {
    const std::size_t dot = key.rfind('.');
    return dot == std::string::npos ? "" : key.substr(0, dot);
}

std::string child_of(const std::string& key, std::string_view name) {
    return key.empty() ? std::string(name) : key + "." + std::string(name);
}

}  // namespace opendraw
