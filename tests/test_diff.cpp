// The visual-regression metric (compare_images) and `opendraw diff`: sub-pixel edge motion and a few
// levels of colour pass, features that appear, vanish or change colour fail; exit codes 0/1/2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/image_diff.hpp"
#include "cli_helpers.hpp"
#include "encode/png.hpp"

using namespace opendraw;
namespace fs = std::filesystem;

namespace {

struct Rgb {
    int r, g, b;
};
constexpr Rgb kLeft{230, 220, 200}, kRight{20, 40, 90}, kBlock{250, 250, 0};

void paint(Image& im, int x0, int y0, int x1, int y1, Rgb c) {
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            std::uint8_t* p = im.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(c.r);
            p[1] = static_cast<std::uint8_t>(c.g);
            p[2] = static_cast<std::uint8_t>(c.b);
        }
}

Image filled(int w, int h, Rgb c) {
    Image im(w, h);
    paint(im, 0, 0, w, h, c);
    return im;
}

// A smooth background, so that matching is not just "same flat colour".
Image gradient(int w, int h) {
    Image im(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) paint(im, x, y, x + 1, y + 1, {x % 256, (2 * y) % 256, 128});
    return im;
}

// kLeft left of x = edge, kRight right of it, blended over `ramp` pixels as an anti-aliasing
// rasteriser would (ramp = 1 is the box-filtered hard edge).
Image edge_image(int w, int h, double edge, double ramp) {
    Image im(w, h);
    for (int x = 0; x < w; ++x) {
        const double c = std::clamp((edge - (x + 0.5)) / ramp + 0.5, 0.0, 1.0);
        const auto mix = [c](int l, int r) { return static_cast<int>(std::lround(c * l + (1 - c) * r)); };
        paint(im, x, 0, x + 1, h, {mix(kLeft.r, kRight.r), mix(kLeft.g, kRight.g), mix(kLeft.b, kRight.b)});
    }
    return im;
}

bool is_magenta(const Image& im, int x, int y) {
    const std::uint8_t* p = im.pixel(x, y);
    return p[0] == 255 && p[1] == 0 && p[2] == 255;
}

// Whether any pixel of `other` in the 3x3 neighbourhood of (x, y) is within `t` of im's (x, y).
bool plain_neighbour_within(const Image& im, const Image& other, int x, int y, int t) {
    const std::uint8_t* p = im.pixel(x, y);
    for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, other.height - 1); ++ny)
        for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, other.width - 1); ++nx) {
            const std::uint8_t* q = other.pixel(nx, ny);
            if (std::abs(p[0] - q[0]) <= t && std::abs(p[1] - q[1]) <= t && std::abs(p[2] - q[2]) <= t) return true;
        }
    return false;
}

}  // namespace

TEST(ImageDiff, IdenticalImagesDifferNowhere) {
    const Image a = gradient(200, 100);
    const DiffResult r = compare_images(a, a);
    EXPECT_EQ(r.metric, 0.0);
    EXPECT_EQ(r.differing_pixels, 0);
    EXPECT_EQ(r.total_pixels, 20000);
    ASSERT_EQ(r.diff_image.width, 200);
    ASSERT_EQ(r.diff_image.height, 100);
    // A dimmed to a quarter of its luma, in grey.
    const std::uint8_t* p = r.diff_image.pixel(150, 80);
    EXPECT_EQ(p[0], p[1]);
    EXPECT_EQ(p[1], p[2]);
    EXPECT_NEAR(p[0], (0.299 * 150 + 0.587 * 160 + 0.114 * 128) / 4, 0.51);
}

TEST(ImageDiff, GradientEdgeShiftedByOnePixelPasses) {
    const Image a = edge_image(200, 100, 100, 3), b = edge_image(200, 100, 101, 3);
    ASSERT_GT(std::abs(a.pixel(100, 0)[0] - b.pixel(100, 0)[0]), kDefaultChannelThreshold);  // not trivially equal
    EXPECT_EQ(compare_images(a, b).differing_pixels, 0);
}

// The reason for matching blends of neighbours: after a 0.3-pixel shift the edge pixel's colour
// exists nowhere in the other image's neighbourhood, yet this is exactly the motion to tolerate.
TEST(ImageDiff, SubPixelEdgeShiftPasses) {
    const Image a = edge_image(200, 100, 100.7, 1), b = edge_image(200, 100, 100.4, 1);
    ASSERT_FALSE(plain_neighbour_within(a, b, 100, 50, kDefaultChannelThreshold));
    ASSERT_FALSE(plain_neighbour_within(b, a, 100, 50, kDefaultChannelThreshold));
    EXPECT_EQ(compare_images(a, b).differing_pixels, 0);
}

TEST(ImageDiff, EdgeShiftedByTwoPixelsFails) {
    const Image a = edge_image(200, 100, 100, 1), b = edge_image(200, 100, 102, 1);
    const DiffResult r = compare_images(a, b);
    EXPECT_EQ(r.differing_pixels, 2 * 100);  // columns 100 (A fails) and 101 (B fails)
    for (int y = 0; y < 100; ++y) EXPECT_TRUE(is_magenta(r.diff_image, 100, y) && is_magenta(r.diff_image, 101, y));
}

TEST(ImageDiff, VanishedOnePixelLineIsDetected) {
    Image a = filled(200, 100, kRight);
    const Image b = a;
    paint(a, 0, 50, 200, 51, kLeft);
    const DiffResult r = compare_images(a, b);
    EXPECT_EQ(r.differing_pixels, 200);
    EXPECT_DOUBLE_EQ(r.metric, 1.0);
    EXPECT_EQ(compare_images(b, a).differing_pixels, 200);  // and symmetrically, an added line
}

TEST(ImageDiff, WrongColourBlockIsDetected) {
    const Image a = gradient(200, 100);
    Image b = a;
    paint(b, 50, 30, 70, 50, kBlock);
    const DiffResult r = compare_images(a, b);
    EXPECT_EQ(r.differing_pixels, 400);
    EXPECT_DOUBLE_EQ(r.metric, 2.0);
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 200; ++x)
            ASSERT_EQ(is_magenta(r.diff_image, x, y), x >= 50 && x < 70 && y >= 30 && y < 50) << x << "," << y;
}

TEST(ImageDiff, ChannelThreshold) {
    const Image a = filled(50, 40, {100, 100, 100});
    EXPECT_EQ(compare_images(a, filled(50, 40, {100, 124, 100})).differing_pixels, 0);
    EXPECT_EQ(compare_images(a, filled(50, 40, {76, 100, 100})).differing_pixels, 0);
    EXPECT_EQ(compare_images(a, filled(50, 40, {100, 100, 125})).differing_pixels, 2000);
    EXPECT_EQ(compare_images(a, filled(50, 40, {100, 100, 125}), 25).differing_pixels, 0);
    EXPECT_EQ(compare_images(a, filled(50, 40, {100, 100, 101}), 0).differing_pixels, 2000);
    EXPECT_THROW(compare_images(a, a, 256), std::invalid_argument);
    EXPECT_THROW(compare_images(a, a, -1), std::invalid_argument);
}

TEST(ImageDiff, SizeMismatchThrows) {
    EXPECT_THROW(compare_images(Image(640, 360), Image(640, 362)), ImageError);
    EXPECT_THROW(compare_images(Image(640, 360), Image(360, 640)), ImageError);
}

namespace {

class DiffCli : public ::testing::Test {
protected:
    fs::path dir = opendraw::testing::scratch_dir("diff");
    void SetUp() override {
        const Image a = gradient(200, 100);
        Image b = a;
        paint(b, 50, 30, 70, 50, kBlock);
        write_png(dir / "a.png", a);
        write_png(dir / "a2.png", a);
        write_png(dir / "b.png", b);
        write_png(dir / "c.png", gradient(200, 101));
        opendraw::testing::write_text(dir / "bad.png", "not a png\n");
    }
    void TearDown() override { fs::remove_all(dir); }
    opendraw::testing::CommandResult diff(const std::string& args) {
        return opendraw::testing::run_opendraw(dir, "diff " + args);
    }
    // An exit-2 case: one line naming `must_contain`, and no diff image.
    void expect_refused(const std::string& args, const std::string& must_contain) {
        const auto r = diff(args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(must_contain), std::string::npos) << args << "\n" << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
        EXPECT_FALSE(fs::exists(dir / "d.png")) << args;
        EXPECT_FALSE(fs::exists(dir / "d.png.partial")) << args;
    }
};

}  // namespace

TEST_F(DiffCli, IdenticalImagesExitZero) {
    const auto r = diff("a.png a2.png");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output,
              "diff: 0.0000% of pixels differ (0 of 20000; channel threshold 24, one-pixel neighbourhood); "
              "tolerance 0.1%\n");
}

TEST_F(DiffCli, DifferentImagesExitOneAndWriteTheDiffImage) {
    const auto r = diff("a.png b.png --out d.png");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(r.output,
              "diff: 2.0000% of pixels differ (400 of 20000; channel threshold 24, one-pixel neighbourhood); "
              "tolerance 0.1%\n");
    const Image d = read_png(dir / "d.png");
    ASSERT_EQ(d.width, 200);
    ASSERT_EQ(d.height, 100);
    long magenta = 0;
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 200; ++x) {
            const bool in_block = x >= 50 && x < 70 && y >= 30 && y < 50;
            EXPECT_EQ(is_magenta(d, x, y), in_block) << x << "," << y;
            magenta += in_block;
        }
    EXPECT_EQ(magenta, 400);
}

TEST_F(DiffCli, ToleranceAndThresholdOptions) {
    auto r = diff("--tolerance 2 a.png b.png");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("; tolerance 2%\n"), std::string::npos) << r.output;
    EXPECT_EQ(diff("a.png b.png --tolerance 1.99").exit_code, 1);
    r = diff("a.png b.png --threshold 255");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("(0 of 20000; channel threshold 255,"), std::string::npos) << r.output;
}

TEST_F(DiffCli, UnreadableInputExitsTwo) {
    expect_refused("a.png missing.png --out d.png", "missing.png");
    expect_refused("bad.png a.png --out d.png", "bad.png: not a PNG file");
}

TEST_F(DiffCli, SizeMismatchExitsTwo) { expect_refused("a.png c.png --out d.png", "a.png is 200x100, c.png is 200x101"); }

TEST_F(DiffCli, BadFlagsExitTwo) {
    expect_refused("a.png b.png --out d.png --tolerance -1", "--tolerance '-1'");
    expect_refused("a.png b.png --out d.png --tolerance abc", "--tolerance 'abc'");
    expect_refused("a.png b.png --out d.png --tolerance nan", "--tolerance 'nan'");
    expect_refused("a.png b.png --tolerance --out d.png", "--tolerance requires a value");
    expect_refused("a.png b.png --out d.png --threshold 256", "--threshold '256'");
    expect_refused("a.png b.png --out d.png --threshold 2.5", "--threshold '2.5'");
    expect_refused("a.png b.png --out d.png --frobnicate", "unknown option '--frobnicate'");
    expect_refused("a.png b.png c.png --out d.png", "unexpected argument 'c.png'");
    expect_refused("a.png --out d.png", "expected two PNG files or two folders");
    expect_refused("a.png b.png --out", "--out requires a value");
}

// Two folders: frames matched by relative path; a changed, a missing and an extra frame fail and
// are listed worst first in the report, which replaces only an earlier report.
TEST_F(DiffCli, FoldersAreComparedFrameByFrameWithAReport) {
    const Image a = gradient(200, 100);
    Image changed = a;
    paint(changed, 50, 30, 70, 50, kBlock);   // 2 % of the pixels
    Image slightly = a;
    paint(slightly, 10, 10, 14, 15, kBlock);  // 0.1 %: within the default tolerance
    for (const char* d : {"A/frames", "B/frames"}) fs::create_directories(dir / d);
    write_png(dir / "A/frames/f0.png", a), write_png(dir / "B/frames/f0.png", a);
    write_png(dir / "A/frames/f1.png", a), write_png(dir / "B/frames/f1.png", changed);
    write_png(dir / "A/frames/f2.png", a), write_png(dir / "B/frames/f2.png", slightly);
    write_png(dir / "A/gone.png", a), write_png(dir / "B/new.png", a);
    write_png(dir / "A/big.png", a), write_png(dir / "B/big.png", gradient(200, 101));

    auto r = diff("A B --out report --worst 2");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("frames/f1.png: differs, 2.0000% of pixels\n"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("gone.png: missing in B\n"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("new.png: only in B\n"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("big.png: size differs (200x100 against 200x101)\n"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("diff: 4 of 6 frames fail"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("f0.png"), std::string::npos) << r.output;  // passes are not listed
    const std::string html = opendraw::testing::read_text(dir / "report/index.html");
    // The worst compared frame first, shown as A, B and diff; the 0.1 % one second.
    const auto first = html.find("<h3 class=\"fail\">frames/f1.png: 2.0000 %");
    ASSERT_NE(first, std::string::npos) << html;
    EXPECT_LT(first, html.find("<h3>frames/f2.png: 0.1000 % (pass)"));
    EXPECT_EQ(html.find("<h3>frames/f0.png"), std::string::npos);  // --worst 2
    for (const char* f : {"report/a/001.png", "report/b/001.png", "report/diff/001.png", "report/diff/002.png"})
        EXPECT_TRUE(fs::exists(dir / f)) << f;
    EXPECT_FALSE(fs::exists(dir / "report/diff/003.png"));
    EXPECT_EQ(read_png(dir / "report/b/001.png").rgb, changed.rgb);
    EXPECT_NE(html.find("<td>gone.png</td><td>missing in B</td>"), std::string::npos) << html;
    EXPECT_NE(html.find("<td>frames/f0.png</td><td>pass</td><td>0</td><td>20000</td>"), std::string::npos) << html;

    // Identical folders pass; the earlier report is replaced.
    r = diff("A A --out report");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("diff: 0 of 5 frames fail"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "report.partial"));
    EXPECT_NE(opendraw::testing::read_text(dir / "report/index.html").find("0 of 5 frames fail"), std::string::npos);

    // A folder that is not a report is never replaced; a folder against a file is refused.
    fs::create_directories(dir / "mine");
    opendraw::testing::write_text(dir / "mine/notes.txt", "keep\n");
    expect_refused("A B --out mine", "mine exists and is not an opendraw diff report");
    EXPECT_EQ(opendraw::testing::read_text(dir / "mine/notes.txt"), "keep\n");
    expect_refused("A a.png", "A is a folder and a.png a file");
    expect_refused("a.png b.png --worst 3", "--worst applies to two folders only");
    expect_refused("A B --worst -1", "--worst '-1'");
}
