// The bytes of a checkpoint (docs/clusters.md): each object lists its fields once, in a member
// template `fields(Ar&)`, and the same list writes them (ArchiveWriter) and reads them back
// (ArchiveReader). Native byte order and sizes: a checkpoint resumes on the machine type and the
// build that wrote it, which the checkpoint's header checks.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace opendraw {

// A checkpoint that cannot be read: truncated, corrupted, or of another scene or build.
struct CheckpointError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class ArchiveWriter {
public:
    template <class T>
        requires std::is_arithmetic_v<T> || std::is_enum_v<T>
    void operator()(const T& v) {
        raw(&v, sizeof v);
    }
    void operator()(const std::string& s) {
        size(s.size());
        raw(s.data(), s.size());
    }
    void operator()(const Eigen::VectorXd& v) {
        size(static_cast<std::size_t>(v.size()));
        raw(v.data(), sizeof(double) * static_cast<std::size_t>(v.size()));
    }
    template <class T>
    void operator()(const std::vector<T>& v) {
        size(v.size());
        if constexpr (std::is_arithmetic_v<T>)
            raw(v.data(), sizeof(T) * v.size());
        else
            for (const T& x : v) (*this)(x);
    }
    template <class A, class B>
    void operator()(const std::pair<A, B>& p) {
        (*this)(p.first), (*this)(p.second);
    }
    template <class T, std::size_t N>
    void operator()(const std::array<T, N>& a) {
        for (const T& x : a) (*this)(x);
    }
    template <class T, std::size_t N>
    void operator()(const T (&a)[N]) {
        for (const T& x : a) (*this)(x);
    }
    // Objects with a field list (written through the same list the reader uses).
    template <class T>
        requires(!std::is_arithmetic_v<T> && !std::is_enum_v<T>)
    void operator()(const T& object) {
        const_cast<T&>(object).fields(*this);
    }

    const std::string& bytes() const { return bytes_; }
    std::string take() { return std::move(bytes_); }

private:
    void size(std::size_t n) { (*this)(static_cast<std::uint64_t>(n)); }
    void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
    std::string bytes_;
};

class ArchiveReader {
public:
    // `what` names the source in errors ("renders/x/checkpoint.bin").
    ArchiveReader(const std::string& bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

    template <class T>
        requires std::is_arithmetic_v<T> || std::is_enum_v<T>
    void operator()(T& v) {
        raw(&v, sizeof v);
    }
    void operator()(std::string& s) {
        s.resize(size(1));
        raw(s.data(), s.size());
    }
    void operator()(Eigen::VectorXd& v) {
        v.resize(static_cast<Eigen::Index>(size(sizeof(double))));
        raw(v.data(), sizeof(double) * static_cast<std::size_t>(v.size()));
    }
    template <class T>
    void operator()(std::vector<T>& v) {
        if constexpr (std::is_arithmetic_v<T>) {
            v.resize(size(sizeof(T)));
            raw(v.data(), sizeof(T) * v.size());
        } else {
            v.resize(size(1));
            for (T& x : v) (*this)(x);
        }
    }
    template <class A, class B>
    void operator()(std::pair<A, B>& p) {
        (*this)(p.first), (*this)(p.second);
    }
    template <class T, std::size_t N>
    void operator()(std::array<T, N>& a) {
        for (T& x : a) (*this)(x);
    }
    template <class T, std::size_t N>
    void operator()(T (&a)[N]) {
        for (T& x : a) (*this)(x);
    }
    template <class T>
        requires(!std::is_arithmetic_v<T> && !std::is_enum_v<T>)
    void operator()(T& object) {
        object.fields(*this);
    }
    // A bool that must read back as 0 or 1 (a corrupted byte would otherwise be undefined).
    void operator()(bool& b) {
        unsigned char c = 0;
        raw(&c, 1);
        if (c > 1) fail("a flag is neither 0 nor 1");
        b = c == 1;
    }

    bool at_end() const { return pos_ == bytes_.size(); }
    [[noreturn]] void fail(const std::string& problem) const { throw CheckpointError(what_ + ": " + problem); }

private:
    // A stored length, checked against what is left (each element at least `element_bytes`).
    std::size_t size(std::size_t element_bytes) {
        std::uint64_t n = 0;
        raw(&n, sizeof n);
        if (n > (bytes_.size() - pos_) / element_bytes) fail("truncated or corrupted (a length runs past the end)");
        return static_cast<std::size_t>(n);
    }
    void raw(void* p, std::size_t n) {
        if (n > bytes_.size() - pos_) fail("truncated");
        if (n) std::memcpy(p, bytes_.data() + pos_, n);
        pos_ += n;
    }
    const std::string& bytes_;
    std::string what_;
    std::size_t pos_ = 0;
};

// A field that must read back as the value this process has (a size, a layout): throws otherwise.
template <class T>
void expect_field(ArchiveWriter& ar, const T& value, const char*) {
    ar(value);
}
template <class T>
void expect_field(ArchiveReader& ar, const T& value, const char* name) {
    T stored{};
    ar(stored);
    if (!(stored == value)) ar.fail(std::string("does not match this run (") + name + ")");
}

}  // namespace opendraw
