#include "encode/png.hpp"

#include <fcntl.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace opendraw {
namespace {

namespace fs = std::filesystem;

// libpng reports errors by longjmp; the message waits here for the exception thrown afterwards.
struct PngMessage {
    char text[200] = "unknown libpng error";
};

void on_error(png_structp png, png_const_charp message) {
    std::snprintf(static_cast<PngMessage*>(png_get_error_ptr(png))->text, sizeof(PngMessage::text), "%s", message);
    png_longjmp(png, 1);
}

// Warnings (iCCP profiles, text chunks) never change pixels; stderr belongs to the callers.
void on_warning(png_structp, png_const_charp) {}

// Owners of the libpng state, declared before setjmp and destroyed normally afterwards.
struct Reader {
    std::FILE* file = nullptr;
    png_structp png = nullptr;
    png_infop info = nullptr;
    PngMessage message;
    png_uint_32 width = 0, height = 0;  // the header's size, kept when refused as too large
    bool too_large = false;
    ~Reader() {
        png_destroy_read_struct(&png, &info, nullptr);
        if (file) std::fclose(file);
    }
};

struct Writer {
    std::FILE* file = nullptr;
    png_structp png = nullptr;
    png_infop info = nullptr;
    PngMessage message;
    ~Writer() {
        png_destroy_write_struct(&png, &info);
        if (file) std::fclose(file);
    }
};

// Every libpng call that may longjmp is made from these two frames, which hold no object with a
// destructor across a libpng call: the jump then skips only C frames, as C++ requires.
bool decode(Reader& r, Image& image) {
    if (setjmp(png_jmpbuf(r.png))) return false;
    png_init_io(r.png, r.file);
    png_set_sig_bytes(r.png, 8);
    png_read_info(r.png, r.info);
    // Checked before a byte of pixels is allocated: a header may claim any size.
    r.width = png_get_image_width(r.png, r.info), r.height = png_get_image_height(r.png, r.info);
    if (r.width > kMaxImageSide || r.height > kMaxImageSide ||
        static_cast<unsigned long long>(r.width) * r.height > kMaxImagePixels) {
        r.too_large = true;
        return false;
    }
    png_set_expand(r.png);  // palette -> RGB, gray 1/2/4 -> 8 bit, tRNS -> alpha
    png_set_scale_16(r.png);
    png_set_strip_alpha(r.png);
    png_set_gray_to_rgb(r.png);
    const int passes = png_set_interlace_handling(r.png);
    png_read_update_info(r.png, r.info);
    const png_uint_32 width = png_get_image_width(r.png, r.info), height = png_get_image_height(r.png, r.info);
    if (png_get_channels(r.png, r.info) != 3 || png_get_bit_depth(r.png, r.info) != 8 ||
        png_get_rowbytes(r.png, r.info) != width * 3)
        png_error(r.png, "pixel format not convertible to 8-bit RGB");
    image = Image(static_cast<int>(width), static_cast<int>(height));
    for (int pass = 0; pass < passes; ++pass)
        for (png_uint_32 y = 0; y < height; ++y) png_read_row(r.png, image.pixel(0, static_cast<int>(y)), nullptr);
    png_read_end(r.png, nullptr);  // checks the trailing chunks' CRCs and that IEND is there
    return true;
}

bool encode(Writer& w, const Image& image) {
    if (setjmp(png_jmpbuf(w.png))) return false;
    png_init_io(w.png, w.file);
    png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(w.png, w.info);
    for (int y = 0; y < image.height; ++y) png_write_row(w.png, image.pixel(0, y));
    png_write_end(w.png, nullptr);
    return true;
}

}  // namespace

Image read_png(const fs::path& path) {
    const std::string name = path.string();
    // Opened without blocking (a FIFO would wait for a writer) and checked on the open file.
    Reader r;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw ImageError(name + ": cannot open: " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throw ImageError(name + ": not a regular file");
    }
    r.file = ::fdopen(fd, "rb");
    if (!r.file) {
        ::close(fd);
        throw ImageError(name + ": cannot open: " + std::strerror(errno));
    }
    png_byte signature[8];
    if (std::fread(signature, 1, sizeof signature, r.file) != sizeof signature) {
        if (std::ferror(r.file)) throw ImageError(name + ": cannot read: " + std::strerror(errno));
        throw ImageError(name + ": not a PNG file (too short)");
    }
    if (png_sig_cmp(signature, 0, sizeof signature) != 0) throw ImageError(name + ": not a PNG file");
    r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r.message, on_error, on_warning);
    if (!r.png || !(r.info = png_create_info_struct(r.png))) throw ImageError(name + ": out of memory");
    Image image;
    const bool decoded = decode(r, image);
    if (r.too_large)
        throw ImageError(name + ": image too large (" + std::to_string(r.width) + "x" + std::to_string(r.height) +
                         "); valid: at most " + std::to_string(kMaxImageSide) + " pixels a side and " +
                         std::to_string(kMaxImagePixels) + " pixels");
    if (!decoded)
        throw ImageError(name + (std::feof(r.file) ? ": truncated PNG (" : ": corrupt PNG (") + r.message.text + ")");
    return image;
}

void write_png(const fs::path& path, const Image& image) {
    const std::string name = path.string();
    if (image.width < 0 || image.height < 0 ||
        image.rgb.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
        throw std::runtime_error(name + ": cannot write a " + std::to_string(image.width) + "x" +
                                 std::to_string(image.height) + " image from " + std::to_string(image.rgb.size()) +
                                 " bytes");
    const fs::path partial = name + ".partial";
    // Removes the partial file too: the caller's contract is "nothing written" on failure.
    const auto failure = [&](const std::string& reason) {
        std::error_code ignored;
        fs::remove(partial, ignored);
        return std::runtime_error(name + ": cannot write PNG: " + reason);
    };
    Writer w;
    w.file = std::fopen(partial.c_str(), "wb");
    if (!w.file) throw std::runtime_error(name + ": cannot open " + partial.string() + ": " + std::strerror(errno));
    w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w.message, on_error, on_warning);
    if (!w.png || !(w.info = png_create_info_struct(w.png))) throw failure("out of memory");
    if (!encode(w, image)) throw failure(w.message.text);
    const bool flushed = std::fflush(w.file) == 0;
    const bool closed = std::fclose(w.file) == 0;
    w.file = nullptr;
    if (!flushed || !closed) throw failure(std::strerror(errno));
    std::error_code ec;
    fs::rename(partial, path, ec);
    if (ec) throw failure(ec.message());
}

}  // namespace opendraw
