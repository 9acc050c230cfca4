// Mp4Writer: H.264 yuv420p BT.709 MP4 checked by decoding it back (video_probe.hpp) and, where
// installed, with the ffprobe/ffmpeg command-line tools.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "encode/mp4.hpp"
#include "encode/rgb_to_yuv.hpp"
#include "video_probe.hpp"

using opendraw::Image;
using opendraw::Mp4Settings;
using opendraw::Mp4Position;
using opendraw::Mp4Writer;
using opendraw::testing::decode_frame_rgb;
using opendraw::testing::probe_video;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 320, kH = 180, kFps = 24, kFrames = 48;

// Flat blocks inside a moving gradient: grey is matrix-independent (checks the range), the green
// is where BT.601 and BT.709 disagree most (checks the matrix).
struct Block {
    int x0, y0, size;
    std::uint8_t r, g, b;
};
constexpr Block kGrey{16, 16, 64, 128, 128, 128};
constexpr Block kGreen{240, 16, 64, 40, 200, 60};

Image synthetic_frame(int i) {
    Image img(kW, kH);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            std::uint8_t* p = img.pixel(x, y);
            p[0] = static_cast<std::uint8_t>((x + 4 * i) & 255);
            p[1] = static_cast<std::uint8_t>((y * 255) / (kH - 1));
            p[2] = static_cast<std::uint8_t>((x + y + 8 * i) & 255);
        }
    for (const Block& b : {kGrey, kGreen})
        for (int y = b.y0; y < b.y0 + b.size; ++y)
            for (int x = b.x0; x < b.x0 + b.size; ++x) {
                std::uint8_t* p = img.pixel(x, y);
                p[0] = b.r, p[1] = b.g, p[2] = b.b;
            }
    return img;
}

void encode(const fs::path& path, int frames, bool finish = true) {
    Mp4Writer w(path, Mp4Settings{kW, kH, kFps});
    for (int i = 0; i < frames; ++i) w.add_frame(synthetic_frame(i));
    if (finish) w.finish();
}

// Largest channel deviation from the block colour, 8 px inside its edges (away from chroma bleed).
int max_block_error(const Image& img, const Block& b) {
    int worst = 0;
    for (int y = b.y0 + 8; y < b.y0 + b.size - 8; ++y)
        for (int x = b.x0 + 8; x < b.x0 + b.size - 8; ++x) {
            const std::uint8_t* p = img.pixel(x, y);
            worst = std::max({worst, std::abs(p[0] - b.r), std::abs(p[1] - b.g), std::abs(p[2] - b.b)});
        }
    return worst;
}

std::string command_output(const std::string& cmd) {
    std::string out;
    FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
    if (!pipe) return "popen failed";
    char buf[256];
    while (std::fgets(buf, sizeof buf, pipe)) out += buf;
    pclose(pipe);
    return out;
}

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

class Mp4Test : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = opendraw::testing::scratch_dir("mp4");
        // Neither the suffix nor a ':' may matter: the muxer is forced and the name is not a URL.
        movie_ = dir_ / "out:1.mp4.partial";
        encode(movie_, kFrames);
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }
    static fs::path dir_, movie_;
};
fs::path Mp4Test::dir_, Mp4Test::movie_;

TEST_F(Mp4Test, DecodesAsH264Yuv420pBt709WithExactDuration) {
    const auto info = probe_video(movie_.string());
    EXPECT_EQ(info.codec, "h264");
    EXPECT_EQ(info.width, kW);
    EXPECT_EQ(info.height, kH);
    EXPECT_EQ(info.pix_fmt, "yuv420p");
    EXPECT_EQ(info.frames, kFrames);
    EXPECT_NEAR(info.duration_s, 2.0, 1e-3);
    EXPECT_EQ(info.color_primaries, "bt709");
    EXPECT_EQ(info.color_trc, "bt709");
    EXPECT_EQ(info.color_space, "bt709");
    EXPECT_EQ(info.color_range, "tv");
}

TEST_F(Mp4Test, CommandLineToolsAgree) {
    if (!fs::exists("/usr/bin/ffprobe") || !fs::exists("/usr/bin/ffmpeg")) GTEST_SKIP() << "ffmpeg tools not installed";
    const std::string file = "'" + movie_.string() + "'";
    EXPECT_EQ(command_output("/usr/bin/ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                             "stream=codec_name,pix_fmt,nb_read_frames,color_primaries -of csv=p=0 " + file),
              "h264,yuv420p,bt709,48\n");
    EXPECT_EQ(command_output("/usr/bin/ffprobe -v error -show_entries format=duration -of csv=p=0 " + file),
              "2.000000\n");
    EXPECT_EQ(command_output("/usr/bin/ffmpeg -nostdin -v error -i " + file + " -f null -"), "");
}

// Top-level MP4 box types in file order (32-bit sizes suffice for test movies).
std::vector<std::string> top_level_boxes(const std::string& bytes) {
    std::vector<std::string> types;
    for (std::size_t at = 0; at + 8 <= bytes.size();) {
        const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + at);
        const std::size_t size = std::size_t{p[0]} << 24 | std::size_t{p[1]} << 16 | std::size_t{p[2]} << 8 | p[3];
        types.push_back(bytes.substr(at + 4, 4));
        if (size < 8) break;
        at += size;
    }
    return types;
}

// faststart: the index precedes the media data, so players can start before the download ends.
TEST_F(Mp4Test, MoovBoxPrecedesMdat) {
    const auto boxes = top_level_boxes(read_bytes(movie_));
    const auto moov = std::find(boxes.begin(), boxes.end(), "moov"), mdat = std::find(boxes.begin(), boxes.end(), "mdat");
    ASSERT_NE(moov, boxes.end());
    ASSERT_NE(mdat, boxes.end());
    EXPECT_LT(moov, mdat);
}

TEST_F(Mp4Test, ColoursSurviveWithTheBt709Matrix) {
    const Image bt709 = decode_frame_rgb(movie_.string(), 20);
    ASSERT_EQ(bt709.width, kW);
    EXPECT_LE(max_block_error(bt709, kGrey), 3);
    EXPECT_LE(max_block_error(bt709, kGreen), 3);
    // Decoding as BT.601 visibly shifts the green: the encoder really used BT.709.
    EXPECT_GT(max_block_error(decode_frame_rgb(movie_.string(), 20, SWS_CS_ITU601), kGreen), 15);
}

// The converter against BT.709's definition (ITU-R BT.709-6 items 3.2-3.5, limited range) in
// doubles: within one code value (the fixed point's rounding can land on the other side of a half).
TEST(RgbToYuv, MatchesTheBt709DefinitionWithinOneCodeValue) {
    const int w = 64, h = 32;
    Image img(w, h);
    std::uint32_t state = 12345;  // every byte pattern, not only smooth ones
    for (std::uint8_t& c : img.rgb) c = static_cast<std::uint8_t>((state = state * 1664525u + 1013904223u) >> 24);
    std::vector<std::uint8_t> y(w * h), u(w * h / 4), v(w * h / 4);
    opendraw::rgb_to_yuv420_bt709(img, {y.data(), u.data(), v.data(), w, w / 2});
    const double kr = 0.2126, kb = 0.0722, kg = 1 - kr - kb;
    auto luma = [&](double r, double g, double b) { return kr * r + kg * g + kb * b; };
    int worst = 0;
    for (int row = 0; row < h; ++row)
        for (int x = 0; x < w; ++x) {
            const std::uint8_t* p = img.pixel(x, row);
            const double expected = 16 + 219 * luma(p[0], p[1], p[2]) / 255;
            worst = std::max(worst, static_cast<int>(std::ceil(std::abs(y[row * w + x] - expected) - 0.5)));
        }
    for (int row = 0; row < h / 2; ++row)
        for (int x = 0; x < w / 2; ++x) {
            double m[3] = {0, 0, 0};
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx)
                    for (int c = 0; c < 3; ++c) m[c] += img.pixel(2 * x + dx, 2 * row + dy)[c] / 4.0;
            const double lm = luma(m[0], m[1], m[2]);
            const double cb = 128 + 224 * (m[2] - lm) / (2 * (1 - kb)) / 255, cr = 128 + 224 * (m[0] - lm) / (2 * (1 - kr)) / 255;
            worst = std::max(worst, static_cast<int>(std::ceil(std::abs(u[row * w / 2 + x] - cb) - 0.5)));
            worst = std::max(worst, static_cast<int>(std::ceil(std::abs(v[row * w / 2 + x] - cr) - 0.5)));
        }
    EXPECT_LE(worst, 1);
}

TEST(RgbToYuv, BlackWhiteAndTheRedPrimaryLandOnTheirCodes) {
    const std::uint8_t colours[3][3] = {{0, 0, 0}, {255, 255, 255}, {255, 0, 0}};
    // BT.709 limited range: black (16, 128, 128), white (235, 128, 128), red (63, 102, 240).
    const int expected[3][3] = {{16, 128, 128}, {235, 128, 128}, {63, 102, 240}};
    for (int k = 0; k < 3; ++k) {
        Image img(2, 2);
        for (int i = 0; i < 4; ++i) std::memcpy(img.rgb.data() + 3 * i, colours[k], 3);
        std::uint8_t y[4], u, v;
        opendraw::rgb_to_yuv420_bt709(img, {y, &u, &v, 2, 1});
        EXPECT_EQ(y[0], expected[k][0]) << k;
        EXPECT_EQ(y[3], expected[k][0]) << k;
        EXPECT_EQ(u, expected[k][1]) << k;
        EXPECT_EQ(v, expected[k][2]) << k;
    }
}

// While alive, allocations come from recycled memory full of junk, as in a process that has been
// running a while: fresh pages are zero and hide reads of uninitialised memory. glibc specific:
// freeing a 4 MiB mapping lifts the mmap threshold above the encoder's buffers (so they come from
// the heap and are recycled), and the fence keeps the freed junk from merging into the top of the
// heap and being trimmed away.
class DirtyHeap {
public:
    DirtyHeap() {
        std::free(junk(std::size_t{4} << 20));
        std::vector<void*> blocks;
        for (int i = 0; i < 24; ++i) blocks.push_back(junk(std::size_t{1} << 20));
        fence_ = junk(64);
        for (void* p : blocks) std::free(p);
    }
    ~DirtyHeap() { std::free(fence_); }
    DirtyHeap(const DirtyHeap&) = delete;
    DirtyHeap& operator=(const DirtyHeap&) = delete;

private:
    static void* junk(std::size_t size) {
        void* p = std::malloc(size);
        std::memset(p, 0xA5, size);
        asm volatile("" : : "r"(p) : "memory");  // the compiler must not drop the unused block
        return p;
    }
    void* fence_ = nullptr;
};

// x264's AVX-512 MB-tree code reads uninitialised memory (see mp4.cpp). Without DirtyHeap this only
// failed when other suites had dirtied the heap first (--gtest_filter='ImageDiff*:Mp4.*').
TEST(Mp4, SameInputGivesIdenticalBytes) {
    const auto dir = opendraw::testing::scratch_dir("mp4_det");
    const DirtyHeap dirty;  // the first encoder gets the junk, the second what the first left behind
    encode(dir / "a.mp4", 12);
    encode(dir / "b.mp4", 12);
    EXPECT_EQ(read_bytes(dir / "a.mp4"), read_bytes(dir / "b.mp4"));
    fs::remove_all(dir);
}

TEST(Mp4, BadSettingsAreRejectedBeforeCreatingTheFile) {
    const auto dir = opendraw::testing::scratch_dir("mp4_bad");
    const auto path = dir / "x.mp4";
    EXPECT_THROW(Mp4Writer(path, Mp4Settings{321, 180, 24}), std::invalid_argument);
    EXPECT_THROW(Mp4Writer(path, Mp4Settings{320, 181, 24}), std::invalid_argument);
    EXPECT_THROW(Mp4Writer(path, Mp4Settings{0, 180, 24}), std::invalid_argument);
    EXPECT_THROW(Mp4Writer(path, Mp4Settings{320, 180, 0}), std::invalid_argument);
    EXPECT_THROW(Mp4Writer(path, Mp4Settings{320, 180, 24, "veryfast", 52}), std::invalid_argument);
    Mp4Settings bad_preset{320, 180, 24};
    bad_preset.preset = "warpspeed";
    EXPECT_THROW(Mp4Writer(path, bad_preset), std::runtime_error);
    EXPECT_FALSE(fs::exists(path));
    fs::remove_all(dir);
}

TEST(Mp4, UnwritablePathNamesThePath) {
    const std::string path = "/nonexistent_dir_opendraw/out.mp4";
    try {
        Mp4Writer w(path, Mp4Settings{kW, kH, kFps});
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
    }
}

TEST(Mp4, WrongFrameSizeThrowsAndFinishIsIdempotent) {
    const auto dir = opendraw::testing::scratch_dir("mp4_size");
    Mp4Writer w(dir / "x.mp4", Mp4Settings{kW, kH, kFps});
    EXPECT_THROW(w.add_frame(Image(kW + 2, kH)), std::invalid_argument);
    w.add_frame(synthetic_frame(0));
    w.add_frame(synthetic_frame(1));
    EXPECT_EQ(w.frames_written(), 2);
    w.finish();
    w.finish();
    EXPECT_THROW(w.add_frame(synthetic_frame(2)), std::logic_error);
    EXPECT_EQ(probe_video((dir / "x.mp4").string()).frames, 2);
    fs::remove_all(dir);
}

// Observed (FFmpeg 5.1): without the trailer the file is ftyp, free and an mdat whose size field is
// still 0, with no moov box; avformat_open_input fails with "Invalid data found when processing
// input" (the demuxer logs "moov atom not found"). Frames still in x264's lookahead are lost.
// Without finish() no MP4 appears: the encoded frames stay in the packets file, which a resumed
// writer continues.
TEST(Mp4, DestroyedWithoutFinishWritesNoMovie) {
    const auto dir = opendraw::testing::scratch_dir("mp4_abort");
    const auto path = dir / "x.mp4.partial";
    encode(path, kFrames, /*finish=*/false);
    EXPECT_FALSE(fs::exists(path));
    ASSERT_TRUE(fs::exists(path.string() + ".packets"));
    EXPECT_GT(fs::file_size(path.string() + ".packets"), 0u);
    fs::remove_all(dir);
}

// A movie encoded in segments, stopped after a segment and resumed from that segment's end,
// is the same file as one encoded in one go.
TEST(Mp4, ResumedAtASegmentIsTheSameMovie) {
    const auto dir = opendraw::testing::scratch_dir("mp4_resume");
    Mp4Settings s{kW, kH, kFps};
    s.segment_frames = 8;
    {
        Mp4Writer w(dir / "a.mp4", s);
        for (int i = 0; i < 21; ++i) w.add_frame(synthetic_frame(i));
        w.finish();
    }
    Mp4Position at;
    {
        Mp4Writer w(dir / "b.mp4", s);
        for (int i = 0; i < 13; ++i) w.add_frame(synthetic_frame(i));  // 5 frames into the second segment
        at = w.segment_start();
    }
    EXPECT_EQ(at.frames, 8);
    {
        Mp4Writer w(dir / "b.mp4", s, &at);
        for (int i = 8; i < 21; ++i) w.add_frame(synthetic_frame(i));
        w.finish();
    }
    EXPECT_EQ(read_bytes(dir / "a.mp4"), read_bytes(dir / "b.mp4"));
    EXPECT_EQ(probe_video((dir / "b.mp4").string()).frames, 21);
    fs::remove_all(dir);
}

}  // namespace
