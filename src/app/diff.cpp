#include "app/diff.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <filesystem>
#include <system_error>
#include <unistd.h>

#include "app/folder_diff.hpp"
#include "app/image_diff.hpp"
#include "encode/png.hpp"

namespace opendraw {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDiffUsage =
    "usage: opendraw diff A.png B.png | DIR_A DIR_B [--tolerance PERCENT] [--threshold LEVELS] "
    "[--out DIFF.png | REPORT_DIR] [--worst K]";

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct DiffArgs {
    std::string a, b, out;
    double tolerance = kDefaultTolerancePercent;
    int threshold = kDefaultChannelThreshold;
    int worst = 10;
    bool worst_given = false;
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
        if (arg != "--tolerance" && arg != "--threshold" && arg != "--out" && arg != "--worst")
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
        } else if (arg == "--worst") {
            const auto n = parse_number<int>(value);
            if (!n || *n < 0 || *n > 10000)
                throw UsageError("--worst '" + value + "': expected a number of frames in 0..10000");
            args.worst = *n;
            args.worst_given = true;
        } else {
            const auto n = parse_number<int>(value);
            if (!n || *n < 0 || *n > 255)
                throw UsageError("--threshold '" + value + "': expected an integer number of levels in 0..255");
            args.threshold = *n;
        }
    }
    if (positional < 2) throw UsageError("expected two PNG files or two folders");
    return args;
}

void progress_line(std::size_t done, std::size_t total) {
    std::fprintf(stderr, "\rdiff: %zu of %zu frames", done, total);
    if (done == total) std::fputc('\n', stderr);
}

// Two folders: every PNG by its relative path, a report folder, exit 1 if any frame fails.
int diff_folders(const DiffArgs& args) {
    const FolderComparison c = compare_folders(args.a, args.b, args.tolerance, args.threshold,
                                               isatty(fileno(stderr)) ? progress_line : nullptr);
    const fs::path out = args.out.empty() ? fs::path("diff_report") : fs::path(args.out);
    write_diff_report(c, out, args.worst);
    for (const FrameComparison& f : c.frames) {
        if (!f.failed()) continue;
        std::printf("%s: %s", f.name.c_str(), outcome_name(f.outcome));
        if (f.outcome == FrameComparison::Outcome::differs) std::printf(", %.4f%% of pixels", f.metric);
        if (!f.detail.empty()) std::printf(" (%s)", f.detail.c_str());
        std::printf("\n");
    }
    std::printf("diff: %d of %zu frames fail (tolerance %g%% of pixels, channel threshold %d); report: %s\n",
                c.failures(), c.frames.size(), args.tolerance, args.threshold, (out / "index.html").c_str());
    return c.failures() == 0 ? 0 : 1;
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
        const bool dir_a = fs::is_directory(args.a), dir_b = fs::is_directory(args.b);
        if (dir_a != dir_b) {
            std::fprintf(stderr, "opendraw diff: %s is a %s and %s a %s; valid: two PNG files or two folders; %s\n",
                         args.a.c_str(), dir_a ? "folder" : "file", args.b.c_str(), dir_b ? "folder" : "file", kDiffUsage);
            return 2;
        }
        if (dir_a) return diff_folders(args);
        if (args.worst_given) {
            std::fprintf(stderr, "opendraw diff: --worst applies to two folders only; %s\n", kDiffUsage);
            return 2;
        }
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
