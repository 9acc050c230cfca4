#include "app/cli.hpp"

namespace opendraw {

const char* const kUsage =
    "usage: opendraw run SCENE.yaml [--out DIR] [--set KEY=VALUE ...] [--no-render] [--quiet]\n"
    "       opendraw validate SCENE.yaml [--set KEY=VALUE ...]\n"
    "       opendraw diff A.png B.png [--tolerance T] [--out DIFF.png]\n";

CliArgs parse_cli(int argc, const char* const* argv) {
    CliArgs a;
    if (argc < 2) throw CliError("missing command");
    a.command = argv[1];
    if (a.command != "run" && a.command != "validate")
        throw CliError("unknown command '" + a.command + "'; valid: run, validate, diff");
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&](const std::string& flag) -> std::string {
            if (i + 1 >= argc) throw CliError(flag + " needs a value");
            return argv[++i];
        };
        if (arg == "--out") a.out_dir = value(arg);
        else if (arg == "--set") a.sets.push_back(value(arg));
        else if (arg.rfind("--set=", 0) == 0) a.sets.push_back(arg.substr(6));
        else if (arg.rfind("--out=", 0) == 0) a.out_dir = arg.substr(6);
        else if (arg == "--no-render") a.no_render = true;
        else if (arg == "--quiet") a.quiet = true;
        else if (!arg.empty() && arg[0] == '-') throw CliError("unknown option '" + arg + "'");
        else if (a.scene_path.empty()) a.scene_path = arg;
        else throw CliError("unexpected argument '" + arg + "'");
    }
    if (a.scene_path.empty()) throw CliError("missing SCENE.yaml");
    if (a.command == "validate" && (a.out_dir || a.no_render))
        throw CliError("validate takes only SCENE.yaml and --set");
    return a;
}

}  // namespace opendraw
