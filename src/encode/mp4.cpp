#include "encode/mp4.hpp"

#include "encode/rgb_to_yuv.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/cpu.h>
#include <libavutil/opt.h>
}

namespace opendraw {

namespace {

std::string av_error_text(int err) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(err, buf, sizeof buf);
    return buf;
}

struct CodecContextDeleter {
    void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
    void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
    void operator()(AVPacket* p) const { av_packet_free(&p); }
};
// Closing the file here, not in finish(), is what makes the no-trailer path of the destructor work.
struct OutputContextDeleter {
    void operator()(AVFormatContext* f) const {
        if (!(f->oformat->flags & AVFMT_NOFILE)) avio_closep(&f->pb);
        avformat_free_context(f);
    }
};

}  // namespace

struct Mp4Writer::Impl {
    std::string path, packets_path;
    Mp4Settings settings;
    int segment_frames = 0;
    const AVCodec* codec = nullptr;
    std::unique_ptr<AVCodecContext, CodecContextDeleter> encoder;  // of the open segment, if any
    AVCodecParameters* parameters = nullptr;                       // the stream's, from the first encoder
    std::unique_ptr<AVFrame, FrameDeleter> frame;  // yuv420p, fed to the encoder
    std::unique_ptr<AVPacket, PacketDeleter> packet;
    std::FILE* packets = nullptr;  // the encoded segments, muxed into the MP4 by finish()
    long frames = 0;
    Mp4Position segment_start;
    bool finished = false;

    ~Impl() {
        if (packets) std::fclose(packets);
        avcodec_parameters_free(&parameters);
    }

    [[noreturn]] void fail(const std::string& what, int err) const {
        throw std::runtime_error("mp4 '" + path + "': " + what + ": " + av_error_text(err));
    }
    void check(int err, const std::string& what) const {
        if (err < 0) fail(what, err);
    }

    void open_encoder() {
        encoder.reset(avcodec_alloc_context3(codec));
        if (!encoder) fail("allocating the encoder", AVERROR(ENOMEM));
        AVCodecContext* enc = encoder.get();
        enc->width = settings.width;
        enc->height = settings.height;
        enc->time_base = AVRational{1, settings.fps};
        enc->framerate = AVRational{settings.fps, 1};
        enc->pix_fmt = AV_PIX_FMT_YUV420P;
        enc->color_primaries = AVCOL_PRI_BT709;
        enc->color_trc = AVCOL_TRC_BT709;
        enc->colorspace = AVCOL_SPC_BT709;
        enc->color_range = AVCOL_RANGE_MPEG;
        enc->thread_count = settings.threads;
        if (segment_frames > 0) enc->gop_size = segment_frames;
        enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;  // MP4 keeps SPS and PPS in the header
        check(av_opt_set(enc->priv_data, "preset", settings.preset.c_str(), 0), "setting preset " + settings.preset);
        check(av_opt_set_double(enc->priv_data, "crf", settings.crf, 0), "setting crf " + std::to_string(settings.crf));
        // Reproducible bytes: x264's AVX-512 MB-tree kernels (x264 0.164 mbtree_propagate_cost and
        // mbtree_propagate_list, mc-a2.asm) take a macroblock row 16 and 8 at a time with no tail mask,
        // and the lanes past the row end come from lookahead buffers x264 never initialises (the
        // propagate costs of non-reference B-frames beyond the first row, the padding after the last
        // row). When the width in macroblocks is not a multiple of 8 (320 px = 20 MBs) those lanes are
        // scattered into the reference frames' costs, so stale heap bytes steer the rate control and
        // the same frames encode differently depending on what the process allocated before. The SSE
        // and AVX2 versions ignore the tail lanes, so on AVX-512 machines x264 is capped at AVX2 (every
        // AVX-512 CPU also has what x264's "AVX2" level needs: AVX2, FMA3, BMI1/2, LZCNT).
        if (av_get_cpu_flags() & AV_CPU_FLAG_AVX512)
            check(av_opt_set(enc->priv_data, "x264-params", "asm=AVX2", 0), "limiting libx264 to AVX2");
        // An unknown preset only surfaces here; no file is written yet.
        check(avcodec_open2(enc, codec, nullptr), "opening libx264 (preset " + settings.preset + ")");
        if (!parameters) {
            parameters = avcodec_parameters_alloc();
            if (!parameters) fail("allocating the stream parameters", AVERROR(ENOMEM));
            check(avcodec_parameters_from_context(parameters, enc), "copying the stream parameters");
        }
    }

    // Appends every packet the encoder has ready to the packets file; after a null frame that is
    // all of them. Record: pts, dts (encoder ticks), flags, size, data.
    void write_packets() {
        for (;;) {
            int err = avcodec_receive_packet(encoder.get(), packet.get());
            if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) return;
            check(err, "encoding");
            const std::int64_t head[2] = {packet->pts, packet->dts};
            const std::int32_t tail[2] = {packet->flags, packet->size};
            const bool ok = std::fwrite(head, sizeof head, 1, packets) == 1 && std::fwrite(tail, sizeof tail, 1, packets) == 1 &&
                            std::fwrite(packet->data, 1, static_cast<std::size_t>(packet->size), packets) ==
                                static_cast<std::size_t>(packet->size);
            av_packet_unref(packet.get());
            if (!ok) throw std::runtime_error("mp4 '" + packets_path + "': write failed");
        }
    }

    // Ends the open segment: its last packets to the file, which is then complete up to here.
    void close_segment() {
        if (!encoder) return;
        check(avcodec_send_frame(encoder.get(), nullptr), "flushing the encoder");
        write_packets();
        encoder.reset();
        if (std::fflush(packets) != 0) throw std::runtime_error("mp4 '" + packets_path + "': write failed");
        segment_start = Mp4Position{frames, std::ftell(packets)};
    }

    // The MP4 from the packets file: moov first (faststart), frame i at pts i in 1/fps.
    void mux() {
        if (!parameters) open_encoder();  // a movie resumed at its last segment's end: the header only
        encoder.reset();
        const std::string url = "file:" + path;  // "file:" keeps a ':' in the name from being a protocol
        AVFormatContext* raw = nullptr;
        check(avformat_alloc_output_context2(&raw, nullptr, "mp4", url.c_str()), "creating the MP4 muxer");
        const std::unique_ptr<AVFormatContext, OutputContextDeleter> format(raw);
        AVStream* stream = avformat_new_stream(raw, nullptr);
        if (!stream) fail("adding the video stream", AVERROR(ENOMEM));
        check(avcodec_parameters_copy(stream->codecpar, parameters), "copying the stream parameters");
        const AVRational ticks{1, settings.fps};
        stream->time_base = ticks;  // a hint; the muxer picks its own in write_header
        check(avio_open(&raw->pb, url.c_str(), AVIO_FLAG_WRITE), "opening the file");
        AVDictionary* options = nullptr;
        av_dict_set(&options, "movflags", "+faststart", 0);
        const int err = avformat_write_header(raw, &options);
        av_dict_free(&options);
        check(err, "writing the MP4 header");
        if (std::fseek(packets, 0, SEEK_SET) != 0) throw std::runtime_error("mp4 '" + packets_path + "': cannot read");
        for (;;) {
            std::int64_t head[2];
            std::int32_t tail[2];
            if (std::fread(head, sizeof head, 1, packets) != 1) break;
            if (std::fread(tail, sizeof tail, 1, packets) != 1 || tail[1] < 0)
                throw std::runtime_error("mp4 '" + packets_path + "': truncated");
            check(av_new_packet(packet.get(), tail[1]), "allocating a packet");
            if (std::fread(packet->data, 1, static_cast<std::size_t>(tail[1]), packets) != static_cast<std::size_t>(tail[1]))
                throw std::runtime_error("mp4 '" + packets_path + "': truncated");
            packet->pts = head[0];
            packet->dts = head[1];
            packet->flags = tail[0];
            // Duration in codec ticks before rescaling, else the last frame's duration is lost
            // and the movie comes out short.
            packet->duration = 1;
            av_packet_rescale_ts(packet.get(), ticks, stream->time_base);
            packet->stream_index = stream->index;
            check(av_interleaved_write_frame(raw, packet.get()), "writing a packet");  // takes the packet's data
        }
        check(av_write_trailer(raw), "writing the MP4 trailer");
        check(avio_closep(&raw->pb), "closing the file");
    }
};

Mp4Writer::Mp4Writer(const std::filesystem::path& path, const Mp4Settings& settings, const Mp4Position* resume)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.path = path.string();
    m.packets_path = m.path + ".packets";
    m.settings = settings;
    m.segment_frames = settings.segment_frames;
    if (settings.width <= 0 || settings.height <= 0 || settings.width % 2 || settings.height % 2)
        throw std::invalid_argument("mp4 '" + m.path + "': width and height must be positive and even, got " +
                                    std::to_string(settings.width) + "x" + std::to_string(settings.height));
    if (settings.fps <= 0)
        throw std::invalid_argument("mp4 '" + m.path + "': fps must be positive, got " + std::to_string(settings.fps));
    if (settings.crf < 0 || settings.crf > 51)  // FFmpeg accepts any crf >= -1 and x264 clamps silently
        throw std::invalid_argument("mp4 '" + m.path + "': crf must be in 0..51, got " + std::to_string(settings.crf));
    if (settings.threads < 0)
        throw std::invalid_argument("mp4 '" + m.path + "': threads must be >= 0, got " +
                                    std::to_string(settings.threads));
    if (settings.segment_frames < 0)
        throw std::invalid_argument("mp4 '" + m.path + "': segment_frames must be >= 0, got " +
                                    std::to_string(settings.segment_frames));

    // libx264 prints banners and statistics at INFO; leave any level the application chose itself.
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
    m.codec = avcodec_find_encoder_by_name("libx264");
    if (!m.codec) m.fail("finding the libx264 encoder", AVERROR_ENCODER_NOT_FOUND);
    m.open_encoder();  // checks the settings before any file exists

    m.frame.reset(av_frame_alloc());
    m.packet.reset(av_packet_alloc());
    if (!m.frame || !m.packet) m.fail("allocating frames and packet", AVERROR(ENOMEM));
    // Zeroed once, padding included, so that no byte the encoder reads is uninitialised.
    m.frame->format = AV_PIX_FMT_YUV420P;
    m.frame->width = settings.width;
    m.frame->height = settings.height;
    m.check(av_frame_get_buffer(m.frame.get(), 0), "allocating the frame buffer");
    for (AVBufferRef* buf : m.frame->buf)
        if (buf) std::memset(buf->data, 0, buf->size);

    if (resume) {
        // The packets file as it was at the segment boundary the checkpoint recorded.
        m.packets = std::fopen(m.packets_path.c_str(), "r+b");
        if (!m.packets) throw std::runtime_error("mp4 '" + m.packets_path + "': missing; cannot resume the movie");
        if (std::fseek(m.packets, 0, SEEK_END) != 0 || std::ftell(m.packets) < resume->packet_bytes)
            throw std::runtime_error("mp4 '" + m.packets_path + "': shorter than the checkpoint records");
        if (ftruncate(fileno(m.packets), resume->packet_bytes) != 0 || std::fseek(m.packets, 0, SEEK_END) != 0)
            throw std::runtime_error("mp4 '" + m.packets_path + "': cannot truncate to the checkpoint");
        m.frames = resume->frames;
        m.segment_start = *resume;
    } else {
        m.packets = std::fopen(m.packets_path.c_str(), "w+b");
        if (!m.packets)
            throw std::runtime_error("mp4 '" + m.packets_path + "': cannot open for writing: " + std::strerror(errno));
    }
}

Mp4Writer::~Mp4Writer() = default;

void Mp4Writer::add_frame(const Image& image) {
    Impl& m = *impl_;
    if (m.finished) throw std::logic_error("mp4 '" + m.path + "': add_frame after finish");
    if (image.width != m.settings.width || image.height != m.settings.height ||
        image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
        throw std::invalid_argument("mp4 '" + m.path + "': frame is " + std::to_string(image.width) + "x" +
                                    std::to_string(image.height) + ", movie is " + std::to_string(m.settings.width) +
                                    "x" + std::to_string(m.settings.height));
    if (!m.encoder) m.open_encoder();
    // The encoder may still reference the previous picture's buffer.
    m.check(av_frame_make_writable(m.frame.get()), "preparing the frame");
    rgb_to_yuv420_bt709(image, {m.frame->data[0], m.frame->data[1], m.frame->data[2], m.frame->linesize[0],
                                m.frame->linesize[1]});
    m.frame->pts = m.frames;
    m.check(avcodec_send_frame(m.encoder.get(), m.frame.get()), "encoding frame " + std::to_string(m.frames));
    m.write_packets();
    ++m.frames;
    if (m.segment_frames > 0 && m.frames % m.segment_frames == 0) m.close_segment();
}

void Mp4Writer::finish() {
    Impl& m = *impl_;
    if (m.finished) return;
    // Set first: after a failure here the writer must not retry; the destructor just closes.
    m.finished = true;
    m.close_segment();
    m.mux();
    std::fclose(m.packets);
    m.packets = nullptr;
    std::filesystem::remove(m.packets_path);
}

long Mp4Writer::frames_written() const { return impl_->frames; }

Mp4Position Mp4Writer::segment_start() const { return impl_->segment_start; }

}  // namespace opendraw
