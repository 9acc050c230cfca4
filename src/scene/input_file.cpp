#include "scene/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "scene/loader.hpp"

namespace opendraw {

namespace {

std::string size_text(std::size_t bytes) {
    return bytes >= (std::size_t{1} << 30) ? std::to_string(bytes >> 30) + " GiB" : std::to_string(bytes >> 20) + " MiB";
}

struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::string escape_control_bytes(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto b = static_cast<unsigned char>(c);
        if (b >= 0x20 && b != 0x7f) {
            out += c;
        } else {
            static constexpr char kHex[] = "0123456789abcdef";
            out += "\\x";
            out += kHex[b >> 4];
            out += kHex[b & 15];
        }
    }
    return out;
}

std::string read_input_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
    // Opened without blocking (a FIFO would wait for a writer), then checked on the open file, so
    // that what was checked is what is read.
    const Fd file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
    struct stat st {};
    if (file.fd < 0 || ::fstat(file.fd, &st) != 0)
        throw SceneError(path + ": cannot read " + what + ": " + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) throw SceneError(path + ": cannot read " + what + ": not a regular file");
    // Sizes in /proc read as 0, so the limit is on the bytes read, not on st_size alone.
    const auto too_large = [&](unsigned long long bytes, const char* at_least) {
        return SceneError(path + ": " + what + " too large (" + at_least + std::to_string(bytes) +
                          " bytes); valid: at most " + size_text(max_bytes));
    };
    if (static_cast<unsigned long long>(st.st_size) > max_bytes) throw too_large(st.st_size, "");
    std::string text;
    char buffer[65536];
    for (;;) {
        const ssize_t got = ::read(file.fd, buffer, sizeof buffer);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) throw SceneError(path + ": cannot read " + what + ": " + std::strerror(errno));
        if (got == 0) break;
        text.append(buffer, static_cast<std::size_t>(got));
        if (text.size() > max_bytes) throw too_large(text.size(), "at least ");
    }
    return text;
}

}  // namespace opendraw
