// PNG files: write_png round-trips exactly and never leaves a complete-looking file on failure;
// read_png turns every colour type into RGB8 and names the file in every error.
#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "encode/png.hpp"

using namespace opendraw;
namespace fs = std::filesystem;

namespace {

template <class E, class F>
std::string error_of(F f) {
    try {
        f();
    } catch (const E& e) {
        return e.what();
    }
    return "(no exception)";
}

Image pattern(int w, int h) {
    Image im(w, h);
    for (std::size_t i = 0; i < im.rgb.size(); ++i) im.rgb[i] = static_cast<std::uint8_t>(i * 7 + i / 3);
    return im;
}

// Writes raw rows with libpng itself, for the colour types write_png never produces.
bool write_raw_png(const fs::path& path, int w, int h, int color_type, int bit_depth,
                   const std::vector<std::vector<png_byte>>& rows, const std::vector<png_color>& palette = {},
                   const std::vector<png_byte>& palette_alpha = {}, bool interlaced = false) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    volatile bool ok = false;  // read after a longjmp
    if (setjmp(png_jmpbuf(png)) == 0) {
        png_init_io(png, f);
        png_set_IHDR(png, info, w, h, bit_depth, color_type, interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
        if (!palette_alpha.empty())
            png_set_tRNS(png, info, palette_alpha.data(), static_cast<int>(palette_alpha.size()), nullptr);
        png_write_info(png, info);
        const int passes = png_set_interlace_handling(png);
        for (int pass = 0; pass < passes; ++pass)
            for (const auto& row : rows) png_write_row(png, row.data());
        png_write_end(png, nullptr);
        ok = true;
    }
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return ok;
}

class PngTest : public ::testing::Test {
protected:
    fs::path dir = opendraw::testing::scratch_dir("png");
    void TearDown() override { fs::remove_all(dir); }
};

}  // namespace

TEST_F(PngTest, RoundTripIsByteIdentical) {
    const Image im = pattern(61, 37);
    const fs::path p = dir / "frame.png";
    opendraw::testing::write_text(p, "previous");  // replaced by the rename
    write_png(p, im);
    EXPECT_FALSE(fs::exists(dir / "frame.png.partial"));
    const Image back = read_png(p);
    EXPECT_EQ(back.width, 61);
    EXPECT_EQ(back.height, 37);
    EXPECT_EQ(back.rgb, im.rgb);
}

TEST_F(PngTest, FailedWriteLeavesNoFileAndKeepsThePreviousOne) {
    const fs::path p = dir / "frame.png";
    opendraw::testing::write_text(p, "previous");
    // libpng rejects a zero width from inside (the longjmp path).
    EXPECT_NE(error_of<std::runtime_error>([&] { write_png(p, Image(0, 5)); }).find(p.string()), std::string::npos);
    EXPECT_EQ(opendraw::testing::read_text(p), "previous");
    EXPECT_FALSE(fs::exists(dir / "frame.png.partial"));

    const fs::path nowhere = dir / "no_such_dir" / "frame.png";
    EXPECT_NE(error_of<std::runtime_error>([&] { write_png(nowhere, pattern(4, 4)); }).find(nowhere.string()),
              std::string::npos);

    Image inconsistent = pattern(4, 4);
    inconsistent.rgb.pop_back();
    EXPECT_NE(error_of<std::runtime_error>([&] { write_png(p, inconsistent); }).find(p.string()), std::string::npos);
    EXPECT_EQ(opendraw::testing::read_text(p), "previous");
}

TEST_F(PngTest, MissingFileNamesThePath) {
    const fs::path p = dir / "missing.png";
    const std::string what = error_of<ImageError>([&] { read_png(p); });
    EXPECT_EQ(what.rfind(p.string() + ": ", 0), 0u) << what;
}

TEST_F(PngTest, TruncatedCorruptAndForeignFilesNameThePath) {
    const fs::path good = dir / "good.png";
    write_png(good, pattern(64, 64));
    const auto size = fs::file_size(good);

    const fs::path truncated = dir / "truncated.png";
    fs::copy_file(good, truncated);
    fs::resize_file(truncated, size / 2);
    std::string what = error_of<ImageError>([&] { read_png(truncated); });
    EXPECT_EQ(what.rfind(truncated.string() + ": truncated PNG", 0), 0u) << what;

    // One flipped byte in the compressed data: the chunk CRC catches it.
    const fs::path corrupt = dir / "corrupt.png";
    fs::copy_file(good, corrupt);
    {
        std::fstream f(corrupt, std::ios::in | std::ios::out | std::ios::binary);
        f.seekg(static_cast<std::streamoff>(size / 2));
        const char c = static_cast<char>(f.get() ^ 0x55);
        f.seekp(static_cast<std::streamoff>(size / 2));
        f.put(c);
    }
    what = error_of<ImageError>([&] { read_png(corrupt); });
    EXPECT_EQ(what.rfind(corrupt.string() + ": corrupt PNG", 0), 0u) << what;

    const fs::path text = dir / "text.png";
    opendraw::testing::write_text(text, "not an image at all\n");
    what = error_of<ImageError>([&] { read_png(text); });
    EXPECT_EQ(what, text.string() + ": not a PNG file") << what;

    what = error_of<ImageError>([&] { read_png(dir); });  // a directory
    EXPECT_EQ(what.rfind(dir.string() + ": ", 0), 0u) << what;
}

TEST_F(PngTest, RgbaDropsAlpha) {
    const fs::path p = dir / "rgba.png";
    ASSERT_TRUE(write_raw_png(p, 2, 1, PNG_COLOR_TYPE_RGB_ALPHA, 8, {{10, 20, 30, 0, 200, 100, 50, 255}}));
    EXPECT_EQ(read_png(p).rgb, (std::vector<std::uint8_t>{10, 20, 30, 200, 100, 50}));
}

TEST_F(PngTest, GrayIsReplicated) {
    const fs::path p8 = dir / "gray8.png", p1 = dir / "gray1.png", p16 = dir / "gray_alpha16.png";
    ASSERT_TRUE(write_raw_png(p8, 3, 1, PNG_COLOR_TYPE_GRAY, 8, {{0, 77, 255}}));
    EXPECT_EQ(read_png(p8).rgb, (std::vector<std::uint8_t>{0, 0, 0, 77, 77, 77, 255, 255, 255}));
    ASSERT_TRUE(write_raw_png(p1, 4, 1, PNG_COLOR_TYPE_GRAY, 1, {{0b10100000}}));
    EXPECT_EQ(read_png(p1).rgb, (std::vector<std::uint8_t>{255, 255, 255, 0, 0, 0, 255, 255, 255, 0, 0, 0}));
    // 16-bit samples are big-endian; 0xABCD scales to round(43981 * 255 / 65535) = 171.
    ASSERT_TRUE(write_raw_png(p16, 1, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 16, {{0xAB, 0xCD, 0x12, 0x34}}));
    EXPECT_EQ(read_png(p16).rgb, (std::vector<std::uint8_t>{171, 171, 171}));
}

TEST_F(PngTest, SixteenBitRgbIsScaled) {
    const fs::path p = dir / "rgb16.png";
    ASSERT_TRUE(write_raw_png(p, 1, 1, PNG_COLOR_TYPE_RGB, 16, {{0xFF, 0xFF, 0x00, 0x00, 0x80, 0x80}}));
    EXPECT_EQ(read_png(p).rgb, (std::vector<std::uint8_t>{255, 0, 128}));
}

TEST_F(PngTest, PaletteIsExpandedAndItsTransparencyDropped) {
    const fs::path p = dir / "palette.png";
    ASSERT_TRUE(write_raw_png(p, 3, 2, PNG_COLOR_TYPE_PALETTE, 4, {{0x01, 0x10}, {0x11, 0x00}},
                              {{1, 2, 3}, {250, 0, 7}}, {0}));
    const Image im = read_png(p);
    ASSERT_EQ(im.width, 3);
    ASSERT_EQ(im.height, 2);
    EXPECT_EQ(im.rgb, (std::vector<std::uint8_t>{1, 2, 3, 250, 0, 7, 250, 0, 7, 250, 0, 7, 250, 0, 7, 1, 2, 3}));
}

TEST_F(PngTest, InterlacedIsReassembled) {
    const Image im = pattern(13, 11);
    std::vector<std::vector<png_byte>> rows;
    for (int y = 0; y < im.height; ++y) rows.emplace_back(im.pixel(0, y), im.pixel(0, y) + 3 * im.width);
    const fs::path p = dir / "adam7.png";
    ASSERT_TRUE(write_raw_png(p, im.width, im.height, PNG_COLOR_TYPE_RGB, 8, rows, {}, {}, true));
    EXPECT_EQ(read_png(p).rgb, im.rgb);
}
