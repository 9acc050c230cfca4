#include "scene/set_override.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include "scene/key_words.hpp"
#include "scene/yaml_values.hpp"

namespace opendraw {

void apply_set_override(YAML::Node root, const std::string& assignment, std::set<std::string>& written) {
    const std::size_t equals = assignment.find('=');
    const std::string example = "a dotted key and a value, e.g. machine.speed_m_per_min=1600";
    if (equals == std::string::npos) throw SetOverrideError(assignment, "expected KEY=VALUE; valid: " + example);
    const std::string key = assignment.substr(0, equals);

    std::vector<std::string> segments(1);
    for (char c : key) {
        if (c == '.') segments.emplace_back();
        else segments.back() += c;
    }
    if (std::any_of(segments.begin(), segments.end(), [](const std::string& s) { return s.empty(); }))
        throw SetOverrideError(key.empty() ? assignment : key, "empty key segment; valid: " + example);

    YAML::Node value;
    try {
        value = YAML::Load(assignment.substr(equals + 1));
    } catch (const YAML::Exception& e) {
        throw SetOverrideError(key, "YAML syntax error in the value: " + e.msg +
                                        "; valid: a YAML value such as 1600, false or linear");
    }

    // Node handles rebind with reset(); `=` would overwrite the node they point at.
    YAML::Node node = root;
    std::string path;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const std::string parent = path.empty() ? "(document)" : path;
        path = child_of(path, segments[i]);
        YAML::Node child;
        if (node.IsSequence()) {
            const std::optional<std::size_t> index = to_index(segments[i]);
            if (!index || *index >= node.size())
                throw SetOverrideError(path, "no such entry in " + parent + "; valid: " +
                                                 (node.size() == 0 ? "none, it is empty"
                                                                   : "indices 0.." + std::to_string(node.size() - 1)));
            child.reset(node[*index]);
        } else if (node.IsMap()) {
            child.reset(node[segments[i]]);
        } else {
            throw SetOverrideError(key, parent + " is a single value, not a section; valid: " + parent + "=VALUE");
        }

        if (i + 1 == segments.size()) {
            child = value;
            written.insert(path);
        } else if (!child.IsDefined() || child.IsNull()) {
            // Missing sections are created, missing list entries are not: an index must exist.
            if (to_index(segments[i + 1]))
                throw SetOverrideError(child_of(path, segments[i + 1]),
                                       "no such entry, " + path + " is empty; valid: indices of existing entries");
            if (!child.IsDefined()) written.insert(path);
            child = YAML::Node(YAML::NodeType::Map);
        }
        node.reset(child);
    }
}

}  // namespace opendraw
