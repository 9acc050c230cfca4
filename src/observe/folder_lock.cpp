#include "observe/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace opendraw {

namespace fs = std::filesystem;

namespace {

std::string read_holder(int fd) {
    char buf[512];
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    if (n <= 0) return "another opendraw process";
    std::string s(buf, static_cast<std::size_t>(n));
    while (!s.empty() && (s.back() == '\n' || s.back() == '\0')) s.pop_back();
    return s.empty() ? "another opendraw process" : s;
}

}  // namespace

std::string this_process_text(const std::string& command) { return "pid " + std::to_string(::getpid()) + ": " + command; }

FolderLock::FolderLock(const fs::path& folder, Mode mode, const std::string& holder_text)
    : path_(folder / ".opendraw.lock"), mode_(mode) {
    // The holder may remove the file as it releases it; a lock taken on a removed file is no
    // lock, so the file locked must still be the one at the path.
    for (int attempt = 0; attempt < 100; ++attempt) {
        const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0) throw std::runtime_error(path_.string() + ": cannot create the lock file: " + std::strerror(errno));
        if (::flock(fd, (mode == Mode::exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
            const int err = errno;
            const std::string holder = read_holder(fd);
            ::close(fd);
            if (err != EWOULDBLOCK)
                throw std::runtime_error(path_.string() + ": cannot lock: " + std::strerror(err));
            throw FolderBusy(folder.string() + ": in use by " + holder +
                             "; valid: another --out folder, or wait until that run ends");
        }
        struct stat locked {}, at_path {};
        if (::fstat(fd, &locked) == 0 && ::stat(path_.c_str(), &at_path) == 0 && locked.st_ino == at_path.st_ino &&
            locked.st_dev == at_path.st_dev) {
            fd_ = fd;
            if (mode == Mode::exclusive && ::ftruncate(fd, 0) == 0) {
                const std::string text = holder_text + "\n";
                [[maybe_unused]] const ssize_t w = ::pwrite(fd, text.data(), text.size(), 0);
            }
            return;
        }
        ::close(fd);
    }
    throw std::runtime_error(path_.string() + ": cannot lock: the lock file keeps being replaced");
}

FolderLock::~FolderLock() {
    // Only a sole holder may remove the file; shared holders leave it for the others.
    if (mode_ == Mode::exclusive) ::unlink(path_.c_str());
    ::close(fd_);
}

}  // namespace opendraw
