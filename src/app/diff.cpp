#include "app/diff.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "app/image_diff.hpp"
#include "encode/png.hpp"

namespace opendraw {
namespace {

constexpr const char* kDiffUsage =
    "usage: opendraw diff A.png B.png [--tolerance PERCENT] [--threshold LEVELS] [--out DIFF.png]";

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct DiffArgs {
    std::string a, b, out;
    double tolerance = kDefaultTolerancePercent;
    int threshold = kDefaultChannelThreshold;
};

template <class T>
std::optional<T> parse_number(const std::string& text) {
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

DiffArgs parse_diff_args(int argc, char** argv) {
    DiffArgs args;
    int positional = 0;
    for (int i = 0; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.size() < 2 || arg[0] != '-') {
            if (positional == 2) throw UsageError("unexpected argument '" + arg + "'");
            (positional++ == 0 ? args.a : args.b) = arg;
            continue;
        }
        if (arg != "--tolerance" && arg != "--threshold" && arg != "--out")
            throw UsageError("unknown option '" + arg + "'");
        // A following flag is a forgotten value, not a file named "--out".
        if (i + 1 == argc || std::string(argv[i + 1]).starts_with("--"))
            throw UsageError(arg + " requires a value");
        const std::string value = argv[++i];
        if (arg == "--out") {
            args.out = value;
        } else if (arg == "--tolerance") {
            const auto t = parse_number<double>(value);
            if (!t || !std::isfinite(*t) || *t < 0 || *t > 100)
                throw UsageError("--tolerance '" + value + "': expected a percentage of pixels in 0..100");
            args.tolerance = *t;
        } else {
            const auto n = parse_number<int>(value);
            if (!n || *n < 0 || *n > 255)
                throw UsageError("--threshold '" + value + "': expected an integer number of levels in 0..255");
            args.threshold = *n;
        }
    }
    if (positional < 2) throw UsageError("expected two PNG files");
    return args;
}

}  // namespace

// Exit 2 also covers a diff image that cannot be written: 1 must keep meaning "the images differ".
int diff_command(int argc, char** argv) {
    DiffArgs args;
    try {
        args = parse_diff_args(argc, argv);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "opendraw diff: %s; %s\n", e.what(), kDiffUsage);
        return 2;
    }
    try {
        const Image a = read_png(args.a), b = read_png(args.b);
        if (a.width != b.width || a.height != b.height) {
            std::fprintf(stderr, "opendraw diff: %s is %dx%d, %s is %dx%d\n", args.a.c_str(), a.width, a.height,
                         args.b.c_str(), b.width, b.height);
            return 2;
        }
        const DiffResult r = compare_images(a, b, args.threshold);
        if (!args.out.empty()) write_png(args.out, r.diff_image);
        std::printf("diff: %.4f%% of pixels differ (%ld of %ld; channel threshold %d, one-pixel neighbourhood); "
                    "tolerance %g%%\n",
                    r.metric, r.differing_pixels, r.total_pixels, args.threshold, args.tolerance);
        return r.metric <= args.tolerance ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "opendraw diff: %s\n", e.what());
        return 2;
    }
}

}  // namespace opendraw
