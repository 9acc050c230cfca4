// A run owns its output folder while it writes: an advisory lock (flock) on <folder>/.opendraw.lock.
// The kernel drops the lock when the process ends, however it ends, so no stale lock outlives a
// crash. Sweep shards share their sweep's folder (shared mode) and each takes its run folders
// exclusively; a plain run, an unsharded sweep and a merge take theirs exclusively.
#pragma once

#include <filesystem>
#include <string>

namespace opendraw {

class FolderLock {
public:
    enum class Mode { exclusive, shared };
    // Takes the lock or throws FolderBusy naming the holder (its pid and command line, as far as
    // the holder wrote them).
    FolderLock(const std::filesystem::path& folder, Mode mode, const std::string& holder_text);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

private:
    std::filesystem::path path_;
    Mode mode_;
    int fd_ = -1;
};

struct FolderBusy : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// "pid 123: opendraw run scene.yaml" for this process.
std::string this_process_text(const std::string& command);

}  // namespace opendraw
