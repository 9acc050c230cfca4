// opendraw: simulator of the open draw of a paper machine. See README.md.
#include <cstdio>
#include <exception>
#include <string>

#include "app/cli.hpp"
#include "app/diff.hpp"
#include "app/keys.hpp"
#include "app/run.hpp"
#include "app/sweep.hpp"
#include "scene/loader.hpp"

int main(int argc, char** argv) {
    using namespace opendraw;
    // --help or -h anywhere, or `help` as the command: the usage on stdout, exit 0, nothing run.
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h" || (i == 1 && arg == "help")) {
            std::fputs(kUsage, stdout);
            return 0;
        }
    }
    if (argc >= 2 && std::string(argv[1]) == "diff") return diff_command(argc - 2, argv + 2);
    if (argc >= 2 && std::string(argv[1]) == "keys") return keys_command(argc - 2, argv + 2);
    CliArgs args;
    try {
        args = parse_cli(argc, argv);
    } catch (const CliError& e) {
        std::fprintf(stderr, "opendraw: %s\n%s", e.what(), kUsage);
        return 2;
    }
    try {
        if (args.command == "sweep") return sweep_command(args);
        return args.command == "validate" ? validate_command(args) : run_command(args);
    } catch (const SceneError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "opendraw: %s\n", e.what());
        return 1;
    }
}
