// The fast path: libavformat demuxes, libavcodec decodes with frame threads, and
// the frame's own planes are handed out as cv::Mat views (no copy, no BGR).

#include <filesystem>
#include <memory>
#include <utility>

#include <opencv2/core.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include "pipeline/core/error.h"
#include "pipeline/video/frame_source.h"
#include "pipeline/video/libav_util.h"

namespace windbob::video {

namespace {

class LibavSource : public FrameSource {
 public:
  LibavSource(const std::string& path, const SourceOptions& opt) : path_(path) {
    init_libav_logging();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "no such file");
    AVFormatContext* raw = nullptr;
    int rc = avformat_open_input(&raw, path.c_str(), nullptr, nullptr);
    if (rc < 0)
      throw InputError(path, "", "not a video FFmpeg can read (" + av_error_string(rc) + ")");
    fmt_.reset(raw);
    rc = avformat_find_stream_info(fmt_.get(), nullptr);
    if (rc < 0)
      throw InputError(path, "", "cannot read stream information (" + av_error_string(rc) + ")");
    const AVCodec* codec = nullptr;
    stream_ = av_find_best_stream(fmt_.get(), AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
    if (stream_ < 0 || !codec)
      throw InputError(path, "", "no video stream with a decoder FFmpeg has");
    ctx_.reset(avcodec_alloc_context3(codec));
    if (!ctx_) throw InputError(path, "", "out of memory for the decoder");
    avcodec_parameters_to_context(ctx_.get(), fmt_->streams[stream_]->codecpar);
    ctx_->thread_count = opt.decoder_threads;
    ctx_->thread_type = FF_THREAD_FRAME | FF_THREAD_SLICE;
    // Hand out frames the decoder knows are damaged (flagged, not dropped), so
    // the tracker can tell them from whole ones; check checksums where the
    // codec carries them.
    ctx_->flags |= AV_CODEC_FLAG_OUTPUT_CORRUPT;
    ctx_->err_recognition |= AV_EF_CRCCHECK;  // the "err_detect" option
    rc = avcodec_open2(ctx_.get(), codec, nullptr);
    if (rc < 0)
      throw InputError(path, "",
                       "cannot open the " + std::string(codec->name) + " decoder (" +
                           av_error_string(rc) + ")");
    name_ = std::string("libav:") + codec->name;
    rotation_cw_deg_ = display_rotation_cw_deg(fmt_->streams[stream_], path);
    frame_.reset(av_frame_alloc());
    pkt_.reset(av_packet_alloc());
    if (!frame_ || !pkt_) throw InputError(path, "", "out of memory for the decoder");
  }
  ~LibavSource() override { sws_freeContext(sws_); }

  std::string name() const override { return name_; }

  bool next(YuvFrame& out) override {
    for (;;) {
      const int rc = avcodec_receive_frame(ctx_.get(), frame_.get());
      if (rc == 0 && (frame_->flags & AV_FRAME_FLAG_DISCARD)) {
        // Hidden by the edit list; libavcodec drops these itself, and the
        // timeline leaves them out by the same flag.
        av_frame_unref(frame_.get());
        continue;
      }
      if (rc == 0) {
        fill(out);
        if (rotation_cw_deg_) turn_upright(out);
        return true;
      }
      if (rc == AVERROR_EOF) return false;
      if (rc != AVERROR(EAGAIN))
        throw InputError(path_, "frame " + std::to_string(count_),
                         "decoding failed (" + av_error_string(rc) + ")");
      feed();
    }
  }

 private:
  void feed() {
    if (flushed_) {
      // Drained: receive_frame will report EOF.
      return;
    }
    for (;;) {
      const int rc = av_read_frame(fmt_.get(), pkt_.get());
      if (rc == AVERROR_EOF) {
        avcodec_send_packet(ctx_.get(), nullptr);
        flushed_ = true;
        return;
      }
      if (rc < 0)
        throw InputError(path_, "frame " + std::to_string(count_),
                         "read error (" + av_error_string(rc) + "): truncated or damaged file");
      if (pkt_->stream_index != stream_) {
        av_packet_unref(pkt_.get());
        continue;
      }
      const int sent = avcodec_send_packet(ctx_.get(), pkt_.get());
      av_packet_unref(pkt_.get());
      // A damaged packet loses its frame(s): the track stage finds them missing
      // from the timeline and marks them corrupt.
      if (sent < 0 && sent != AVERROR_INVALIDDATA && sent != AVERROR(EAGAIN))
        throw InputError(path_, "frame " + std::to_string(count_),
                         "decoder refused a packet (" + av_error_string(sent) + ")");
      return;
    }
  }

  void fill(YuvFrame& out) {
    out.index = count_++;
    out.damaged = frame_->decode_error_flags != 0 || (frame_->flags & AV_FRAME_FLAG_CORRUPT);
    out.keyframe = frame_->key_frame != 0;
    const std::int64_t ts = frame_->best_effort_timestamp;
    out.pts = ts == AV_NOPTS_VALUE ? std::nullopt : std::optional<std::int64_t>(ts);
    const auto fmt = static_cast<AVPixelFormat>(frame_->format);
    const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(fmt);
    const bool full = frame_->color_range == AVCOL_RANGE_JPEG || fmt == AV_PIX_FMT_YUVJ420P ||
                      fmt == AV_PIX_FMT_YUVJ422P || fmt == AV_PIX_FMT_YUVJ444P;
    const bool bt709 = frame_->colorspace == AVCOL_SPC_BT709;
    const bool planar_yuv8 = d && d->nb_components == 3 && (d->flags & AV_PIX_FMT_FLAG_PLANAR) &&
                             !(d->flags & AV_PIX_FMT_FLAG_RGB) && d->comp[0].depth == 8 &&
                             d->comp[0].plane == 0 && d->comp[1].plane == 1 &&
                             d->comp[2].plane == 2;
    const int w = frame_->width, h = frame_->height;
    if (planar_yuv8) {
      const int cw = AV_CEIL_RSHIFT(w, d->log2_chroma_w), ch = AV_CEIL_RSHIFT(h, d->log2_chroma_h);
      out.y = cv::Mat(h, w, CV_8UC1, frame_->data[0], static_cast<size_t>(frame_->linesize[0]));
      out.u = cv::Mat(ch, cw, CV_8UC1, frame_->data[1], static_cast<size_t>(frame_->linesize[1]));
      out.v = cv::Mat(ch, cw, CV_8UC1, frame_->data[2], static_cast<size_t>(frame_->linesize[2]));
      out.chroma_shift_x = d->log2_chroma_w;
      out.chroma_shift_y = d->log2_chroma_h;
      out.matrix = full ? (bt709 ? YuvMatrix::kBt709Full : YuvMatrix::kBt601Full)
                        : (bt709 ? YuvMatrix::kBt709Limited : YuvMatrix::kBt601Limited);
      return;
    }
    // Anything else (NV12, RGB, 10-bit, grey) goes through swscale to 4:4:4 —
    // a whole-frame conversion, so slower, but correct.
    sws_ = sws_getCachedContext(sws_, w, h, fmt, w, h, AV_PIX_FMT_YUV444P, SWS_POINT, nullptr,
                                nullptr, nullptr);
    if (!sws_)
      throw InputError(path_, "frame " + std::to_string(out.index), "unsupported pixel format");
    for (cv::Mat* m : {&y_, &u_, &v_}) m->create(h, w, CV_8UC1);
    uint8_t* dst[4] = {y_.data, u_.data, v_.data, nullptr};
    int stride[4] = {static_cast<int>(y_.step), static_cast<int>(u_.step),
                     static_cast<int>(v_.step), 0};
    sws_scale(sws_, frame_->data, frame_->linesize, 0, h, dst, stride);
    out.y = y_;
    out.u = u_;
    out.v = v_;
    out.chroma_shift_x = out.chroma_shift_y = 0;
    out.matrix = YuvMatrix::kBt601Limited;  // swscale's default output
  }

  // As a player shows it (timeline.h): each plane turned, so the chroma
  // subsampling turns with it (4:2:2 stored is 4:4:0 shown).
  void turn_upright(YuvFrame& out) {
    const int code = rotation_cw_deg_ == 90    ? cv::ROTATE_90_CLOCKWISE
                     : rotation_cw_deg_ == 180 ? cv::ROTATE_180
                                               : cv::ROTATE_90_COUNTERCLOCKWISE;
    cv::rotate(out.y, turned_y_, code);
    cv::rotate(out.u, turned_u_, code);
    cv::rotate(out.v, turned_v_, code);
    out.y = turned_y_;
    out.u = turned_u_;
    out.v = turned_v_;
    if (rotation_cw_deg_ != 180) std::swap(out.chroma_shift_x, out.chroma_shift_y);
  }

  std::string path_, name_;
  int rotation_cw_deg_ = 0;
  cv::Mat turned_y_, turned_u_, turned_v_;
  std::unique_ptr<AVFormatContext, FormatContextCloser> fmt_;
  int stream_ = -1;
  std::unique_ptr<AVCodecContext, CodecContextFree> ctx_;
  std::unique_ptr<AVFrame, FrameFree> frame_;
  std::unique_ptr<AVPacket, PacketFree> pkt_;
  SwsContext* sws_ = nullptr;
  cv::Mat y_, u_, v_;
  std::int64_t count_ = 0;
  bool flushed_ = false;
};

}  // namespace

std::unique_ptr<FrameSource> open_libav_source(const std::string& path,
                                               const SourceOptions& options) {
  return std::make_unique<LibavSource>(path, options);
}

}  // namespace windbob::video
