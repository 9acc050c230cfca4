// `opendraw diff DIR_A DIR_B`: visual regression over two folders of frames. Every PNG is matched
// by its path relative to the folder and compared with compare_images; the report (an HTML page,
// the worst frames side by side with their diff images, and a table of every frame) goes to a
// folder of its own.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace opendraw {

struct FrameComparison {
    std::string name;  // path relative to both folders, '/'-separated
    enum class Outcome { pass, differs, missing_in_b, extra_in_b, size_mismatch } outcome = Outcome::pass;
    double metric = 0;  // percentage of differing pixels (compared frames only)
    long differing_pixels = 0, total_pixels = 0;
    std::string detail;  // e.g. the two sizes
    bool failed() const { return outcome != Outcome::pass; }
};

struct FolderComparison {
    std::filesystem::path a, b;
    double tolerance_percent = 0;
    int channel_threshold = 0;
    std::vector<FrameComparison> frames;  // worst first: failures by metric, then passes by metric
    int failures() const;
};

// Throws ImageError for an unreadable PNG (naming it) and std::runtime_error if a folder cannot be
// listed. `progress` is called after each frame with (done, total).
FolderComparison compare_folders(const std::filesystem::path& a, const std::filesystem::path& b,
                                 double tolerance_percent, int channel_threshold,
                                 void (*progress)(std::size_t done, std::size_t total) = nullptr);

// Writes index.html and, for the `worst` first frames that were compared, a/, b/ and diff/ copies
// of them under `out`, built in "<out>.partial" and renamed over a previous report. Throws
// std::runtime_error if `out` exists and is not a report this function wrote (nothing is touched).
void write_diff_report(const FolderComparison& c, const std::filesystem::path& out, int worst);

const char* outcome_name(FrameComparison::Outcome o);

}  // namespace opendraw
