// Scene files: YAML in, validated SI Scene out. The only code in the project that reads YAML.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.hpp"

namespace opendraw {

// Thrown for any bad input. what() is one line:
//   "<file>:<line>:<key>: <problem>; valid: <range>"   (line is "--set" for override values and is
//                                                      left out, with its colon, for defaulted values)
//   "<file>:<line>:<column>: YAML syntax error: <message>"
//   "<file>: cannot read scene file"
// Limits on what a scene may ask for, checked before any work (docs/robustness.md, "Limits").
inline constexpr long kMaxSampleRows = 1'000'000;   // timeseries.csv rows per run
inline constexpr long kMaxMovieFrames = 100'000;    // 55 min of video at 30 fps
inline constexpr std::size_t kMaxSnapshots = 1000;  // outputs.snapshots: a PNG each
inline constexpr std::size_t kMaxProfiles = 10000;  // outputs.profiles_at_s: a CSV each
inline constexpr std::size_t kMaxCaptions = 1000;   // outputs.movie.captions
inline constexpr std::size_t kMaxCaptionChars = 200;

// Names that become a folder or a file name (scenes, sweeps, plots): one path component.
inline constexpr std::size_t kMaxNameLength = 100;
inline constexpr std::string_view kNameRule = "1-100 characters of [A-Za-z0-9_.-], not '.' or '..'";
bool is_valid_name(const std::string& name);

// Control bytes of the input (a NUL, a newline, an escape) are printed as \xNN, so that a
// message stays one printable line and is not cut short.
std::string escape_control_bytes(const std::string& text);

struct SceneError : std::runtime_error {
    explicit SceneError(const std::string& message) : std::runtime_error(escape_control_bytes(message)) {}
};

// Loads `path`, applies the `--set` overrides (each "dotted.key=value", in order), fills in the
// defaults of scene.hpp, validates and converts to SI.
Scene load_scene(const std::string& path, const std::vector<std::string>& set_overrides = {});

// One key of the scene reference, walked from the loader's own key lists (`opendraw keys`,
// docs/scene-keys.md): a list entry's keys appear under `<list>.N`.
struct KeyReference {
    std::string key;            // dotted path, e.g. "machine.speed_m_per_min"
    std::string type;           // number, integer, bool, choice, text, list
    std::string unit;           // as the file writes it (m/min for the speed), empty if none
    std::string default_value;  // as the file would write it
    std::string valid;          // the range or the choices, in the words of the error messages
    std::string meaning;        // one line
};
std::vector<KeyReference> scene_key_reference();

}  // namespace opendraw
