// Scene loader. The handler tables in the read_* functions are the schema: each lists the valid
// keys of one map, so unknown-key messages and the parsing can never disagree.
#include "scene/loader.hpp"

#include "scene/enum_names.hpp"
#include "scene/input_file.hpp"
#include "scene/key_words.hpp"
#include "scene/movie_timing.hpp"
#include "scene/set_override.hpp"
#include "scene/yaml_values.hpp"
#include "scene/yaml_documents.hpp"

#include "model/model.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

namespace opendraw {

bool is_valid_name(const std::string& name) {
    return !name.empty() && name.size() <= kMaxNameLength && name != "." && name != ".." &&
           std::all_of(name.begin(), name.end(), [](char c) {
               return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                      c == '.' || c == '-';
           });
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Far beyond any useful resolution; catches typos such as 1600000 before they exhaust memory.
constexpr int kMaxNodes = 100000;
constexpr int kMaxExtrapolations = 10;

constexpr std::pair<std::string_view, Experiment> kExperiments[] = {
    {"open_draw", Experiment::open_draw}, {"buckling", Experiment::buckling}};
constexpr const auto& kIntegrators = kIntegratorNames;
std::string integrator_key(IntegratorKind kind) { return std::string(name_of(kIntegratorNames, kind)); }
constexpr std::pair<std::string_view, RampShape> kShapes[] = {
    {"step", RampShape::step}, {"linear", RampShape::linear}, {"exponential", RampShape::exponential}};
constexpr const auto& kTakeUps = kTakeUpNames;
enum class NoisyQuantity { grammage, youngs_modulus, roll1_adhesion };
constexpr std::pair<std::string_view, NoisyQuantity> kNoisyQuantities[] = {
    {"grammage", NoisyQuantity::grammage},
    {"youngs_modulus", NoisyQuantity::youngs_modulus},
    {"roll1_adhesion", NoisyQuantity::roll1_adhesion}};
constexpr int kMaxMembers = 100000;
constexpr std::pair<std::string_view, MovieFormat> kMovieFormats[] = {
    {"mp4", MovieFormat::mp4}, {"png", MovieFormat::png}, {"both", MovieFormat::both}};
constexpr const auto& kPanelQuantities = kPanelQuantityNames;
constexpr std::pair<std::string_view, ViewKind> kViews[] = {{"side", ViewKind::side}, {"3d", ViewKind::three_d}};
constexpr std::pair<std::string_view, std::string_view> kColormaps[] = {
    {"viridis", "viridis"}, {"magma", "magma"}, {"inferno", "inferno"}, {"plasma", "plasma"},
    {"viridis_r", "viridis_r"}, {"magma_r", "magma_r"}, {"inferno_r", "inferno_r"}, {"plasma_r", "plasma_r"}};
constexpr std::pair<std::string_view, std::string_view> kPresets[] = {
    {"ultrafast", "ultrafast"}, {"superfast", "superfast"}, {"veryfast", "veryfast"}, {"faster", "faster"},
    {"fast", "fast"}, {"medium", "medium"}, {"slow", "slow"}};
constexpr std::pair<std::string_view, int> kMsaa[] = {{"1", 1}, {"4", 4}};
constexpr std::pair<std::string_view, PerturbedQuantity> kQuantities[] = {
    {"youngs_modulus", PerturbedQuantity::youngs_modulus},
    {"grammage", PerturbedQuantity::grammage},
    {"viscosity", PerturbedQuantity::viscosity},
    {"adhesion_roll1", PerturbedQuantity::adhesion_roll1},
    {"draw", PerturbedQuantity::draw},
    {"machine_speed", PerturbedQuantity::machine_speed}};

// Where a value came from. Defaulted values have no line; --set values print "--set".
struct Where {
    enum Kind { defaults, file, set_option } kind = defaults;
    int line = 0;  // 1-based, for kind == file
};

// One value of the document with its full dotted key, e.g. "perturbations.0.factor".
struct Field {
    YAML::Node node;
    std::string key;
    Where where;
};

using Handler = std::function<void(const Field&)>;

// What the key reference (`opendraw keys`, docs/scene-keys.md) says about a key. The handlers
// that store a checked value fill in the type, unit, default and range themselves; a key read by
// its own code says them here. A default given here overrides the stored one (e.g. "auto").
struct Doc {
    std::string_view meaning;
    std::string_view type = {}, unit = {}, default_value = {}, valid = {};
};

// One valid key of a map, what to do with its value, and what it means.
struct Key {
    std::string_view name;
    Handler read;
    Doc doc = {};
};

// The range a number must lie in, with its unit, in the words the messages use.
struct Limits {
    double lo = -kInf;
    bool lo_closed = false;
    double hi = kInf;
    bool hi_closed = false;
    bool inf_ok = false;  // +.inf accepted, e.g. perfect adhesion or an endless duration
    std::string_view unit;

    bool accepts(double v) const {
        if (std::isnan(v)) return false;
        if (std::isinf(v)) return inf_ok && v > 0;
        return (lo_closed ? v >= lo : v > lo) && (hi_closed ? v <= hi : v < hi);
    }
    std::string range() const {
        if (lo == -kInf && hi == kInf) return "";
        if (hi == kInf) return (lo_closed ? ">= " : "> ") + format(lo);
        return (lo_closed ? "[" : "(") + format(lo) + ", " + format(hi) + (hi_closed ? "]" : ")");
    }
    // "a finite number > 0", "a finite number in (0, 1]", "a number > 0 or .inf"
    std::string requirement() const {
        std::string r = inf_ok ? "a number" : "a finite number";
        if (hi == kInf && lo != -kInf) r += " " + range();
        if (hi != kInf) r += " in " + range();
        if (inf_ok) r += " or .inf";
        return r;
    }
    // "> 0 m/min", "(0, 1]", "> 0 s or .inf", "any finite value in deg"
    std::string valid() const {
        std::string v = range().empty() ? "any finite value" + std::string(unit.empty() ? "" : " in ")
                                        : range() + (unit.empty() ? "" : " ");
        v += unit;
        if (inf_ok) v += " or .inf";
        return v;
    }
};

constexpr Limits above(double lo, std::string_view unit) { return {.lo = lo, .unit = unit}; }
constexpr Limits at_least(double lo, std::string_view unit) { return {.lo = lo, .lo_closed = true, .unit = unit}; }
constexpr Limits finite(std::string_view unit) { return {.unit = unit}; }
constexpr Limits above_up_to(double lo, double hi) { return {.lo = lo, .hi = hi, .hi_closed = true, .unit = ""}; }
constexpr Limits strictly_between(double lo, double hi) { return {.lo = lo, .hi = hi, .unit = ""}; }
constexpr Limits or_inf(Limits limits) {
    limits.inf_ok = true;
    return limits;
}

constexpr Limits kDuration = or_inf(above(0, "s"));
constexpr Limits kFactor = above(0, "(relative to nominal)");

std::string ramp_needed(double ramp_s) {
    return "must be > 0 for shape linear or exponential (got " + format(ramp_s) + " s); valid: > 0 s";
}

class Loader {
public:
    explicit Loader(std::string file) : file_(std::move(file)) {}
    Scene load(const std::vector<std::string>& overrides);
    // Every key the loader accepts, walked from the same key lists that read a scene.
    std::vector<KeyReference> reference();

private:
    [[noreturn]] void fail(const Where& where, const std::string& key, const std::string& text) const;
    Where locate(const std::string& key, const YAML::Mark& mark) const;
    Where where_of(const std::string& key) const;
    YAML::Node parse_file() const;

    void read_map(const Field& section, std::initializer_list<Key> keys);
    void read_list(const Field& list, const std::string& expected, const std::string& valid, const Handler& read_item);
    std::optional<double> try_number(const Field& f, const Limits& limits) const;
    double number(const Field& f, const Limits& limits) const;
    int integer(const Field& f, int lo, int hi, bool odd = false) const;
    template <class E, std::size_t N>
    E choice(const Field& f, const std::pair<std::string_view, E> (&options)[N]) const;

    // Handlers that store a checked value; the target's initialiser is its default.
    Handler store(double& target, Limits limits);
    Handler store(bool& target);
    Handler store(int& target, int lo, int hi, bool odd = false);
    template <class E, std::size_t N>
    Handler store(E& target, const std::pair<std::string_view, E> (&options)[N]);

    void read_scene(const Field& root);
    void read_geometry(const Field& section);
    void read_machine(const Field& section);
    void read_adhesion(const Field& section);
    void read_web(const Field& section);
    void read_forces(const Field& section);
    void read_air_gust(const Field& section);
    void read_numerics(const Field& section);
    void read_time(const Field& section);
    void read_ensemble(const Field& section);
    void read_verdict(const Field& section);
    void read_outputs(const Field& section);
    void read_movie(const Field& section);
    void read_render(const Field& section);
    void read_buckling(const Field& section);
    void read_perturbation(const Field& item);
    void read_caption(const Field& item);

    void check_name() const;
    void resolve_perturbation_values();
    void check_relations();

    // A perturbation `value:` becomes a factor only once the nominal draw / speed is final.
    struct PendingValue {
        std::size_t index;
        double value;
        Field field;
    };

    std::string file_;
    std::set<std::string> overridden_;    // keys written by --set, including sections it created
    std::map<std::string, Where> given_;  // every key and list entry present in the document
    std::vector<PendingValue> pending_values_;
    Scene scene_;
    // While reference() walks the keys: where each is noted, and the meaning of the current one.
    std::vector<KeyReference>* reference_ = nullptr;
    Doc doc_;
    void note(const Field& f, std::string type, std::string unit, std::string default_value, std::string valid) const {
        reference_->push_back({f.key, std::move(type), std::move(unit),
                               doc_.default_value.empty() ? std::move(default_value) : std::string(doc_.default_value),
                               std::move(valid), std::string(doc_.meaning)});
    }
};

void Loader::fail(const Where& where, const std::string& key, const std::string& text) const {
    std::string message = file_ + ":";
    if (where.kind == Where::file) message += std::to_string(where.line) + ":";
    if (where.kind == Where::set_option) message += "--set:";
    // A key the file does not set has no line: its default is what failed a cross-check.
    message += key + (where.kind == Where::defaults && key.find('.') != std::string::npos ? " (default)" : "") + ": " + text;
    // Keys and values may hold line breaks; the message must stay one line.
    std::replace_if(message.begin(), message.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    throw SceneError(message);
}

Where Loader::locate(const std::string& key, const YAML::Mark& mark) const {
    for (std::string k = key; !k.empty(); k = parent_of(k))
        if (overridden_.contains(k)) return {Where::set_option};
    if (mark.is_null()) return {};
    return {Where::file, mark.line + 1};
}

Where Loader::where_of(const std::string& key) const {
    const auto it = given_.find(key);
    return it == given_.end() ? Where{} : it->second;
}

YAML::Node Loader::parse_file() const {
    const std::string text = read_input_file(file_, "scene file", kMaxSceneFileBytes);

    YamlDocuments documents;
    try {
        documents = read_yaml_documents(text);
    } catch (const YAML::Exception& e) {
        if (e.mark.is_null()) throw SceneError(file_ + ": YAML syntax error: " + e.msg);
        throw SceneError(file_ + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                         ": YAML syntax error: " + e.msg);
    }
    if (documents.second)
        fail(locate("", *documents.second), "(document)", "a second YAML document; valid: one document per file");
    // An empty file (or only comments, or null) is more likely a mistake than a wish for every
    // default; `{}` says that explicitly.
    if (!documents.first || documents.first.IsNull())
        throw SceneError(file_ + ": empty scene (no keys); valid: a map of scene keys, or {} for every default");
    return documents.first;
}

void Loader::read_map(const Field& section, std::initializer_list<Key> keys) {
    if (reference_) {
        // Each key's handler on an empty value: the storing handlers note themselves, sections
        // recurse, and a key read by its own code (which fails on the empty value) is noted from
        // its Doc.
        for (const Key& k : keys) {
            const Field field{YAML::Node(), child_of(section.key, k.name), Where{}};
            doc_ = k.doc;
            const std::size_t before = reference_->size();
            try {
                k.read(field);
            } catch (const std::exception&) {
            }
            if (reference_->size() == before)
                reference_->push_back({field.key, std::string(k.doc.type), std::string(k.doc.unit),
                                       std::string(k.doc.default_value), std::string(k.doc.valid),
                                       std::string(k.doc.meaning)});
        }
        return;
    }
    std::vector<std::string_view> valid;
    for (const Key& k : keys) valid.push_back(k.name);
    if (section.node.IsNull()) return;  // e.g. "machine:" with all its keys commented out
    if (!section.node.IsMap())
        fail(section.where, section.key.empty() ? "(document)" : section.key,
             "must be a map (got " + describe(section.node) + "); valid: keys " + join(valid, ", "));

    std::set<std::string> seen;
    for (const auto& entry : section.node) {
        const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "?";
        const std::string key = child_of(section.key, name);
        const Where where = locate(key, entry.first.Mark());
        const auto handler = std::find_if(keys.begin(), keys.end(), [&](const Key& k) { return k.name == name; });
        if (handler == keys.end()) fail(where, key, "unknown key; " + did_you_mean(name, valid, ", "));
        if (!seen.insert(name).second) fail(where, key, "duplicate key; valid: each key once per section");
        given_[key] = where;
        handler->read(Field{entry.second, key, where});
    }
}

void Loader::read_list(const Field& list, const std::string& expected, const std::string& valid,
                       const Handler& read_item) {
    if (reference_ || list.node.IsNull()) return;
    if (!list.node.IsSequence())
        fail(list.where, list.key, "must be " + expected + " (got " + describe(list.node) + "); valid: " + valid);
    for (std::size_t i = 0; i < list.node.size(); ++i) {
        const YAML::Node item = list.node[i];
        const std::string key = child_of(list.key, std::to_string(i));
        const Where where = locate(key, item.Mark());
        given_[key] = where;
        read_item(Field{item, key, where});
    }
}

std::optional<double> Loader::try_number(const Field& f, const Limits& limits) const {
    const std::optional<double> v = to_double(f.node);
    if (!v || !limits.accepts(*v)) return std::nullopt;
    return v;
}

double Loader::number(const Field& f, const Limits& limits) const {
    const std::optional<double> v = try_number(f, limits);
    if (!v)
        fail(f.where, f.key,
             "must be " + limits.requirement() + " (got " + describe(f.node) + "); valid: " + limits.valid());
    return *v;
}

int Loader::integer(const Field& f, int lo, int hi, bool odd) const {
    const std::optional<long long> v = to_integer(f.node);
    if (!v || *v < lo || *v > hi || (odd && *v % 2 == 0)) {
        const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        fail(f.where, f.key,
             std::string("must be ") + (odd ? "an odd integer" : "an integer") + " in " + range + " (got " +
                 describe(f.node) + "); valid: " + (odd ? "odd integers in " : "integers in ") + range);
    }
    return static_cast<int>(*v);
}

template <class E, std::size_t N>
E Loader::choice(const Field& f, const std::pair<std::string_view, E> (&options)[N]) const {
    const std::vector<std::string_view> valid = names(options);
    if (!f.node.IsScalar())
        fail(f.where, f.key, "must be a name (got " + describe(f.node) + "); valid: " + join(valid, " | "));
    for (const auto& [name, value] : options)
        if (name == f.node.Scalar()) return value;
    fail(f.where, f.key, "unknown value '" + f.node.Scalar() + "'; " + did_you_mean(f.node.Scalar(), valid, " | "));
}

Handler Loader::store(double& target, Limits limits) {
    return [this, &target, limits](const Field& f) {
        if (reference_) return note(f, "number", std::string(limits.unit), std::isinf(target) ? ".inf" : format(target), limits.valid());
        target = number(f, limits);
    };
}

Handler Loader::store(bool& target) {
    return [this, &target](const Field& f) {
        if (reference_) return note(f, "bool", "", target ? "true" : "false", "true | false");
        const std::string s = f.node.IsScalar() ? f.node.Scalar() : "";
        // YAML 1.2 booleans only: "yes"/"on" are strings there, and a silent guess would hide a typo.
        if (is_plain(f.node) && (s == "true" || s == "True" || s == "TRUE")) target = true;
        else if (is_plain(f.node) && (s == "false" || s == "False" || s == "FALSE")) target = false;
        else fail(f.where, f.key, "must be a boolean (got " + describe(f.node) + "); valid: true | false");
    };
}

Handler Loader::store(int& target, int lo, int hi, bool odd) {
    return [this, &target, lo, hi, odd](const Field& f) {
        if (reference_)
            return note(f, "integer", "", std::to_string(target),
                        "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + (odd ? ", odd" : ""));
        target = integer(f, lo, hi, odd);
    };
}

template <class E, std::size_t N>
Handler Loader::store(E& target, const std::pair<std::string_view, E> (&options)[N]) {
    return [this, &target, &options](const Field& f) {
        if (reference_) {
            std::string current;
            for (const auto& [name, value] : options)
                if (value == target && current.empty()) current = name;
            return note(f, "choice", "", current, join(names(options), " | "));
        }
        target = choice(f, options);
    };
}

void Loader::read_scene(const Field& root) {
    read_map(root, {
        {"name",
         [&](const Field& f) {
             if (!f.node.IsScalar())
                 fail(f.where, f.key,
                      "must be a name (got " + describe(f.node) + "); valid: " + std::string(kNameRule));
             scene_.name = f.node.Scalar();
         }, {"output folder name (renders/<name>/)", "text", "", "the file stem", "1-100 characters of [A-Za-z0-9_.-], not . or .."}},
        {"experiment", store(scene_.experiment, kExperiments), {"open_draw (the draw) or buckling (the Appendix experiment)"}},
        {"calibration",
         [&](const Field& f) {
             if (!f.node.IsScalar() || f.node.Scalar().empty())
                 fail(f.where, f.key, "must be a short text (got " + describe(f.node) + "); valid: e.g. 'E* = 25,500 N m/kg'");
             scene_.calibration = f.node.Scalar();
         }, {"the material calibration the scene uses, named in plot captions", "text", "", "none", "a short text"}},
        {"geometry", [&](const Field& f) { read_geometry(f); }},
        {"machine", [&](const Field& f) { read_machine(f); }},
        {"adhesion", [&](const Field& f) { read_adhesion(f); }},
        {"boundary", [&](const Field& f) { read_map(f, {{"take_up", store(scene_.boundary.take_up, kTakeUps), {"P15\'s take-up rule: any_node (the first free node inside roll 2 attaches, those downstream are dropped) or last_node (only the last free node attaches)"}}}); }},
        {"web", [&](const Field& f) { read_web(f); }},
        {"forces", [&](const Field& f) { read_forces(f); }},
        {"numerics", [&](const Field& f) { read_numerics(f); }},
        {"time", [&](const Field& f) { read_time(f); }},
        {"outputs", [&](const Field& f) { read_outputs(f); }},
        {"render", [&](const Field& f) { read_render(f); }},
        {"buckling", [&](const Field& f) { read_buckling(f); }},
        {"ensemble", [&](const Field& f) { read_ensemble(f); }},
        {"verdict", [&](const Field& f) { read_verdict(f); }},
        {"perturbations",
         [&](const Field& f) {
             if (reference_) return read_perturbation(Field{YAML::Node(), child_of(f.key, "N"), Where{}});
             read_list(f, "a sequence of perturbations",
                       "a sequence of maps with keys quantity, duration_s, factor, ...",
                       [&](const Field& item) { read_perturbation(item); });
         }, {"a list of perturbations (the keys below, per entry)", "list", "", "[]", "a sequence of maps"}},
    });
}

void Loader::read_geometry(const Field& section) {
    Geometry& g = scene_.geometry;
    read_map(section, {
        {"center_distance_m", store(g.center_distance_m, above(0, "m")), {"L, the distance between the roll centres"}},
        {"roll1_radius_m", store(g.roll1_radius_m, above(0, "m")), {"r1, the radius of roll 1 (the web releases from it)"}},
        {"roll2_radius_m", store(g.roll2_radius_m, above(0, "m")), {"r2, the radius of roll 2 (it takes the web up)"}},
        {"machine_angle_deg",
         [&](const Field& f) { g.machine_angle_rad = number(f, finite("deg")) * std::numbers::pi / 180.0; }, {"theta of Eq. 14: the line of centres against the horizontal (gravity)", "number", "deg", "0", "any finite value in deg"}},
    });
}

void Loader::read_machine(const Field& section) {
    Machine& m = scene_.machine;
    read_map(section, {
        {"speed_m_per_min", [&](const Field& f) { m.speed_m_per_s = number(f, above(0, "m/min")) / 60.0; }, {"v2, the surface speed of roll 2 (converted to m/s)", "number", "m/min", "1400", "> 0 m/min"}},
        {"draw", store(m.draw, above(-1, "")), {"(v2 - v1) / v1: how much faster roll 2 runs than roll 1"}},
    });
}

void Loader::read_adhesion(const Field& section) {
    Adhesion& a = scene_.adhesion;
    // J/m^2 and N/m are the same unit: no conversion.
    read_map(section, {
        {"roll1_J_per_m2", store(a.roll1_N_per_m, or_inf(above(0, "J/m^2"))), {"W_a\', the adhesion of roll 1 per area (J/m^2 = N/m); .inf never releases"}},
        {"roll2_J_per_m2", store(a.roll2_N_per_m, or_inf(above(0, "J/m^2"))), {"the adhesion of roll 2; .inf never releases (the paper\'s case)"}},
    });
}

void Loader::read_web(const Field& section) {
    WebMaterial& w = scene_.web;
    read_map(section, {
        {"density_kg_per_m3", store(w.density_kg_per_m3, above(0, "kg/m^3")), {"rho, the density of the wet web"}},
        {"thickness_m", store(w.thickness_m, above(0, "m")), {"T, the web thickness"}},
        {"width_m", store(w.width_m, above(0, "m")), {"W, the web width"}},
        {"youngs_modulus_Pa", store(w.youngs_modulus_Pa, above(0, "Pa")), {"E, Young\'s modulus of the wet web"}},
        {"viscosity_m2_per_s", store(w.viscosity_m2_per_s, above(0, "m^2/s")), {"nu, the kinematic viscosity of the Kelvin-Voigt damping (Eq. 7)"}},
        {"break_strain", store(w.break_strain, above(0, "")), {"the strain at which the web breaks (eps_max above it is a break)"}},
    });
}

void Loader::read_forces(const Field& section) {
    Forces& f = scene_.forces;
    read_map(section, {
        {"bending", store(f.bending), {"elastic bending moments (P8)"}},
        {"viscous_bending", store(f.viscous_bending), {"viscous bending moments (P9)"}},
        {"gravity", store(f.gravity), {"gravity on the free nodes"}},
        {"air_friction", store(f.air_friction), {"air friction on the free nodes (Eq. 12)"}},
        {"contact", store(f.contact), {"the rolls\' contact force on free nodes near them (Eq. 13)"}},
        {"gravity_m_per_s2", store(f.gravity_m_per_s2, at_least(0, "m/s^2")), {"g"}},
        {"air_viscosity_Pa_s", store(f.air_viscosity_Pa_s, at_least(0, "Pa s")), {"eta, the air\'s dynamic viscosity (Eq. 12)"}},
        {"contact_radius_factor", store(f.contact_radius_factor, above_up_to(0, 1)), {"the 0.99 of P13: where the contact force starts, as a fraction of the radius"}},
        {"air_gust", [&](const Field& gust) { read_air_gust(gust); }},
    });
}

void Loader::read_air_gust(const Field& section) {
    AirGust& g = scene_.forces.air_gust;
    read_map(section, {
        {"speed_m_per_s", store(g.speed_m_per_s, at_least(0, "m/s")), {"the gust\'s air speed (Eq. 16); 0 switches it off"}},
        {"direction_deg", store(g.direction_deg, finite("deg")), {"the direction the gust blows to, from the x axis"}},
        {"frequency_Hz", store(g.frequency_Hz, at_least(0, "Hz")), {"its oscillation frequency; 0 is steady"}},
        {"drag_coefficient", store(g.drag_coefficient, at_least(0, "")), {"the drag coefficient of Eq. 16"}},
        {"air_density_kg_per_m3", store(g.air_density_kg_per_m3, above(0, "kg/m^3")), {"the air density of Eq. 16"}},
        {"shape", store(g.shape, kShapes), {"how the gust switches on: step, linear or exponential ramp"}},
        {"start_s", store(g.start_s, at_least(0, "s")), {"when the gust starts"}},
        {"duration_s", store(g.duration_s, kDuration), {"how long it blows (.inf: to the end)"}},
        {"ramp_s", store(g.ramp_s, at_least(0, "s")), {"the ramp time of a linear or exponential shape"}},
    });
}

void Loader::read_numerics(const Field& section) {
    Numerics& n = scene_.numerics;
    read_map(section, {
        {"nodes", store(n.nodes, 3, kMaxNodes), {"N, the number of nodes at t = 0 (the free web plus the two on the rolls)"}},
        {"integrator", store(n.integrator, kIntegrators), {"seulex, rodas, gbs, dop853, rkc or richardson_euler (the paper\'s scheme): docs/integrators.md"}},
        {"macro_step_s",
         [&](const Field& f) {
             const Limits limits = above(0, "s");
             if (f.node.IsScalar() && f.node.Scalar() == "auto") {
                 n.macro_step_s = 0.0;  // 0 asks the integrator to derive the step from the stability bound
             } else if (const std::optional<double> v = try_number(f, limits)) {
                 n.macro_step_s = *v;
             } else {
                 fail(f.where, f.key, "must be auto or " + limits.requirement() + " (got " + describe(f.node) +
                                          "); valid: auto or " + limits.valid());
             }
         }, {"the paper\'s fixed step (richardson_euler only); auto derives it from the stability limit", "number or auto", "s", "auto", "auto or > 0 s"}},
        {"step_safety", store(n.step_safety, above_up_to(0, 1)), {"the fraction of the stability limit that auto uses (richardson_euler only)"}},
        {"extrapolations", store(n.extrapolations, 0, kMaxExtrapolations), {"m, the Richardson extrapolations per step (richardson_euler only)"}},
        {"rtol", store(n.rtol, strictly_between(0, 1)), {"the adaptive integrators\' relative tolerance: positions to rtol a0, velocities to rtol v2"}},
        {"stages", store(n.stages, 2, 12), {"tableau lines k_max of gbs or seulex (both choose their order)", "", "", "auto (10 seulex, 4 gbs)"}},
    });
}

void Loader::read_time(const Field& section) {
    TimeControl& t = scene_.time;
    read_map(section, {
        {"end_s", store(t.end_s, above(0, "s")), {"the run length"}},
        {"sample_interval_s", store(t.sample_interval_s, above(0, "s")), {"the spacing of timeseries.csv rows (at most 1e6 rows per run)"}},
        {"stop_at_break", store(t.stop_at_break), {"stop when eps_max crosses the break strain; false runs on, as the paper\'s curves do"}},
    });
}

void Loader::read_ensemble(const Field& section) {
    Ensemble& e = scene_.ensemble;
    read_map(section, {
        {"members", store(e.members, 1, kMaxMembers), {"K, the members of each case; 1 is a single run"}},
        {"seed",
         [&](const Field& f) {
             const std::optional<long long> v = to_integer(f.node);
             if (!v)
                 fail(f.where, f.key, "must be an integer (got " + describe(f.node) + "); valid: integers, e.g. 1");
             e.seed = *v;
         }, {"the ensemble\'s seed: every member\'s own seed derives from it and the member index", "integer", "", "1", "any integer"}},
        {"initial_jitter", store(e.initial_jitter, {.lo = 0, .lo_closed = true, .hi = 1e-3, .hi_closed = true, .unit = ""}), {"a relative jitter of the initial positions: a sensitivity probe, not physics (P21)"}},
        {"member", store(e.member, 0, kMaxMembers - 1), {"run this member alone, byte for byte as in the ensemble; -1 runs them all", "", "", "-1 (all)"}},
        {"stop_at_verdict", store(e.stop_at_verdict), {"stop a member once its verdict is settled (docs/ensembles.md)"}},
        {"formation",
         [&](const Field& f) {
             FormationNoise& n = e.formation;
             read_map(f, {
                 {"cv", store(n.cv, {.lo = 0, .lo_closed = true, .hi = 0.5, .hi_closed = true, .unit = ""}), {"the coefficient of variation of the formation noise (P20)"}},
                 {"correlation_length_m", store(n.correlation_length_m, above(0, "m")), {"its correlation length along the machine direction"}},
                 {"quantities",
                  [&](const Field& list) {
                      n.grammage = n.youngs_modulus = n.roll1_adhesion = false;
                      read_list(list, "a list of quantities", "a list of grammage, youngs_modulus, roll1_adhesion",
                                [&](const Field& item) {
                                    switch (choice(item, kNoisyQuantities)) {
                                        case NoisyQuantity::grammage: n.grammage = true; break;
                                        case NoisyQuantity::youngs_modulus: n.youngs_modulus = true; break;
                                        case NoisyQuantity::roll1_adhesion: n.roll1_adhesion = true; break;
                                    }
                                });
                  }, {"which properties of the entering web are noisy", "list", "", "[grammage, youngs_modulus, roll1_adhesion]", "a list of grammage, youngs_modulus, roll1_adhesion"}},
             });
         }},
    });
}

void Loader::read_verdict(const Field& section) {
    VerdictRules& v = scene_.verdict;
    read_map(section, {
        {"startup_s", store(v.startup_s, at_least(0, "s")), {"the start-up window left out of the break and runaway tests"}},
        {"runaway_phi1_deg", store(v.runaway_phi1_deg, {.lo = -180, .hi = 90, .unit = "deg"}), {"a runaway: phi1 below this after the inputs\' last change"}},
        {"runaway_web_length_m", store(v.runaway_web_length_m, above(0, "m")), {"a runaway: the free web longer than this after the inputs\' last change"}},
        {"settle_window_s", store(v.settle_window_s, above(0, "s")), {"the window whose first and last fifths must agree for a steady verdict"}},
        {"steady_web_length_max_m", store(v.steady_web_length_max_m, or_inf(above(0, "m"))), {"a steady verdict also needs the window's mean free web shorter than this"}},
    });
}

void Loader::read_movie(const Field& section) {
    MovieOutput& m = scene_.outputs.movie;
    m.enabled = true;  // asking for a movie section means wanting the movie, unless enabled: false
    read_map(section, {
        {"enabled", store(m.enabled), {"make the movie: a movie section means yes unless enabled: false", "", "", "false (true in a movie section)"}},
        {"format", store(m.format, kMovieFormats), {"mp4, png (a frame sequence) or both"}},
        {"fps", store(m.fps, 1, 240), {"frames per second of video"}},
        {"sim_seconds_per_video_second", store(m.sim_seconds_per_video_second, above(0, "s")), {"simulated seconds per second of video (0.005: 200x slow motion); at most 1e5 frames"}},
        {"start_s", store(m.start_s, at_least(0, "s")), {"the simulated time of the first frame"}},
        {"width", store(m.width, 16, 3840), {"frame width in pixels (even)"}},
        {"height", store(m.height, 16, 2160), {"frame height in pixels (even)"}},
        {"preset", [&](const Field& f) { m.preset = std::string(choice(f, kPresets)); }, {"the x264 speed preset", "choice", "", "veryfast", "ultrafast | superfast | veryfast | faster | fast | medium | slow"}},
        {"crf", store(m.crf, 0, 51), {"x264 quality: lower is better, 0 lossless"}},
        {"slow_down",
         [&](const Field& f) {
             SlowDown& sd = m.slow_down;
             read_map(f, {
                 {"at_s",
                  [&](const Field& list) {
                      read_list(list, "a sequence of times", "a sequence of times in s, e.g. [5.0, 8.0]",
                                [&](const Field& item) { sd.at_s.push_back(number(item, at_least(0, "s"))); });
                  }, {"the instants the movie slows down around", "list", "s", "[]", "times >= 0 s"}},
                 {"at_perturbations", store(sd.at_perturbations), {"also slow down around each perturbation's start and end"}},
                 {"at_break", store(sd.at_break), {"also slow down around the first break (the run is simulated once without pictures to find it)"}},
                 {"sim_seconds_per_video_second", store(sd.sim_seconds_per_video_second, above(0, "s")), {"the rate at the instants (below the movie's own)", "number", "s", "0 (no slow-down)", "(0, outputs.movie.sim_seconds_per_video_second) s"}},
                 {"width_s", store(sd.width_s, above(0, "s")), {"how far either side of an instant the movie is slowed (the rate's Gaussian width)"}},
             });
         }, {"a time-lapse that slows down around instants (the keys below)", "map", "", "{}", "at_s, at_perturbations, at_break, sim_seconds_per_video_second, width_s"}},
        {"layout",
         [&](const Field& f) {
             read_map(f, {
                 {"panels",
                  [&](const Field& list) {
                      read_list(list, "a sequence of timeseries columns",
                                "a sequence of " + join(names(kPanelQuantities), ", "),
                                [&](const Field& item) { m.layout.panels.push_back(choice(item, kPanelQuantities)); });
                  }, {"timeseries columns plotted beside the view, top to bottom, with a moving cursor", "list", "", "[] (the view alone)", "eps_T, eps_max, phi1_deg, takeoff_deg, web_length_m, nodes; at most 4"}},
                 {"panel_width_px", store(m.layout.panel_width_px, 160, 3680), {"the plot column's width in pixels (the view gets the rest)"}},
             });
         }, {"the view beside plot panels (the keys below)", "map", "", "{}", "panels, panel_width_px"}},
        {"captions",
         [&](const Field& f) {
             if (reference_) return read_caption(Field{YAML::Node(), child_of(f.key, "N"), Where{}});
             read_list(f, "a sequence of captions", "a sequence of maps {from_s, to_s, text}",
                       [&](const Field& item) { read_caption(item); });
         }, {"timed captions over the frames (the keys below, per entry)", "list", "", "[]", "a sequence of maps"}},
    });
}

void Loader::read_caption(const Field& item) {
    Caption c;
    read_map(item, {
        {"from_s", store(c.from_s, at_least(0, "s")), {"the simulated time the caption appears", "number", "s", "required", ">= 0 s"}},
        {"to_s", store(c.to_s, above(0, "s")), {"the simulated time it goes (shown while from_s <= t < to_s)", "number", "s", "required", "> from_s"}},
        {"text",
         [&](const Field& f) {
             const std::string valid = "one line of 1-" + std::to_string(kMaxCaptionChars) + " characters";
             if (!f.node.IsScalar() || f.node.Scalar().empty())
                 fail(f.where, f.key, "must be text (got " + describe(f.node) + "); valid: " + valid);
             const std::string& text = f.node.Scalar();
             if (text.size() > kMaxCaptionChars || text.find_first_of("\n\r") != std::string::npos)
                 fail(f.where, f.key, "is " + std::to_string(text.size()) + " characters" +
                                          (text.find_first_of("\n\r") != std::string::npos ? " with a line break" : "") +
                                          "; valid: " + valid + " (long text wraps by itself)");
             c.text = text;
         }, {"what the caption says", "text", "", "required", "1-200 characters, one line"}},
    });
    if (reference_) return;
    const auto has = [&](std::string_view name) { return given_.contains(child_of(item.key, name)); };
    for (const char* k : {"from_s", "to_s", "text"})
        if (!has(k)) fail(item.where, child_of(item.key, k), "missing; valid: every caption has from_s, to_s and text");
    if (scene_.outputs.movie.captions.size() >= kMaxCaptions)
        fail(item.where, item.key, "more than " + std::to_string(kMaxCaptions) + " captions; valid: at most " +
                                       std::to_string(kMaxCaptions));
    if (c.to_s <= c.from_s)
        fail(where_of(child_of(item.key, "to_s")), child_of(item.key, "to_s"),
             "must be later than from_s = " + format(c.from_s) + " s (got " + format(c.to_s) + " s); valid: > " +
                 format(c.from_s) + " s");
    scene_.outputs.movie.captions.push_back(c);
}

void Loader::read_render(const Field& section) {
    RenderOptions& r = scene_.render;
    read_map(section, {
        {"view", store(r.view, kViews), {"side (the machine\'s side view) or 3d (a section of the width in perspective, the rolls see-through)"}},
        {"colormap", [&](const Field& f) { r.colormap = std::string(choice(f, kColormaps)); }, {"the strain colour scale", "choice", "", "viridis", "viridis | magma | inferno | plasma, each also with _r"}},
        {"strain_min", store(r.strain_min, finite("")), {"the strain at the bottom of the colour scale"}},
        {"strain_max", store(r.strain_max, finite("")), {"the strain at the top of the colour scale", "", "", "the break strain"}},
        {"thickness_exaggeration", store(r.thickness_exaggeration, above(0, "")), {"how much thicker the web is drawn than T"}},
        {"node_dots", store(r.node_dots), {"draw the nodes"}},
        {"inset_plot", store(r.inset_plot), {"draw the inset plot of eps_T(t)"}},
        {"labels", store(r.labels), {"draw the HUD text and labels"}},
        {"release_marker", store(r.release_marker), {"mark the release point and the phi1 arc"}},
        {"msaa_samples", [&](const Field& f) {
             if (!f.node.IsScalar() || (f.node.Scalar() != "1" && f.node.Scalar() != "4"))
                 fail(f.where, f.key, "must be 1 or 4 (got " + describe(f.node) + "); valid: 1 | 4");
             r.msaa_samples = f.node.Scalar() == "1" ? 1 : 4;
         }, {"multisample antialiasing samples", "choice", "", "4", "1 | 4"}},
        {"zoom_box_m",
         [&](const Field& list) {
             std::vector<double> v;
             read_list(list, "[x0, y0, x1, y1]", "[x0, y0, x1, y1] in m with x0 < x1 and y0 < y1",
                       [&](const Field& item) { v.push_back(number(item, finite("m"))); });
             if (v.size() != 4 || !(v[0] < v[2]) || !(v[1] < v[3]))
                 fail(list.where, list.key, "must be [x0, y0, x1, y1]; valid: four numbers in m with x0 < x1 and y0 < y1");
             r.has_zoom_box = true;
             std::copy(v.begin(), v.end(), r.zoom_box_m);
         }, {"show this box instead of the automatic framing", "list", "m", "automatic", "[x0, y0, x1, y1] with x0 < x1, y0 < y1"}},
        {"zoom_inset_m", store(r.zoom_inset_m, at_least(0, "m")), {"side view: a picture in picture this wide around the release point (0: none)"}},
        {"force_arrows", store(r.force_arrows), {"side view: node 0's normal force against its adhesion limit W_a'W (P14), as arrows to one scale, and a gauge filling to the release"}},
        {"velocity_arrows", store(r.velocity_arrows), {"side view: arrows of the free nodes' speed above roll 1's surface speed, to one scale"}},
    });
}

void Loader::read_outputs(const Field& section) {
    read_map(section, {
        {"movie", [&](const Field& f) { read_movie(f); }},
        {"snapshots",
         [&](const Field& list) {
             read_list(list, "a sequence of times", "a sequence of times in [0, time.end_s] s, e.g. [0.1, 0.5]",
                       [&](const Field& item) {
                           scene_.outputs.snapshot_times_s.push_back(number(item, at_least(0, "s")));
                       });
         }, {"simulated times of snapshot PNGs", "list", "s", "[]", "times in [0, time.end_s] s, at most 1000"}},
        {"snapshot_width", store(scene_.outputs.snapshot_width, 16, 3840), {"snapshot width in pixels (even)"}},
        {"checkpoint_every_s", store(scene_.outputs.checkpoint_every_s, at_least(0, "s")),
         {"wall-clock seconds between a run's checkpoints (0: only when signalled)"}},
        {"snapshot_height", store(scene_.outputs.snapshot_height, 16, 2160), {"snapshot height in pixels (even)"}},
        {"profiles_at_s",
         [&](const Field& list) {
             read_list(list, "a sequence of times", "a sequence of times in [0, time.end_s] s, e.g. [0.1, 0.5]",
                       [&](const Field& item) {
                           scene_.outputs.profile_times_s.push_back(number(item, at_least(0, "s")));
                       });
         }, {"simulated times of the profile CSVs along the web", "list", "s", "[]", "times in [0, time.end_s] s, at most 10000"}},
    });
}

void Loader::read_buckling(const Field& section) {
    Buckling& b = scene_.buckling;
    read_map(section, {
        {"compression", store(b.compression, strictly_between(0, 1)), {"the beam\'s end-to-end compression (P19)"}},
        {"nodes", store(b.nodes, 3, kMaxNodes, /*odd=*/true), {"the beam\'s nodes (odd: the buckle is read at the centre node)"}},  // odd: the buckle is read at a centre node
        {"length_m", store(b.length_m, above(0, "m")), {"the beam\'s length"}},
        {"residual_N", store(b.residual_N, above(0, "N")), {"the Newton solve\'s force residual to reach"}},
    });
}

void Loader::read_perturbation(const Field& item) {
    Perturbation p;
    std::optional<Field> value;  // its range depends on the quantity, which may come later in the map
    read_map(item, {
        {"quantity", store(p.quantity, kQuantities), {"what changes: youngs_modulus, grammage, viscosity, adhesion_roll1 (of the entering web), draw or machine_speed", "", "", "required"}},
        {"shape", store(p.shape, kShapes), {"step, or a linear or exponential ramp on and off"}},
        {"start_s", store(p.start_s, at_least(0, "s")), {"when the change starts"}},
        {"duration_s", store(p.duration_s, kDuration), {"how long it lasts, from its start to the start of its ramp back (.inf: to the end)", "number", "s", "required", "> 0 s or .inf"}},
        {"ramp_s", store(p.ramp_s, at_least(0, "s")), {"the ramp time of a linear or exponential shape"}},
        {"factor", store(p.factor, kFactor), {"the changed value relative to nominal (one of factor and value)", "number", "", "required (or value)", "> 0"}},
        {"value", [&](const Field& f) { value = f; }, {"the changed value itself, for draw and machine_speed (one of factor and value)", "number", "draw, or m/min", "required (or factor)", "> -1 for draw, > 0 m/min"}},
    });
    const auto has = [&](std::string_view name) { return given_.contains(child_of(item.key, name)); };

    // The defaults of quantity (E) and duration (0) are placeholders, not a meaningful perturbation.
    if (!has("quantity"))
        fail(item.where, child_of(item.key, "quantity"), "missing; valid: " + join(names(kQuantities), " | "));
    if (!has("duration_s")) fail(item.where, child_of(item.key, "duration_s"), "missing; valid: " + kDuration.valid());
    if (has("factor") == has("value"))
        fail(item.where, item.key,
             std::string(has("value") ? "has both factor and value" : "needs a factor or a value") +
                 "; valid: exactly one of factor (> 0, relative to nominal) or value (draw and machine_speed only)");
    if (p.shape != RampShape::step && p.ramp_s <= 0.0)
        fail(has("ramp_s") ? where_of(child_of(item.key, "ramp_s")) : item.where, child_of(item.key, "ramp_s"),
             ramp_needed(p.ramp_s));

    if (value) {
        double v = 0.0;
        if (p.quantity == PerturbedQuantity::draw) v = number(*value, above(-1, "(absolute draw)"));
        else if (p.quantity == PerturbedQuantity::machine_speed) v = number(*value, above(0, "m/min"));
        else fail(value->where, value->key,
                  "value is only for draw and machine_speed; valid: factor > 0 (relative to nominal)");
        pending_values_.push_back({scene_.perturbations.size(), v, *value});
    }
    scene_.perturbations.push_back(p);
}

void Loader::check_name() const {
    const std::string& name = scene_.name;
    if (is_valid_name(name)) return;
    const bool from_file_name = !given_.contains("name");
    fail(where_of("name"), "name",
         "'" + name + "' is not a valid output folder name" +
             (from_file_name ? " (taken from the file name; set name: in the scene)" : "") +
             "; valid: " + std::string(kNameRule));
}

void Loader::resolve_perturbation_values() {
    for (const PendingValue& pending : pending_values_) {
        Perturbation& p = scene_.perturbations[pending.index];
        if (p.quantity == PerturbedQuantity::machine_speed) {
            p.factor = pending.value / 60.0 / scene_.machine.speed_m_per_s;
            continue;
        }
        if (scene_.machine.draw == 0.0)
            fail(pending.field.where, pending.field.key,
                 "an absolute draw cannot be a factor of the nominal machine.draw = 0; valid: factor > 0, or a "
                 "nonzero machine.draw");
        p.factor = pending.value / scene_.machine.draw;
    }
}

// Checks between keys, once every value (file, --set or default) is final.
void Loader::check_relations() {
    const Geometry& g = scene_.geometry;
    const double radii = g.roll1_radius_m + g.roll2_radius_m;
    if (!(g.center_distance_m > radii))
        fail(where_of("geometry.center_distance_m"), "geometry.center_distance_m",
             "L must exceed r1 + r2 = " + format(radii) + " m (got " + format(g.center_distance_m) +
                 " m); valid: > " + format(radii) + " m");

    const TimeControl& t = scene_.time;
    if (t.sample_interval_s > t.end_s)
        fail(where_of("time.sample_interval_s"), "time.sample_interval_s",
             "must not exceed time.end_s = " + format(t.end_s) + " s (got " + format(t.sample_interval_s) +
                 " s); valid: (0, " + format(t.end_s) + "] s");
    // Work and disk bounded by the scene: a tiny positive interval would write for ever.
    if (t.end_s / t.sample_interval_s > static_cast<double>(kMaxSampleRows))
        fail(where_of("time.sample_interval_s"), "time.sample_interval_s",
             "gives " + format(std::floor(t.end_s / t.sample_interval_s) + 1) + " rows of timeseries.csv over " +
                 format(t.end_s) + " s, more than the limit of " + std::to_string(kMaxSampleRows) +
                 " rows per run (got " + format(t.sample_interval_s) + " s); valid: >= " +
                 format(t.end_s / static_cast<double>(kMaxSampleRows)) + " s");

    // Output instants within the run, in order (consumers step through them; the order in the
    // file carries no meaning).
    for (auto [times, list_key] : {std::pair<std::vector<double>*, const char*>{&scene_.outputs.profile_times_s, "outputs.profiles_at_s"},
                                   {&scene_.outputs.snapshot_times_s, "outputs.snapshots"}}) {
        for (std::size_t i = 0; i < times->size(); ++i) {
            const std::string key = std::string(list_key) + "." + std::to_string(i);
            if ((*times)[i] > t.end_s)
                fail(where_of(key), key,
                     "must not exceed time.end_s = " + format(t.end_s) + " s (got " + format((*times)[i]) +
                         " s); valid: [0, " + format(t.end_s) + "] s");
        }
        std::sort(times->begin(), times->end());
        times->erase(std::unique(times->begin(), times->end()), times->end());
        const std::size_t limit = times == &scene_.outputs.snapshot_times_s ? kMaxSnapshots : kMaxProfiles;
        if (times->size() > limit)
            fail(where_of(list_key), list_key,
                 std::to_string(times->size()) + " instants, more than the limit of " + std::to_string(limit) +
                     "; valid: at most " + std::to_string(limit) + " distinct instants (a movie shows a stretch of time)");
    }

    // yuv420p halves the chroma planes: H.264 frames need even sizes (PNG output keeps the rule
    // so that one scene can switch formats).
    const Outputs& o = scene_.outputs;
    for (const auto& [key, value] : {std::pair<std::string, int>{"outputs.movie.width", o.movie.width},
                                     {"outputs.movie.height", o.movie.height},
                                     {"outputs.snapshot_width", o.snapshot_width},
                                     {"outputs.snapshot_height", o.snapshot_height}})
        if (value % 2 != 0)
            fail(where_of(key), key, "must be even (got " + std::to_string(value) + "); valid: even integers");
    if (o.movie.enabled && o.movie.start_s > t.end_s)
        fail(where_of("outputs.movie.start_s"), "outputs.movie.start_s",
             "must not exceed time.end_s = " + format(t.end_s) + " s; valid: [0, " + format(t.end_s) + "] s");
    if (o.movie.enabled) {
        const double frames = (t.end_s - o.movie.start_s) / o.movie.sim_seconds_per_video_second * o.movie.fps;
        if (frames > static_cast<double>(kMaxMovieFrames))
            fail(where_of("outputs.movie.sim_seconds_per_video_second"), "outputs.movie.sim_seconds_per_video_second",
                 "gives " + format(std::floor(frames) + 1) + " frames, more than the limit of " +
                     std::to_string(kMaxMovieFrames) + " frames per movie (got " +
                     format(o.movie.sim_seconds_per_video_second) + " s); valid: >= " +
                     format((t.end_s - o.movie.start_s) * o.movie.fps / static_cast<double>(kMaxMovieFrames)) +
                     " s, or a later outputs.movie.start_s");
        const SlowDown& sd = o.movie.slow_down;
        if (sd.sim_seconds_per_video_second > 0 && !sd.active())
            fail(where_of("outputs.movie.slow_down.sim_seconds_per_video_second"), "outputs.movie.slow_down",
                 "slows down nowhere; valid: a sim_seconds_per_video_second > 0 with at_s, at_perturbations: true or at_break: true");
        if (sd.active()) {
            if (!(sd.sim_seconds_per_video_second < o.movie.sim_seconds_per_video_second))
                fail(where_of("outputs.movie.slow_down.sim_seconds_per_video_second"),
                     "outputs.movie.slow_down.sim_seconds_per_video_second",
                     "must be slower than the movie's rate, " + format(o.movie.sim_seconds_per_video_second) +
                         " s per second of video (got " + format(sd.sim_seconds_per_video_second) + "); valid: (0, " +
                         format(o.movie.sim_seconds_per_video_second) + ") s");
            const long n = static_cast<long>(movie_frame_times(scene_, kMaxMovieFrames).size());
            if (n > kMaxMovieFrames)
                fail(where_of("outputs.movie.slow_down.sim_seconds_per_video_second"),
                     "outputs.movie.slow_down.sim_seconds_per_video_second",
                     "gives more than the limit of " + std::to_string(kMaxMovieFrames) +
                         " frames per movie; valid: a faster slow-down rate, a narrower width_s or fewer instants");
            // The instants the scene lists are windows of their own: two closer than 2 width_s
            // would merge into one slow stretch that neither names (the perturbations' and the
            // break's instants may merge: they are the scenario's, not a choice of frames).
            std::vector<double> listed = sd.at_s;
            std::sort(listed.begin(), listed.end());
            for (std::size_t i = 1; i < listed.size(); ++i)
                if (listed[i] - listed[i - 1] < 2 * sd.width_s)
                    fail(where_of("outputs.movie.slow_down.at_s"), "outputs.movie.slow_down.at_s",
                         "the slow-down windows around " + format(listed[i - 1]) + " s and " + format(listed[i]) +
                             " s overlap (closer than 2 width_s = " + format(2 * sd.width_s) +
                             " s); valid: instants at least 2 width_s apart, or a smaller width_s");
        }
        // A caption must show somewhere: in a frame or in a snapshot of the run.
        const std::vector<double> frame_times = movie_frame_times(scene_, kMaxMovieFrames);
        for (std::size_t i = 0; i < o.movie.captions.size(); ++i) {
            const Caption& c = o.movie.captions[i];
            const auto inside = [&](double ti) { return ti >= c.from_s && ti < c.to_s; };
            if (std::any_of(frame_times.begin(), frame_times.end(), inside) ||
                std::any_of(o.snapshot_times_s.begin(), o.snapshot_times_s.end(), inside))
                continue;
            const std::string key = "outputs.movie.captions." + std::to_string(i);
            fail(where_of(key + ".from_s"), key,
                 "shows in no frame and no snapshot: [" + format(c.from_s) + ", " + format(c.to_s) +
                     ") s holds none of the movie's frames (t = " + format(o.movie.start_s) + " to " + format(t.end_s) +
                     " s) or snapshots; valid: an interval that holds a frame, inside [" + format(o.movie.start_s) + ", " +
                     format(t.end_s) + "] s");
        }
    }
    const RenderOptions& r = scene_.render;
    const double strain_max = r.strain_max < 0 ? scene_.web.break_strain : r.strain_max;
    if (!(strain_max > r.strain_min))
        fail(where_of("render.strain_max"), "render.strain_max",
             "must exceed render.strain_min = " + format(r.strain_min) + " (got " + format(strain_max) +
                 "); valid: > " + format(r.strain_min));

    // A node on roll 1 carries m0 = rho a0 T W; when its centrifugal force m0 v1^2 / r1 alone beats the
    // adhesion W_a' W, every new node is released at once and the web cannot stay on the roll
    // (P14 compares a per-node force with a per-width adhesion, so this depends on N).
    if (scene_.experiment == Experiment::open_draw) {
        const int n_min = min_nodes_to_adhere(scene_);
        if (scene_.numerics.nodes < n_min)
            fail(where_of("numerics.nodes"), "numerics.nodes",
                 "too few nodes for the web to adhere to roll 1 at " + format(scene_.machine.speed_m_per_s * 60.0) +
                     " m/min: one node's centrifugal force m v1^2/r1 exceeds the adhesion W_a' W (got " +
                     std::to_string(scene_.numerics.nodes) + "); valid: >= " + std::to_string(n_min));
        const double roll2_min = min_roll2_adhesion_N_per_m(scene_);
        if (!(scene_.adhesion.roll2_N_per_m > roll2_min))
            fail(where_of("adhesion.roll2_J_per_m2"), "adhesion.roll2_J_per_m2",
                 "too small for the web to stay on roll 2 at " + format(scene_.machine.speed_m_per_s * 60.0) +
                     " m/min: one node's centrifugal force m v2^2/r2 exceeds the adhesion (got " +
                     format(scene_.adhesion.roll2_N_per_m) + " J/m^2); valid: > " + format(roll2_min) +
                     " J/m^2 at " + std::to_string(scene_.numerics.nodes) + " nodes, or .inf");
    }

    // Keys of one integrator given to another would be silently ignored (the default changed from
    // richardson_euler to gbs and then to seulex, so an older scene setting macro_step_s must say
    // which it wants). A key that only repeats its default says nothing, so it does not block a
    // switch of integrator (`--set numerics.integrator=gbs` on a scene that spells out
    // `macro_step_s: auto`).
    const Numerics& num = scene_.numerics;
    const Numerics defaults;
    const bool fixed_step = num.integrator == IntegratorKind::richardson_euler;
    const struct {
        const char* key;
        bool is_default;
    } fixed_step_keys[] = {{"numerics.macro_step_s", num.macro_step_s == defaults.macro_step_s},
                           {"numerics.step_safety", num.step_safety == defaults.step_safety},
                           {"numerics.extrapolations", num.extrapolations == defaults.extrapolations}};
    for (const auto& [key, is_default] : fixed_step_keys)
        if (!fixed_step && given_.contains(key) && !is_default)
            fail(where_of(key), key,
                 std::string("applies to numerics.integrator: richardson_euler only, and this scene's integrator is ") +
                     integrator_key(num.integrator) + (given_.contains("numerics.integrator") ? "" : " (the default)") +
                     "; valid: set numerics.integrator: richardson_euler, or drop the key");
    if (fixed_step && given_.contains("numerics.rtol") && num.rtol != defaults.rtol)
        fail(where_of("numerics.rtol"), "numerics.rtol",
             "applies to the adaptive integrators (gbs, seulex, rkc, dop853, rodas) only, and this scene's integrator is "
             "richardson_euler; valid: drop the key, or choose an adaptive one");
    if (!num.has_stages() && given_.contains("numerics.stages") && num.stages != defaults.stages)
        fail(where_of("numerics.stages"), "numerics.stages",
             std::string("applies to gbs and seulex only, and this scene's integrator is ") +
                 integrator_key(num.integrator) + "; valid: drop the key, or choose gbs or seulex");

    const Ensemble& ens = scene_.ensemble;
    const bool any_ensemble_key = std::any_of(given_.begin(), given_.end(),
                                              [](const auto& g) { return g.first.starts_with("ensemble."); });
    if (scene_.experiment == Experiment::buckling && any_ensemble_key) {
        const std::string key = given_.contains("ensemble.members") ? "ensemble.members" : "ensemble";
        fail(where_of(key), key,
             "applies to open-draw runs only, and this scene's experiment is buckling (a static solve with nothing to "
             "perturb); valid: drop the ensemble section, or experiment: open_draw");
    }
    if (ens.member >= ens.members)
        fail(where_of("ensemble.member"), "ensemble.member",
             "is member " + std::to_string(ens.member) + " of an ensemble of " + std::to_string(ens.members) +
                 "; valid: integers in [0, " + std::to_string(ens.members - 1) + "]");

    const MovieOutput& movie = scene_.outputs.movie;
    if (movie.layout.panels.size() > 4)
        fail(where_of("outputs.movie.layout.panels"), "outputs.movie.layout.panels",
             std::to_string(movie.layout.panels.size()) + " panels; valid: at most 4");
    if (!movie.layout.panels.empty() && movie.width - movie.layout.panel_width_px < 160)
        fail(given_.contains("outputs.movie.layout.panel_width_px") ? where_of("outputs.movie.layout.panel_width_px")
                                                                     : where_of("outputs.movie.layout.panels"),
             "outputs.movie.layout.panel_width_px",
             "leaves the view " + std::to_string(movie.width - movie.layout.panel_width_px) + " of the movie's " +
                 std::to_string(movie.width) + " pixels; valid: at most " + std::to_string(movie.width - 160) +
                 " (the view keeps at least 160)");
    for (const auto& [on, key] : {std::pair{scene_.render.force_arrows, "render.force_arrows"},
                                  std::pair{scene_.render.velocity_arrows, "render.velocity_arrows"}})
        if (on && scene_.render.view != ViewKind::side)
            fail(where_of(key), key, "applies to render.view: side only, and this scene's view is 3d; valid: false, or render.view: side");
    if (scene_.render.zoom_inset_m > 0 && scene_.render.view != ViewKind::side)
        fail(where_of("render.zoom_inset_m"), "render.zoom_inset_m",
             "applies to render.view: side only, and this scene's view is 3d; valid: 0, or render.view: side");

    const AirGust& gust = scene_.forces.air_gust;
    if (gust.shape != RampShape::step && gust.ramp_s <= 0.0)
        fail(where_of("forces.air_gust.ramp_s"), "forces.air_gust.ramp_s", ramp_needed(gust.ramp_s));

    // A draw factor must keep the full-strength draw above -1 (v1 > 0); values were checked directly.
    const double draw = scene_.machine.draw;
    for (std::size_t i = 0; i < scene_.perturbations.size(); ++i) {
        const Perturbation& p = scene_.perturbations[i];
        const std::string key = "perturbations." + std::to_string(i) + ".factor";
        if (p.quantity == PerturbedQuantity::draw && given_.contains(key) && !(p.factor * draw > -1.0))
            fail(where_of(key), key,
                 "gives a draw of " + format(p.factor * draw) + " with machine.draw = " + format(draw) +
                     "; valid: (0, " + format(-1.0 / draw) + ")");
    }
}

std::vector<KeyReference> Loader::reference() {
    std::vector<KeyReference> out;
    reference_ = &out;
    read_scene(Field{YAML::Node(), "", Where{}});
    reference_ = nullptr;
    return out;
}

Scene Loader::load(const std::vector<std::string>& overrides) {
    YAML::Node root = parse_file();
    // A document that is not a map is reported by read_scene; overrides need a map to go into.
    if (root.IsMap())
        for (const std::string& assignment : overrides) {
            try {
                apply_set_override(root, assignment, overridden_);
            } catch (const SetOverrideError& e) {
                fail({Where::set_option}, e.key, e.what());
            }
        }

    scene_.source_file = file_;
    scene_.name = std::filesystem::path(file_).stem().string();
    scene_.resolved_yaml = YAML::Dump(root);
    read_scene(Field{root, "", locate("", root.Mark())});
    check_name();
    resolve_perturbation_values();
    check_relations();
    return std::move(scene_);
}

}  // namespace

Scene load_scene(const std::string& path, const std::vector<std::string>& set_overrides) {
    return Loader(path).load(set_overrides);
}

std::vector<KeyReference> scene_key_reference() { return Loader("(reference)").reference(); }

}  // namespace opendraw
