#include "app/cli.hpp"

#include <algorithm>
#include <exception>

namespace opendraw {

const char* const kUsage =
    "usage: opendraw run SCENE.yaml [--out DIR] [--set KEY=VALUE ...] [--no-render] [--resume] [--progress=MODE] [--quiet]\n"
    "       opendraw validate SCENE.yaml|SWEEP.sweep.yaml [--set KEY=VALUE ...]\n"
    "       opendraw sweep SWEEP.sweep.yaml [--out DIR] [--set KEY=VALUE ...] [--jobs J] [--shard I/N | --merge | --plots-only]\n"
    "                                       [--render] [--progress=MODE] [--quiet]\n"
    "       opendraw diff A.png B.png [--tolerance PERCENT] [--threshold LEVELS] [--out DIFF.png]\n"
    "       opendraw diff DIR_A DIR_B [--tolerance PERCENT] [--threshold LEVELS] [--out REPORT_DIR] [--worst K]\n"
    "       opendraw keys [--markdown]\n"
"       opendraw --help\n";

namespace {

int parse_count(const std::string& flag, const std::string& text, int lo, int hi) {
    // Digits only: stoi would take " 0", "+1" and "0x" prefixes the user did not mean.
    const bool digits = !text.empty() && text.size() <= 9 &&
                        std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    const int v = digits ? std::stoi(text) : -1;
    if (!digits || v < lo || v > hi)
        throw CliError(flag + " '" + text + "': valid: an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
}

// "I/N": shard I (0-based, as SLURM_ARRAY_TASK_ID with --array=0-(N-1)) of N.
void parse_shard(const std::string& text, CliArgs& a) {
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos) throw CliError("--shard '" + text + "': valid: I/N with 0 <= I < N, e.g. 0/4");
    a.shard_count = parse_count("--shard N", text.substr(slash + 1), 1, 100000);
    a.shard_index = parse_count("--shard I", text.substr(0, slash), 0, a.shard_count - 1);
}

}  // namespace

CliArgs parse_cli(int argc, const char* const* argv) {
    CliArgs a;
    if (argc < 2) throw CliError("missing command");
    a.command = argv[1];
    if (a.command != "run" && a.command != "validate" && a.command != "sweep")
        throw CliError("unknown command '" + a.command + "'; valid: run, validate, sweep, diff, keys");
    const bool sweep = a.command == "sweep";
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
        else if (!sweep && arg == "--resume") a.resume = true;
        else if (arg.rfind("--progress=", 0) == 0 || arg == "--progress") {
            const std::string mode = arg == "--progress" ? value(arg) : arg.substr(11);
            if (mode == "tty") a.progress = ProgressMode::tty;
            else if (mode == "log") a.progress = ProgressMode::log;
            else if (mode.rfind("log:", 0) == 0) {
                a.progress = ProgressMode::log;
                a.progress_log_s = parse_count("--progress log:SECONDS", mode.substr(4), 1, 86400);
            } else if (mode == "off") a.progress = ProgressMode::off;
            else
                throw CliError("--progress '" + mode +
                               "': valid: tty (a line on a terminal, the default), log (a line every 30 s), log:SECONDS, off");
        }
        else if (sweep && arg == "--render") a.render = true;
        else if (sweep && arg == "--merge") a.merge = true;
        else if (sweep && arg == "--plots-only") a.plots_only = true;
        else if (sweep && arg == "--jobs") a.jobs = parse_count(arg, value(arg), 1, 4096);
        else if (sweep && arg == "--shard") parse_shard(value(arg), a);
        else if (!arg.empty() && arg[0] == '-') throw CliError("unknown option '" + arg + "'");
        else if (a.scene_path.empty()) a.scene_path = arg;
        else throw CliError("unexpected argument '" + arg + "'");
    }
    if (a.scene_path.empty()) throw CliError(sweep ? "missing SWEEP.yaml" : "missing SCENE.yaml");
    if (a.out_dir && a.out_dir->empty()) throw CliError("--out '': valid: a folder path");
    if (sweep && a.no_render) throw CliError("sweep runs draw no pictures unless --render is given; --no-render is not needed");
    if (a.merge && (a.shard_count > 0 || a.jobs)) throw CliError("--merge combines finished shards; it takes no --shard or --jobs");
    if (a.plots_only && (a.merge || a.shard_count > 0 || a.jobs))
        throw CliError("--plots-only redraws from a finished sweep; it takes no --merge, --shard or --jobs");
    if (a.command == "validate" && (a.out_dir || a.no_render || a.resume || a.progress != ProgressMode::tty))
        throw CliError("validate takes only SCENE.yaml and --set");
    return a;
}

}  // namespace opendraw
