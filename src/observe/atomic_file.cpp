#include "observe/atomic_file.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "observe/archive.hpp"

namespace opendraw {

AtomicFile::AtomicFile(std::filesystem::path final_path)
    : final_(std::move(final_path)), partial_(final_.string() + ".partial") {
    file_ = std::fopen(partial_.c_str(), "w");
    if (!file_) throw std::runtime_error(partial_.string() + ": cannot open for writing");
}

AtomicFile::AtomicFile(std::filesystem::path final_path, Continue)
    : final_(std::move(final_path)), partial_(final_.string() + ".partial") {
    file_ = std::fopen(partial_.c_str(), "r+");
    if (!file_) throw CheckpointError(partial_.string() + ": missing; the checkpoint cannot be resumed without it");
}

long AtomicFile::written() {
    if (std::fflush(file_) != 0) throw std::runtime_error(partial_.string() + ": write failed");
    return std::ftell(file_);
}

void AtomicFile::resume_at(long bytes) {
    if (std::fseek(file_, 0, SEEK_END) != 0 || std::ftell(file_) < bytes)
        throw CheckpointError(partial_.string() + ": shorter than the checkpoint records");
    if (ftruncate(fileno(file_), bytes) != 0 || std::fseek(file_, bytes, SEEK_SET) != 0)
        throw std::runtime_error(partial_.string() + ": cannot cut back to the checkpoint");
}

AtomicFile::~AtomicFile() {
    if (file_) std::fclose(file_);
}

void AtomicFile::write(const std::string& text) {
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size())
        throw std::runtime_error(partial_.string() + ": write failed");
}

void AtomicFile::commit() {
    const bool ok = std::fflush(file_) == 0;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok || !closed) throw std::runtime_error(partial_.string() + ": write failed");
    std::filesystem::rename(partial_, final_);
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
    AtomicFile f(path);
    f.write(text);
    f.commit();
}

std::string format_number(double value) {
    if (!std::isfinite(value)) throw std::runtime_error("refusing to write a non-finite number");
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, value);
    return std::string(buf, res.ptr);
}

}  // namespace opendraw
