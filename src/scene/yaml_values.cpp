#include "scene/yaml_values.hpp"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <limits>

namespace opendraw {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

std::string format(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.12g", v);
    return buffer;
}

std::string describe(const YAML::Node& node) {
    switch (node.Type()) {
        case YAML::NodeType::Map: return "a map";
        case YAML::NodeType::Sequence: return "a sequence";
        case YAML::NodeType::Scalar: {
            std::string text = node.Scalar();
            if (text.size() > 40) text = text.substr(0, 37) + "...";
            return (node.Tag() == "!" ? "quoted string '" : "'") + text + "'";
        }
        default: return "an empty value";
    }
}

bool is_plain(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "?"; }

std::optional<double> to_double(const YAML::Node& node) {
    if (!is_plain(node)) return std::nullopt;
    std::string_view s = node.Scalar();
    double sign = 1.0;
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
        sign = s[0] == '-' ? -1.0 : 1.0;
        s.remove_prefix(1);
    }
    if (s == ".inf" || s == ".Inf" || s == ".INF") return sign * kInf;
    if (s == ".nan" || s == ".NaN" || s == ".NAN") return kNaN;
    // from_chars also reads "inf" and "nan", which YAML treats as strings.
    if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '.')) return std::nullopt;
    double v = 0.0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (end != s.data() + s.size() || error == std::errc::invalid_argument) return std::nullopt;
    if (error == std::errc::result_out_of_range) return kNaN;  // 1e999: reported as not finite
    return sign * v;
}

std::optional<long long> to_integer(const YAML::Node& node) {
    if (!is_plain(node)) return std::nullopt;
    std::string_view s = node.Scalar();
    if (s.size() > 1 && s[0] == '+' && std::isdigit(static_cast<unsigned char>(s[1]))) s.remove_prefix(1);
    long long v = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || error != std::errc{} || end != s.data() + s.size()) return std::nullopt;
    return v;
}

std::optional<std::size_t> to_index(std::string_view s) {
    std::size_t v = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || error != std::errc{} || end != s.data() + s.size()) return std::nullopt;
    return v;
}

}  // namespace opendraw
