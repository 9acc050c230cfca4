// Inspecting encoded movies in tests by decoding them with libavformat/libavcodec: frame counts come
// from decoded frames, not container metadata, so a truncated or corrupt file cannot pass.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include "encode/image.hpp"

namespace opendraw::testing {

struct VideoInfo {
    std::string codec;  // e.g. "h264"
    int width = 0, height = 0;
    std::string pix_fmt;  // e.g. "yuv420p"
    long frames = 0;      // decoded frames
    double duration_s = 0;
    std::string color_primaries, color_trc, color_space, color_range;  // e.g. "bt709", "tv"
};

namespace video_probe_detail {

inline std::string error_text(int err) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(err, buf, sizeof buf);
    return buf;
}

// The first video stream of `path`, opened for decoding. Throws std::runtime_error on any failure.
class Decoder {
public:
    explicit Decoder(const std::string& path) : path_(path) {
        AVFormatContext* f = nullptr;
        // "file:" keeps a name containing ':' from being read as a protocol.
        check(avformat_open_input(&f, ("file:" + path).c_str(), nullptr, nullptr), "opening");
        format_.reset(f);
        check(avformat_find_stream_info(f, nullptr), "reading stream info");
        const AVCodec* codec = nullptr;
        const int index = av_find_best_stream(f, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
        check(index, "finding a video stream");
        stream_ = f->streams[index];
        codec_.reset(avcodec_alloc_context3(codec));
        packet_.reset(av_packet_alloc());
        frame_.reset(av_frame_alloc());
        if (!codec_ || !packet_ || !frame_) check(AVERROR(ENOMEM), "allocating");
        check(avcodec_parameters_to_context(codec_.get(), stream_->codecpar), "copying parameters");
        check(avcodec_open2(codec_.get(), codec, nullptr), "opening the decoder");
    }

    const AVStream* stream() const { return stream_; }
    const AVFormatContext* format() const { return format_.get(); }

    // The next decoded frame, or nullptr at the end. Valid until the next call.
    const AVFrame* next() {
        for (;;) {
            const int err = avcodec_receive_frame(codec_.get(), frame_.get());
            if (err == AVERROR_EOF) return nullptr;
            if (err != AVERROR(EAGAIN)) {
                check(err, "decoding");
                return frame_.get();
            }
            if (flushing_) check(AVERROR_EOF, "decoder stalled");  // EAGAIN after the flush: a bug
            const int read = av_read_frame(format_.get(), packet_.get());
            if (read == AVERROR_EOF) {
                flushing_ = true;
                check(avcodec_send_packet(codec_.get(), nullptr), "flushing");
                continue;
            }
            check(read, "reading");
            if (packet_->stream_index == stream_->index) {
                const int sent = avcodec_send_packet(codec_.get(), packet_.get());
                av_packet_unref(packet_.get());
                check(sent, "decoding");
            } else {
                av_packet_unref(packet_.get());
            }
        }
    }

    void check(int err, const char* what) const {
        if (err < 0) throw std::runtime_error("video '" + path_ + "': " + what + ": " + error_text(err));
    }

private:
    struct FormatDeleter {
        void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
    };
    struct CodecDeleter {
        void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
    };
    struct PacketDeleter {
        void operator()(AVPacket* p) const { av_packet_free(&p); }
    };
    struct FrameDeleter {
        void operator()(AVFrame* f) const { av_frame_free(&f); }
    };

    std::string path_;
    std::unique_ptr<AVFormatContext, FormatDeleter> format_;
    AVStream* stream_ = nullptr;
    std::unique_ptr<AVCodecContext, CodecDeleter> codec_;
    std::unique_ptr<AVPacket, PacketDeleter> packet_;
    std::unique_ptr<AVFrame, FrameDeleter> frame_;
    bool flushing_ = false;
};

inline std::string or_empty(const char* s) { return s ? s : ""; }

}  // namespace video_probe_detail

// Decodes every frame of the first video stream. Throws std::runtime_error if the file cannot be
// opened or decoded (e.g. an MP4 without its trailer, which has no 'moov' box).
inline VideoInfo probe_video(const std::string& path) {
    video_probe_detail::Decoder dec(path);
    const AVCodecParameters* par = dec.stream()->codecpar;
    VideoInfo info;
    info.codec = avcodec_get_name(par->codec_id);
    info.width = par->width;
    info.height = par->height;
    info.pix_fmt = video_probe_detail::or_empty(av_get_pix_fmt_name(static_cast<AVPixelFormat>(par->format)));
    info.color_primaries = video_probe_detail::or_empty(av_color_primaries_name(par->color_primaries));
    info.color_trc = video_probe_detail::or_empty(av_color_transfer_name(par->color_trc));
    info.color_space = video_probe_detail::or_empty(av_color_space_name(par->color_space));
    info.color_range = video_probe_detail::or_empty(av_color_range_name(par->color_range));
    const AVStream* st = dec.stream();
    if (st->duration != AV_NOPTS_VALUE)
        info.duration_s = st->duration * av_q2d(st->time_base);
    else if (dec.format()->duration != AV_NOPTS_VALUE)
        info.duration_s = dec.format()->duration / static_cast<double>(AV_TIME_BASE);
    while (dec.next()) ++info.frames;
    return info;
}

// Decoded frame `index` (0-based) as RGB, converted with the given swscale matrix (SWS_CS_*) from
// limited range. Decoding with BT.709 checks the encoder's matrix; SWS_CS_ITU601 shows the error a
// player that ignores the tags would make.
inline Image decode_frame_rgb(const std::string& path, long index, int sws_colorspace = SWS_CS_ITU709) {
    video_probe_detail::Decoder dec(path);
    const AVFrame* f = nullptr;
    for (long i = 0; i <= index; ++i)
        if (!(f = dec.next())) dec.check(AVERROR_EOF, "seeking the requested frame");
    Image img(f->width, f->height);
    // Measured on swscale 6.7: SWS_ACCURATE_RND without SWS_FULL_CHR_H_INT ignores the source range
    // (grey Y=126 comes back as 126, not 128); this combination honours it and rounds best.
    std::unique_ptr<SwsContext, void (*)(SwsContext*)> sws(
        sws_getContext(f->width, f->height, static_cast<AVPixelFormat>(f->format), f->width, f->height,
                       AV_PIX_FMT_RGB24, SWS_BILINEAR | SWS_FULL_CHR_H_INT | SWS_ACCURATE_RND, nullptr, nullptr,
                       nullptr),
        sws_freeContext);
    if (!sws) dec.check(AVERROR(EINVAL), "creating the YUV to RGB converter");
    const int* table = sws_getCoefficients(sws_colorspace);
    if (sws_setColorspaceDetails(sws.get(), table, 0, table, 1, 0, 1 << 16, 1 << 16) < 0)
        dec.check(AVERROR(ENOSYS), "setting the YUV to RGB matrix");
    std::uint8_t* dst[1] = {img.rgb.data()};
    const int dst_stride[1] = {3 * img.width};
    sws_scale(sws.get(), f->data, f->linesize, 0, f->height, dst, dst_stride);
    return img;
}

}  // namespace opendraw::testing
