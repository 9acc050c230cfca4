// Command-line parsing (contracts.md). Parsing only: no file is touched here.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace opendraw {

struct CliError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct CliArgs {
    std::string command;  // run | validate
    std::string scene_path;
    std::optional<std::string> out_dir;
    std::vector<std::string> sets;
    bool no_render = false;
    bool quiet = false;
};

CliArgs parse_cli(int argc, const char* const* argv);
extern const char* const kUsage;

}  // namespace opendraw
