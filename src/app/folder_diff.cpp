#include "app/folder_diff.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "app/image_diff.hpp"
#include "encode/png.hpp"
#include "observe/atomic_file.hpp"

namespace opendraw {

namespace fs = std::filesystem;

namespace {

// The file that marks a folder as a report of ours, so that a rerun may replace it and nothing
// else is ever deleted.
constexpr const char* kMarker = ".opendraw-diff-report";

std::set<std::string> png_names(const fs::path& dir) {
    std::set<std::string> names;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
        if (!e.is_regular_file()) continue;
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        if (ext == ".png") names.insert(fs::relative(e.path(), dir).generic_string());
    }
    return names;
}

std::string html_escape(const std::string& s) {
    std::string out;
    for (const char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string percent(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f %%", v);
    return buf;
}

bool is_report(const fs::path& dir) { return fs::is_directory(dir) && fs::exists(dir / kMarker); }

}  // namespace

const char* outcome_name(FrameComparison::Outcome o) {
    switch (o) {
        case FrameComparison::Outcome::pass: return "pass";
        case FrameComparison::Outcome::differs: return "differs";
        case FrameComparison::Outcome::missing_in_b: return "missing in B";
        case FrameComparison::Outcome::extra_in_b: return "only in B";
        case FrameComparison::Outcome::size_mismatch: return "size differs";
    }
    return "?";
}

int FolderComparison::failures() const {
    return static_cast<int>(std::count_if(frames.begin(), frames.end(), [](const FrameComparison& f) { return f.failed(); }));
}

FolderComparison compare_folders(const fs::path& a, const fs::path& b, double tolerance_percent, int channel_threshold,
                                 void (*progress)(std::size_t, std::size_t)) {
    FolderComparison c{a, b, tolerance_percent, channel_threshold, {}};
    const std::set<std::string> in_a = png_names(a), in_b = png_names(b);
    std::set<std::string> all = in_a;
    all.insert(in_b.begin(), in_b.end());
    std::size_t done = 0;
    for (const std::string& name : all) {
        FrameComparison f;
        f.name = name;
        if (!in_b.contains(name)) {
            f.outcome = FrameComparison::Outcome::missing_in_b;
        } else if (!in_a.contains(name)) {
            f.outcome = FrameComparison::Outcome::extra_in_b;
        } else {
            const Image ia = read_png(a / name), ib = read_png(b / name);
            if (ia.width != ib.width || ia.height != ib.height) {
                f.outcome = FrameComparison::Outcome::size_mismatch;
                f.detail = std::to_string(ia.width) + "x" + std::to_string(ia.height) + " against " +
                           std::to_string(ib.width) + "x" + std::to_string(ib.height);
            } else {
                const DiffResult r = compare_images(ia, ib, channel_threshold);
                f.metric = r.metric;
                f.differing_pixels = r.differing_pixels;
                f.total_pixels = r.total_pixels;
                f.outcome = r.metric <= tolerance_percent ? FrameComparison::Outcome::pass
                                                          : FrameComparison::Outcome::differs;
            }
        }
        c.frames.push_back(std::move(f));
        if (progress) progress(++done, all.size());
    }
    // Worst first: failures before passes, then by the share of differing pixels, then by name.
    std::stable_sort(c.frames.begin(), c.frames.end(), [](const FrameComparison& x, const FrameComparison& y) {
        if (x.failed() != y.failed()) return x.failed();
        return x.metric > y.metric;
    });
    return c;
}

void write_diff_report(const FolderComparison& c, const fs::path& out, int worst) {
    if (fs::exists(out) && !is_report(out))
        throw std::runtime_error(out.string() + " exists and is not an opendraw diff report; valid: a new folder or a previous report");
    const fs::path partial = out.string() + ".partial";
    if (fs::exists(partial) && !is_report(partial))
        throw std::runtime_error(partial.string() + " exists and is not an opendraw diff report; valid: remove it");
    fs::remove_all(partial);
    fs::create_directories(partial / "a");
    fs::create_directories(partial / "b");
    fs::create_directories(partial / "diff");
    write_file_atomically(partial / kMarker, "written by opendraw diff; the next report into this folder replaces it\n");

    std::string html =
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>opendraw diff</title>\n"
        "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
        "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}.fail{color:#b00020}"
        "figure{display:inline-block;margin:0 1em 1em 0}img{max-width:30vw;border:1px solid #888}</style>"
        "</head><body>\n";
    const int failures = c.failures();
    html += "<h1>opendraw diff: " + std::to_string(failures) + " of " + std::to_string(c.frames.size()) +
            " frames fail</h1>\n<p>A: <code>" + html_escape(c.a.string()) + "</code><br>B: <code>" +
            html_escape(c.b.string()) + "</code><br>A frame fails when more than " + percent(c.tolerance_percent) +
            " of its pixels differ (a pixel differs when no colour within " + std::to_string(c.channel_threshold) +
            " levels is found in the other frame's one-pixel neighbourhood), or when it is in one folder only, "
            "or its size differs. In the diff images differing pixels are magenta over A at a quarter of its "
            "brightness.</p>\n";
    html += "<h2>The worst frames</h2>\n";
    int shown = 0;
    for (const FrameComparison& f : c.frames) {
        if (shown >= worst) break;
        if (f.outcome != FrameComparison::Outcome::pass && f.outcome != FrameComparison::Outcome::differs) continue;
        char file[32];
        std::snprintf(file, sizeof file, "%03d.png", shown + 1);
        const Image ia = read_png(c.a / f.name), ib = read_png(c.b / f.name);
        fs::copy_file(c.a / f.name, partial / "a" / file);
        fs::copy_file(c.b / f.name, partial / "b" / file);
        write_png(partial / "diff" / file, compare_images(ia, ib, c.channel_threshold).diff_image);
        html += "<h3" + std::string(f.failed() ? " class=\"fail\"" : "") + ">" + html_escape(f.name) + ": " +
                percent(f.metric) + " (" + outcome_name(f.outcome) + ")</h3>\n";
        for (const char* side : {"a", "b", "diff"})
            html += "<figure><img src=\"" + std::string(side) + "/" + file + "\" alt=\"" + side + "\"><figcaption>" +
                    (std::string(side) == "diff" ? "diff" : std::string(side) == "a" ? "A" : "B") +
                    "</figcaption></figure>\n";
        ++shown;
    }
    if (shown == 0) html += "<p>No frame was compared.</p>\n";
    html += "<h2>Every frame</h2>\n<table><tr><th>frame</th><th>outcome</th><th>differing pixels</th><th>of</th>"
            "<th>share</th><th>note</th></tr>\n";
    for (const FrameComparison& f : c.frames) {
        const bool compared = f.outcome == FrameComparison::Outcome::pass || f.outcome == FrameComparison::Outcome::differs;
        html += "<tr" + std::string(f.failed() ? " class=\"fail\"" : "") + "><td>" + html_escape(f.name) + "</td><td>" +
                outcome_name(f.outcome) + "</td><td>" + (compared ? std::to_string(f.differing_pixels) : "") +
                "</td><td>" + (compared ? std::to_string(f.total_pixels) : "") + "</td><td>" +
                (compared ? percent(f.metric) : "") + "</td><td>" + html_escape(f.detail) + "</td></tr>\n";
    }
    html += "</table>\n</body></html>\n";
    write_file_atomically(partial / "index.html", html);

    // Replace a previous report only once the new one is whole.
    const fs::path old = out.string() + ".old";
    if (fs::exists(old) && is_report(old)) fs::remove_all(old);
    if (fs::exists(out)) fs::rename(out, old);
    fs::rename(partial, out);
    if (fs::exists(old)) fs::remove_all(old);
}

}  // namespace opendraw
